// Unit tests of engine/io/part_selection: parts taken from a multi-component mesh by closedness,
// component index, box, half-spaces, vertex list and their combination; FDI labelling (one part
// per tooth); side: back; the error when nothing is selected; subMesh.
#include "engine/io/part_selection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/core/units.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/primitives.h"
#include "tests/support/expect_error.h"
#include "tests/support/matchers.h"

namespace quern::io {
namespace {

using quern::testing::expectInputError;
using quern::testing::IsRelNear;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

using units::kMillimetre;
// Signed volumes are sums of ~100 triple products of mm-sized coordinates: 1e-12 relative is
// 10^3 roundings of 1e-16 each, far below any missing triangle (>= 1 % of a volume here).
constexpr double kRelVolume = 1e-12;
// Coordinates here stay below 0.1 m, where one rounding is at most 1.4e-17 m; a grid node or a
// vertex mean is a few operations from exact: 1e-16 m, 1e13 times below the 1 mm cells.
constexpr double kCoordinate_m = 1e-16;

// A flat n x n grid of cells of `cell` at height z, facing +z, from `origin` (an open patch).
TriMesh patch(const Vec3& origin, int n, double cell) {
  TriMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.push_back(origin + Vec3(i * cell, j * cell, 0));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.emplace_back(a, b, d);
      m.triangles.emplace_back(a, d, c);
    }
  return m;
}

// The file's mesh: component 0 a closed box A (4 mm cube, 48 triangles), component 1 an open
// 6 x 6 patch P of 1 mm cells at z = 0 (72 triangles), component 2 a closed box C (3 mm cube,
// 12 triangles).
struct FileMesh {
  TriMesh A = makeBox(Vec3::Zero(), Vec3(4, 4, 4) * kMillimetre, Eigen::Vector3i(2, 2, 2));
  TriMesh P = patch(Vec3(10, 0, 0) * kMillimetre, 6, kMillimetre);
  TriMesh C =
      makeBox(Vec3(20, 0, 0) * kMillimetre, Vec3(23, 3, 3) * kMillimetre, Eigen::Vector3i(1, 1, 1));
  TriMesh all;
  FileMesh() {
    append(all, A);
    append(all, P);
    append(all, C);
  }
  int firstVertexOfP() const { return static_cast<int>(A.vertexCount()); }
  int firstVertexOfC() const { return static_cast<int>(A.vertexCount() + P.vertexCount()); }
};

PartSettings settings(const std::string& name = "scan") {
  PartSettings ps;
  ps.name = name;
  ps.jaw = Jaw::kUpper;
  ps.region = "R";
  ps.mesh_path = "/data/scan.stl";
  ps.file = "/data/study.yaml";
  ps.line = 7;
  return ps;
}

double volume(const TriMesh& m) {
  return diagnose(m).signed_volume_m3;
}

TEST(PartSelection, ClosedComponents) {
  const FileMesh f;
  PartSettings ps = settings();
  ps.select.components = SelectSettings::Components::kClosed;
  const std::vector<Part> parts = selectParts(f.all, ps);
  ASSERT_EQ(parts.size(), 1u);
  const Part& p = parts[0];
  EXPECT_EQ(p.name, "scan");
  EXPECT_EQ(p.region, "R");
  EXPECT_EQ(p.jaw, Jaw::kUpper);
  EXPECT_EQ(p.mesh_W.triangleCount(), f.A.triangleCount() + f.C.triangleCount());
  EXPECT_EQ(p.mesh_W.vertexCount(),
            f.A.vertexCount() + f.C.vertexCount());  // only the used vertices
  const MeshDiagnosis d = diagnose(p.mesh_W);
  EXPECT_TRUE(d.closedSolid()) << d.problems();
  EXPECT_THAT(d.signed_volume_m3, IsRelNear((64.0 + 27.0) * 1e-9, kRelVolume));
  EXPECT_TRUE(p.closed);
  EXPECT_EQ(p.max_depth_m,
            std::numeric_limits<double>::infinity());  // a closed part has no layer depth
}

TEST(PartSelection, NamedGroupsOfTheFile) {
  // A, P and C written as the file's groups "tooth_A", "joint_P", "tooth_C": a glob selects.
  const FileMesh f;
  std::vector<std::string> group;
  group.insert(group.end(), f.A.triangleCount(), "tooth_A");
  group.insert(group.end(), f.P.triangleCount(), "joint_P");
  group.insert(group.end(), f.C.triangleCount(), "tooth_C");
  PartSettings ps = settings();
  ps.select.groups = {"joint_*"};
  ps.closed = false;
  std::vector<Part> parts = selectParts(f.all, ps, group);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh_W.triangleCount(), f.P.triangleCount());
  ps.select.groups = {"tooth_?"};
  ps.closed = true;
  parts = selectParts(f.all, ps, group);
  EXPECT_THAT(volume(parts[0].mesh_W), IsRelNear((64.0 + 27.0) * 1e-9, kRelVolume));
  // A pattern that matches no group names the key and lists the file's groups.
  ps.select.groups = {"condyle"};
  const InputError e = expectInputError([&] { selectParts(f.all, ps, group); });
  EXPECT_EQ(e.key(), "parts.scan.select.groups");
  EXPECT_THAT(e.what(), HasSubstr("'joint_P'"));
  EXPECT_THAT(e.what(), HasSubstr("'tooth_A'"));
}

TEST(PartSelection, OpenComponentsCarryTheLayerDepth) {
  const FileMesh f;
  PartSettings ps = settings();
  ps.select.components = SelectSettings::Components::kOpen;
  ps.closed = false;
  ps.max_depth_m = 1.5e-3;
  const std::vector<Part> parts = selectParts(f.all, ps);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh_W.triangleCount(), 72u);
  EXPECT_EQ(parts[0].mesh_W.vertexCount(), 49u);
  EXPECT_FALSE(parts[0].closed);
  EXPECT_EQ(parts[0].max_depth_m, 1.5e-3);
  EXPECT_GT(diagnose(parts[0].mesh_W).boundary_edges, 0u);
}

TEST(PartSelection, ComponentsByIndexInOrderOfAppearance) {
  const FileMesh f;
  PartSettings ps = settings();
  ps.select.component_indices = {2};
  std::vector<Part> parts = selectParts(f.all, ps);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh_W.triangleCount(), 12u);
  EXPECT_EQ(parts[0].mesh_W.vertexCount(), 8u);
  EXPECT_THAT(volume(parts[0].mesh_W), IsRelNear(27e-9, kRelVolume));
  ps.select.component_indices = {0, 1};
  parts = selectParts(f.all, ps);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh_W.triangleCount(), 48u + 72u);
  // An index past the file's components is named, with how many there are.
  ps.select.component_indices = {0, 3};
  const InputError e = expectInputError([&] { selectParts(f.all, ps); });
  EXPECT_EQ(e.key(), "parts.scan.select.components");
  EXPECT_THAT(e.what(), HasSubstr("component 3 does not exist"));
  EXPECT_THAT(e.what(), HasSubstr("has 3 (0 to 2)"));
}

TEST(PartSelection, BoxTakesTrianglesWhoseCentroidIsInside) {
  // Centroids of the patch's column i lie at x in (10 + i, 11 + i) mm: x <= 13 mm takes columns
  // 0..2, 3 x 6 cells of 2 triangles.
  const FileMesh f;
  PartSettings ps = settings();
  ps.select.box_min = Vec3(9.5, -1, -1) * kMillimetre;
  ps.select.box_max = Vec3(13, 7, 1) * kMillimetre;
  const std::vector<Part> parts = selectParts(f.all, ps);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh_W.triangleCount(), 36u);
  EXPECT_EQ(parts[0].mesh_W.vertexCount(), 4u * 7u);  // the grid nodes of columns 0..3
  for (const Vec3& v : parts[0].mesh_W.vertices)
    EXPECT_LE(v.x(), 13 * kMillimetre + kCoordinate_m);  // the grid lines themselves
}

TEST(PartSelection, HalfSpacesCombinedWithComponents) {
  // Open components only, x >= 12 mm and y <= 2 mm: patch columns 2..5, rows 0..1.
  const FileMesh f;
  PartSettings ps = settings();
  ps.select.components = SelectSettings::Components::kOpen;
  ps.select.half_spaces = {{Vec3(12, 0, 0) * kMillimetre, Vec3::UnitX()},
                           {Vec3(0, 2, 0) * kMillimetre, -Vec3::UnitY()}};
  const std::vector<Part> parts = selectParts(f.all, ps);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh_W.triangleCount(), 4u * 2u * 2u);
  for (const Vec3& v : parts[0].mesh_W.vertices) {
    EXPECT_GE(v.x(), 12 * kMillimetre - kCoordinate_m);
    EXPECT_LE(v.y(), 2 * kMillimetre + kCoordinate_m);
  }
  // Without the component criterion the closed box C (x >= 20 mm) also has triangles there.
  ps.select.components = SelectSettings::Components::kAll;
  EXPECT_GT(selectParts(f.all, ps)[0].mesh_W.triangleCount(), 16u);
}

TEST(PartSelection, VerticesTakeTrianglesWhoseCornersAreAllListed) {
  const FileMesh f;
  PartSettings ps = settings();
  // Every vertex of C: all its triangles and nothing else.
  for (int i = 0; i < static_cast<int>(f.C.vertexCount()); ++i)
    ps.select.vertices.push_back(f.firstVertexOfC() + i);
  std::vector<Part> parts = selectParts(f.all, ps);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh_W.triangleCount(), 12u);
  EXPECT_TRUE(diagnose(parts[0].mesh_W).closedSolid());
  // The four corners of the patch's first cell: its two triangles; three of them (a, b, d): one.
  const int a = f.firstVertexOfP(), b = a + 1, c = a + 7, d = c + 1;
  ps.select.vertices = {a, b, c, d};
  EXPECT_EQ(selectParts(f.all, ps)[0].mesh_W.triangleCount(), 2u);
  ps.select.vertices = {d, a, b};
  parts = selectParts(f.all, ps);
  ASSERT_EQ(parts[0].mesh_W.triangleCount(), 1u);
  EXPECT_EQ(parts[0].mesh_W.vertexCount(), 3u);
}

TEST(PartSelection, EveryCriterionGivenMustHold) {
  // Closed components and a box over A and the near side of C: all of A's 48 triangles and the
  // 6 of C's 12 whose centroids have x <= 21.5 mm (the x = 20 face and one triangle of each of
  // the four side faces, centroid x = 21 mm; their partners sit at 22 mm). The patch is open.
  const FileMesh f;
  PartSettings ps = settings();
  ps.select.components = SelectSettings::Components::kClosed;
  ps.select.box_min = Vec3(-1, -1, -1) * kMillimetre;
  ps.select.box_max = Vec3(21.5, 5, 5) * kMillimetre;
  const std::vector<Part> parts = selectParts(f.all, ps);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].mesh_W.triangleCount(), 48u + 6u);
  // Adding an index criterion that excludes A leaves only C's six.
  ps.select.component_indices = {1, 2};
  EXPECT_EQ(selectParts(f.all, ps)[0].mesh_W.triangleCount(), 6u);
}

TEST(PartSelection, NothingSelectedIsAnErrorNamingThePart) {
  const FileMesh f;
  PartSettings ps = settings("upper_scan");
  ps.select.box_min = Vec3(100, 100, 100) * kMillimetre;
  ps.select.box_max = Vec3(101, 101, 101) * kMillimetre;
  const InputError e = expectInputError([&] { selectParts(f.all, ps); });
  EXPECT_EQ(e.file(), "/data/study.yaml");
  EXPECT_EQ(e.key(), "parts.upper_scan");
  EXPECT_EQ(e.line(), 7);
  EXPECT_THAT(e.what(), HasSubstr("/data/scan.stl"));
  // The same for FDI labelling: no component has a selected triangle.
  ps.region = "fdi";
  const InputError t = expectInputError([&] { selectParts(f.all, ps); });
  EXPECT_EQ(t.key(), "parts.upper_scan");
  EXPECT_THAT(t.what(), HasSubstr("no component"));
}

TEST(PartSelection, SideBackFlipsTheOrientation) {
  const FileMesh f;
  PartSettings ps = settings();
  ps.select.component_indices = {1};
  ps.closed = false;
  // Axis-aligned triangles: their normals are exact (the in-plane edge components are exact zeros).
  const Part front = selectParts(f.all, ps)[0];
  for (std::size_t t = 0; t < front.mesh_W.triangleCount(); ++t)
    EXPECT_EQ(triangleNormal(front.mesh_W, t), Vec3::UnitZ()) << t;
  ps.flip = true;
  const Part back = selectParts(f.all, ps)[0];
  for (std::size_t t = 0; t < back.mesh_W.triangleCount(); ++t)
    EXPECT_EQ(triangleNormal(back.mesh_W, t), -Vec3::UnitZ()) << t;
  // A flipped closed solid is inside out: its signed volume changes sign.
  ps.select.component_indices = {2};
  EXPECT_THAT(volume(selectParts(f.all, ps)[0].mesh_W), IsRelNear(-27e-9, kRelVolume));
}

// Teeth as 2 mm cubes on a parabolic arch (F1 frame: x left, y posterior), `per_side` a side,
// with an open gum patch among them; returns the mesh and the expected label of each tooth
// component in file order.
struct ArchFile {
  TriMesh mesh;
  std::vector<std::string> labels;
  std::vector<Vec3> centres;
};

ArchFile archFile(Jaw jaw, int per_side_left, int per_side_right) {
  ArchFile f;
  auto tooth = [&](int j, bool left) {
    const double lateral = (1.5 + 3.0 * (j - 1)) * kMillimetre;
    const Vec3 c((left ? 1 : -1) * lateral, 70.0 * lateral * lateral, 0);
    append(f.mesh, makeBox(c - Vec3::Constant(kMillimetre), c + Vec3::Constant(kMillimetre),
                           Eigen::Vector3i(1, 1, 1)));
    const int quadrant = jaw == Jaw::kUpper ? (left ? 2 : 1) : (left ? 3 : 4);
    f.labels.push_back("T" + std::to_string(10 * quadrant + j));
    f.centres.push_back(c);
  };
  // File order: right side from the back, the gum, then the left side from the front.
  for (int j = per_side_right; j >= 1; --j) tooth(j, false);
  append(f.mesh, patch(Vec3(-15, 30, -3) * kMillimetre, 4,
                       10 * kMillimetre));  // centroid 5 mm left, 50 mm back
  for (int j = 1; j <= per_side_left; ++j) tooth(j, true);
  return f;
}

Vec3 meanVertex(const TriMesh& m) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : m.vertices) c += v;
  return c / static_cast<double>(m.vertexCount());
}

TEST(PartSelection, FdiGivesOnePartPerToothNamedByItsNumber) {
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    const ArchFile f = archFile(jaw, 3, 4);
    PartSettings ps = settings(jaw == Jaw::kUpper ? "upper" : "lower");
    ps.jaw = jaw;
    ps.region = "fdi";
    ps.select.components = SelectSettings::Components::kClosed;  // the teeth, not the gum
    const std::vector<Part> parts = selectParts(f.mesh, ps);
    ASSERT_EQ(parts.size(), f.labels.size()) << jawName(jaw);
    // In FDI order, whatever the order of the file's components.
    EXPECT_TRUE(std::is_sorted(parts.begin(), parts.end(), [](const Part& a, const Part& b) {
      return std::stoi(a.region.substr(1)) < std::stoi(b.region.substr(1));
    }));
    for (std::size_t i = 0; i < f.labels.size(); ++i) {
      const auto part = std::find_if(parts.begin(), parts.end(),
                                     [&](const Part& p) { return p.region == f.labels[i]; });
      ASSERT_NE(part, parts.end()) << f.labels[i];
      EXPECT_EQ(part->name, ps.name + "_" + f.labels[i]);
      EXPECT_EQ(part->jaw, jaw);
      EXPECT_EQ(part->mesh_W.triangleCount(), 12u);
      EXPECT_TRUE(diagnose(part->mesh_W).closedSolid());
      // The part is that tooth: a cube's vertex mean is its centre (8 corners, mm coordinates).
      EXPECT_LE((meanVertex(part->mesh_W) - f.centres[i]).norm(), kCoordinate_m) << part->name;
    }
  }
}

TEST(PartSelection, FdiOnAOnePieceJawIsAnErrorSayingTeethMustBeSeparate) {
  // A whole jaw as one connected surface would be numbered as one tooth: the mandible "T41".
  const FileMesh f;
  PartSettings ps = settings("mandible");
  ps.jaw = Jaw::kLower;
  ps.region = "fdi";
  ps.select.component_indices = {0};  // the cube A alone: one component
  const InputError e = expectInputError([&] { selectParts(f.all, ps); });
  EXPECT_EQ(e.file(), "/data/study.yaml");
  EXPECT_EQ(e.key(), "parts.mandible.region");
  EXPECT_EQ(e.line(), 7);
  EXPECT_THAT(e.what(), HasSubstr("one connected piece"));
  EXPECT_THAT(e.what(), HasSubstr("separate closed component"));
  // Two components are numbered as two teeth.
  ps.select.component_indices = {0, 2};
  EXPECT_EQ(selectParts(f.all, ps).size(), 2u);
}

TEST(PartSelection, FdiWithMoreThanEightOnASideIsAnErrorNamingThePart) {
  // Without the component criterion the gum counts as a ninth "tooth" on one side.
  const ArchFile f = archFile(Jaw::kLower, 8, 8);
  PartSettings ps = settings("lower");
  ps.jaw = Jaw::kLower;
  ps.region = "fdi";
  ps.select.box_min = Vec3(-1, -1, -1);  // everything: selects without excluding the gum
  ps.select.box_max = Vec3(1, 1, 1);
  const InputError e = expectInputError([&] { selectParts(f.mesh, ps); });
  EXPECT_EQ(e.key(), "parts.lower");
  EXPECT_EQ(e.line(), 7);
  EXPECT_THAT(e.what(), HasSubstr("more than eight"));
  EXPECT_THAT(e.what(), HasSubstr("components: closed"));
  // With it, sixteen teeth.
  ps.select.components = SelectSettings::Components::kClosed;
  EXPECT_EQ(selectParts(f.mesh, ps).size(), 16u);
}

TEST(SubMesh, KeepsOnlyTheUsedVerticesInOrderOfFirstUse) {
  const FileMesh f;
  // C's triangles: 8 vertices, the same corners.
  std::vector<int> tris;
  const int first_c = static_cast<int>(f.A.triangleCount() + f.P.triangleCount());
  for (int t = 0; t < 12; ++t) tris.push_back(first_c + t);
  const TriMesh c = subMesh(f.all, tris);
  EXPECT_EQ(c.vertexCount(), 8u);
  ASSERT_EQ(c.triangleCount(), 12u);
  for (std::size_t t = 0; t < 12; ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(c.corner(t, k), f.all.corner(static_cast<std::size_t>(tris[t]), k));
  // Two triangles far apart in the file: 6 vertices (or fewer when shared), renumbered from 0.
  const TriMesh two = subMesh(f.all, {first_c + 3, 0});
  EXPECT_EQ(two.vertexCount(), 6u);
  EXPECT_THAT(std::vector<int>(two.triangles[0].data(), two.triangles[0].data() + 3),
              ElementsAre(0, 1, 2));
  EXPECT_EQ(two.vertices[0], f.all.corner(static_cast<std::size_t>(first_c + 3), 0));
  // A shared edge: a cell's two triangles use 4 vertices.
  const int first_p = static_cast<int>(f.A.triangleCount());
  EXPECT_EQ(subMesh(f.all, {first_p, first_p + 1}).vertexCount(), 4u);
  EXPECT_EQ(subMesh(f.all, {}).vertexCount(), 0u);
}

}  // namespace
}  // namespace quern::io
