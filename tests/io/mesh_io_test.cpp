// Unit tests of engine/io/mesh_io: save and load round trips through STL, OBJ and PLY, units,
// vertex joining, and the errors.
#include "engine/io/mesh_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "engine/core/units.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/primitives.h"
#include "tests/support/expect_error.h"
#include "tests/support/matchers.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using quern::testing::IsRelNear;
using quern::testing::TempDir;

// Assimp stores coordinates as float: 2^-24 relative of the file value. A 25 mm box written in
// mm loses at most 25 x 6e-8 mm = 1.5e-9 m per coordinate: 1e-8 m covers three of them.
constexpr double kFloat_m = 1e-8;

// A box with coordinates that are not binary fractions, in metres, off the origin.
TriMesh testBox() {
  return makeBox(Vec3(-0.0123, 0.0041, 0.0007), Vec3(0.0129, 0.0173, 0.0251),
                 Eigen::Vector3i(3, 2, 4));
}

double nearestVertex(const TriMesh& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& v : mesh.vertices) best = std::min(best, (v - p).norm());
  return best;
}

class MeshRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshRoundTrip, SaveThenLoadGivesTheSameClosedSolid) {
  TempDir dir;
  const TriMesh box = testBox();
  const std::string path = dir.file("box" + GetParam());
  saveMesh(path, box, units::kMillimetre);
  const TriMesh loaded = loadMesh(path, units::kMillimetre);
  EXPECT_EQ(loaded.vertexCount(), box.vertexCount());
  EXPECT_EQ(loaded.triangleCount(), box.triangleCount());
  // Same vertices (in any order), same orientation, closed.
  for (const Vec3& v : loaded.vertices) EXPECT_LE(nearestVertex(box, v), kFloat_m);
  for (const Vec3& v : box.vertices) EXPECT_LE(nearestVertex(loaded, v), kFloat_m);
  const MeshDiagnosis d = diagnose(loaded);
  EXPECT_TRUE(d.closedSolid()) << d.problems();
  // Volume: each coordinate within kFloat_m, so relative 3 kFloat / 12 mm.
  EXPECT_THAT(d.signed_volume_m3, IsRelNear(diagnose(box).signed_volume_m3, 3 * kFloat_m / 0.012));
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshRoundTrip, ::testing::Values(".stl", ".obj", ".ply"),
                         [](const auto& param_info) { return param_info.param.substr(1); });

TEST(MeshIo, FileUnitScalesCoordinates) {
  TempDir dir;
  const TriMesh box = testBox();
  const std::string path = dir.file("box.stl");
  saveMesh(path, box, units::kMillimetre);   // written in mm
  const TriMesh as_m = loadMesh(path, 1.0);  // misread as metres: 1000 times larger
  EXPECT_THAT(boundingBox(as_m).max.x(),
              IsRelNear(units::kMmPerM * boundingBox(box).max.x(), 1e-6));
  const TriMesh as_um = loadMesh(dir.file("box.stl"), units::kMicrometre);
  EXPECT_THAT(boundingBox(as_um).max.x(),
              IsRelNear(units::kMicrometre / units::kMillimetre * boundingBox(box).max.x(), 1e-6));
}

TEST(MeshIo, StlTriangleSoupIsJoinedIntoAClosedSolid) {
  // An ASCII STL written by hand: a tetrahedron, every facet with its own copy of the corners.
  TempDir dir;
  const Vec3 p[4] = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(0, 10, 0), Vec3(0, 0, 10)};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::ofstream out(dir.file("tet.stl"));
  out << "solid tet\n";
  for (const auto& f : faces) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int k : f) out << "   vertex " << p[k].x() << " " << p[k].y() << " " << p[k].z() << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid tet\n";
  out.close();
  const TriMesh tet = loadMesh(dir.file("tet.stl"), units::kMillimetre);
  EXPECT_EQ(tet.vertexCount(), 4u);
  EXPECT_EQ(tet.triangleCount(), 4u);
  const MeshDiagnosis d = diagnose(tet);
  EXPECT_TRUE(d.closedSolid()) << d.problems();
  EXPECT_THAT(d.signed_volume_m3, IsRelNear(1e-6 / 6.0, 1e-12));  // (10 mm)^3 / 6
}

TEST(MeshIo, ObjObjectsAndGroupsNameTheirTriangles) {
  // Two tetrahedra sharing no vertex, one under `o condyle_L`, one under `g fossa_L`: every
  // triangle keeps the name of the object or group it was written under.
  TempDir dir;
  const std::string path = dir.write("groups.obj",
                                     "o condyle_L\n"
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                     "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"
                                     "g fossa_L\n"
                                     "v 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\n"
                                     "f 5 7 6\nf 5 6 8\nf 6 7 8\nf 5 8 7\n");
  const GroupedMesh g = loadGroupedMesh(path, units::kMillimetre);
  ASSERT_EQ(g.mesh.triangleCount(), 8u);
  ASSERT_EQ(g.triangle_group.size(), 8u);
  // Which triangle is which, from where it lies: the condyle at x < 2 mm.
  for (std::size_t t = 0; t < 8; ++t)
    EXPECT_EQ(g.triangle_group[t], g.mesh.corner(t, 0).x() < 2e-3 ? "condyle_L" : "fossa_L")
        << "triangle " << t;
  EXPECT_EQ(loadMesh(path, units::kMillimetre).triangleCount(), 8u);
}

// A unit cube in mm written as six quads: each splits into two triangles from its first corner,
// and the solid keeps its volume (1 mm^3) and outward orientation. A pentagon in the plane z = 0
// splits into three triangles covering its area.
TEST(MeshIo, PolygonsAreSplitIntoFans) {
  TempDir dir;
  const std::string cube =
      dir.write("quads.obj",
                "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const TriMesh m = loadMesh(cube, units::kMillimetre);
  ASSERT_EQ(m.triangleCount(), 12u);
  double volume_mm3 = 0;
  for (std::size_t t = 0; t < m.triangleCount(); ++t)
    volume_mm3 += m.corner(t, 0).dot(m.corner(t, 1).cross(m.corner(t, 2))) / 6 * 1e9;
  EXPECT_NEAR(volume_mm3, 1.0, 1e-9);
  const std::string pentagon =
      dir.write("pentagon.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n");
  const GroupedMesh g = loadGroupedMesh(pentagon, units::kMillimetre);
  ASSERT_EQ(g.mesh.triangleCount(), 3u);
  double area_mm2 = 0;  // shoelace: 5 mm^2
  for (std::size_t t = 0; t < 3; ++t)
    area_mm2 += (g.mesh.corner(t, 1) - g.mesh.corner(t, 0))
                    .cross(g.mesh.corner(t, 2) - g.mesh.corner(t, 0))
                    .z() /
                2 * 1e6;
  EXPECT_NEAR(area_mm2, 5.0, 1e-9);
}

// A unit cube in mm (two triangles a face, corners 1-8) and two degenerate triangles: one whose
// corners 9 and 10 are 0.1 um apart (joined by the 1 um weld), one with three corners on the
// cube's edge from corner 1 to 2 (11 is its midpoint).
const char* kCubeWithDegenerates =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
    "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n"
    "v 0.5 0.5 0.5\nv 0.5 0.5 0.5001\nv 0.5 0 0\n"
    "f 9 10 7\nf 1 11 2\n";

TEST(MeshIo, DegenerateTrianglesAreDroppedAndCounted) {
  TempDir dir;
  const GroupedMesh g =
      loadGroupedMesh(dir.write("cube.obj", kCubeWithDegenerates), units::kMillimetre);
  EXPECT_EQ(g.degenerate_dropped, 2u);
  EXPECT_EQ(g.mesh.triangleCount(), 12u);
  EXPECT_EQ(g.triangle_group.size(), 12u);
  const MeshDiagnosis d = diagnose(g.mesh);
  EXPECT_EQ(d.degenerate_triangles, 0u);
  EXPECT_TRUE(d.closedSolid()) << d.problems();
  // A clean file drops nothing.
  saveMesh(dir.file("box.stl"), testBox(), units::kMillimetre);
  EXPECT_EQ(loadGroupedMesh(dir.file("box.stl"), units::kMillimetre).degenerate_dropped, 0u);
}

TEST(MeshIo, TheExtentIsCheckedBeforeTheVerticesAreJoined) {
  TempDir dir;
  // A 25 mm box written in metres and read as millimetres: 0.025 mm across, where the 1 um weld
  // would join corners 0.008 mm apart. The check sees the size first, and may refuse it.
  saveMesh(dir.file("box.stl"), testBox(), 1.0);
  double seen_m = 0;
  const auto check = [&](double extent_m) {
    seen_m = extent_m;
    throw InputError("refused");
  };
  EXPECT_THROW(loadGroupedMesh(dir.file("box.stl"), units::kMillimetre, check), InputError);
  const double diagonal_m = (Vec3(0.0129, 0.0173, 0.0251) - Vec3(-0.0123, 0.0041, 0.0007)).norm();
  EXPECT_THAT(seen_m, IsRelNear(diagonal_m * units::kMillimetre, 1e-6));  // float coordinates
}

TEST(MeshIo, ANonFiniteVertexIsAnErrorNamingIt) {
  // A tetrahedron with a NaN coordinate: its volume is NaN, and the closed-solid check that reads
  // it had no reason to give (an empty "needs a closed solid: ").
  TempDir dir;
  const std::string path = dir.write(
      "nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  const InputError e =
      quern::testing::expectInputError([&] { loadMesh(path, units::kMillimetre); });
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.what(), ::testing::HasSubstr("is not a finite number (nan"));
}

TEST(MeshIo, MissingFileNamesTheFile) {
  const std::string path = "/nonexistent/quern/jaw.stl";
  const InputError e =
      quern::testing::expectInputError([&] { loadMesh(path, units::kMillimetre); });
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.what(), ::testing::HasSubstr(path));
  EXPECT_THAT(e.what(), ::testing::HasSubstr("not found"));
}

TEST(MeshIo, UnreadableFileNamesTheFile) {
  TempDir dir;
  const std::string path = dir.write("garbage.stl", "this is not a mesh\n");
  const InputError e =
      quern::testing::expectInputError([&] { loadMesh(path, units::kMillimetre); });
  EXPECT_EQ(e.file(), path);
}

// Assimp 5.2.5 reads out of bounds on such a file (found by fuzz_mesh_ply): refused before it.
TEST(MeshIo, PlyHeaderWithoutEndHeaderOrWithBinaryBytesIsRefused) {
  TempDir dir;
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 8\n";
  const std::string open = dir.write("open.ply", header + "property float x\n");
  EXPECT_THAT(quern::testing::expectInputError([&] { loadMesh(open, units::kMillimetre); }).what(),
              ::testing::HasSubstr("without an end_header line"));
  const std::string binary =
      dir.write("binary.ply", header + "comment \x8c\xdf\nproperty float x\nend_header\n");
  EXPECT_THAT(
      quern::testing::expectInputError([&] { loadMesh(binary, units::kMillimetre); }).what(),
      ::testing::HasSubstr("not text"));
}

// The header's grammar, and counts that the data after it cannot hold: an ASCII vertex of three
// floats takes at least 6 bytes ("0 0 0\n") and a face list at least 2 (its count), so 4 vertices
// and 1 face need 26 of the 32 bytes given, and 7 vertices (42) do not fit.
TEST(MeshIo, PlyHeaderGrammarAndCountsAreChecked) {
  TempDir dir;
  const std::string data = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n";  // 32 bytes
  auto ply = [&](const std::string& vertices, const std::string& extra) {
    return "ply\nformat ascii 1.0\nelement vertex " + vertices +
           "\nproperty float x\nproperty float y\nproperty float z\n" + extra +
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + data;
  };
  EXPECT_EQ(loadMesh(dir.write("ok.ply", ply("4", "")), units::kMillimetre).triangleCount(), 1u);
  struct Case {
    std::string text, says;
    int line;
  } cases[] = {
      {ply("7", ""), "7 'vertex' records, more than its 32 bytes", -1},
      {ply("4", "element 44face 1\n"), "'element <name> <count>'", 7},
      {ply("4", "property quad q\n"), "a property is", 7},
      {ply("4", "vertex 4\n"), "unknown line 'vertex'", 7},
      {ply("4", "element vertex 4\n"), "declared twice", 7},
  };
  for (const Case& c : cases) {
    const InputError e = quern::testing::expectInputError(
        [&] { loadMesh(dir.write("bad.ply", c.text), units::kMillimetre); });
    EXPECT_THAT(e.what(), ::testing::HasSubstr(c.says)) << c.text;
    EXPECT_EQ(e.line(), c.line) << c.text;
  }
}

TEST(MeshIo, UnsupportedExtensionOnSave) {
  TempDir dir;
  const std::string path = dir.file("box.xyz");
  const InputError e =
      quern::testing::expectInputError([&] { saveMesh(path, testBox(), units::kMillimetre); });
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.what(), ::testing::HasSubstr("unsupported"));
}

}  // namespace
}  // namespace quern::io
