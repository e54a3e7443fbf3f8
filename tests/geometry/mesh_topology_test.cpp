// Unit tests of engine/geometry/mesh_topology: incidence, neighbourhoods, components, diagnosis.
#include "engine/geometry/mesh_topology.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"

namespace quern {
namespace {

using testing::IsRelNear;

// The signed volume is a sum of one triple product per triangle: 1e-12 relative for < 10^4 terms.
constexpr double kRelVolume = 1e-12;

std::vector<int> row(const Adjacency& adj, std::size_t i) {
  return std::vector<int>(adj.begin(i), adj.end(i));
}

TEST(MeshTopology, VertexTrianglesListsExactlyTheIncidentTriangles) {
  const TriMesh mesh = makeBox(Vec3::Zero(), Vec3(1, 2, 3), Eigen::Vector3i(2, 3, 1));
  const Adjacency vt = vertexTriangles(mesh);
  ASSERT_EQ(vt.rows(), mesh.vertexCount());
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
    std::vector<int> expected;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
      if ((mesh.triangles[t].array() == static_cast<int>(v)).any())
        expected.push_back(static_cast<int>(t));
    std::vector<int> got = row(vt, v);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << "vertex " << v;
  }
}

TEST(MeshTopology, TriangleNeighbourhoodIsEveryTriangleSharingAVertex) {
  const TriMesh mesh = makeIcosphere(Vec3::Zero(), 1.0, 2);
  const Adjacency vt = vertexTriangles(mesh);
  const Adjacency nb = triangleNeighbourhood(mesh, vt);
  ASSERT_EQ(nb.rows(), mesh.triangleCount());
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
    std::vector<int> expected;
    const std::set<int> mine{mesh.triangles[i][0], mesh.triangles[i][1], mesh.triangles[i][2]};
    for (std::size_t j = 0; j < mesh.triangleCount(); ++j) {
      if (j == i) continue;
      for (int k = 0; k < 3; ++k)
        if (mine.count(mesh.triangles[j][k])) {
          expected.push_back(static_cast<int>(j));
          break;
        }
    }
    EXPECT_EQ(row(nb, i), expected) << "triangle " << i;  // sorted, unique, itself excluded
  }
  // On a closed triangulation with valence 5 and 6 vertices a triangle's 1-ring has 9 to 12
  // members.
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
    EXPECT_GE(nb.size(i), 9u);
    EXPECT_LE(nb.size(i), 12u);
  }
}

TEST(MeshTopology, ComponentsSeparateDisjointSolids) {
  TriMesh mesh = makeBox(Vec3::Zero(), Vec3::Ones(), Eigen::Vector3i(1, 1, 1));
  const std::size_t first = mesh.triangleCount();
  const TriMesh sphere = makeIcosphere(Vec3(5, 0, 0), 1.0, 1);
  append(mesh, sphere);
  append(mesh, makeBox(Vec3(-5, 0, 0), Vec3(-4, 1, 1), Eigen::Vector3i(2, 2, 2)));
  int count = 0;
  const std::vector<int> component = triangleComponents(mesh, &count);
  EXPECT_EQ(count, 3);
  ASSERT_EQ(component.size(), mesh.triangleCount());
  // Ids are 0, 1, 2 in order of first appearance, constant over each appended part.
  const std::size_t second = first + sphere.triangleCount();
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const int expected = t < first ? 0 : t < second ? 1 : 2;
    EXPECT_EQ(component[t], expected) << "triangle " << t;
  }
  // Without the count pointer the labels are the same.
  EXPECT_EQ(triangleComponents(mesh), component);
}

TEST(MeshTopology, ComponentsOfShellAreInnerAndOuterSphere) {
  int count = 0;
  triangleComponents(makeSphericalShell(Vec3::Zero(), 0.5, 1.0, 2), &count);
  EXPECT_EQ(count, 2);
}

TEST(MeshTopology, ClosedBoxIsAClosedSolid) {
  const Vec3 lo(-1e-3, 2e-3, 0), hi(4e-3, 5e-3, 1e-2);
  const MeshDiagnosis d = diagnose(makeBox(lo, hi, Eigen::Vector3i(3, 2, 5)));
  EXPECT_TRUE(d.closedSolid());
  EXPECT_EQ(d.problems(), "");
  EXPECT_EQ(d.boundary_edges, 0u);
  EXPECT_EQ(d.nonmanifold_edges, 0u);
  EXPECT_EQ(d.misoriented_edges, 0u);
  EXPECT_EQ(d.degenerate_triangles, 0u);
  const Vec3 e = hi - lo;
  EXPECT_THAT(d.signed_volume_m3, IsRelNear(e.prod(), kRelVolume));
}

TEST(MeshTopology, BoxWithOneTriangleRemovedHasThreeBoundaryEdges) {
  TriMesh mesh = makeBox(Vec3::Zero(), Vec3::Ones(), Eigen::Vector3i(2, 2, 2));
  mesh.triangles.erase(mesh.triangles.begin() + 5);
  const MeshDiagnosis d = diagnose(mesh);
  EXPECT_EQ(d.boundary_edges, 3u);
  EXPECT_FALSE(d.closed());
  EXPECT_FALSE(d.closedSolid());
  EXPECT_THAT(d.problems(), ::testing::HasSubstr("open surface (3 boundary edges)"));
}

TEST(MeshTopology, OneFlippedTriangleMisorientsItsThreeEdges) {
  TriMesh mesh = makeIcosphere(Vec3::Zero(), 1.0, 1);
  std::swap(mesh.triangles[7][1], mesh.triangles[7][2]);
  const MeshDiagnosis d = diagnose(mesh);
  EXPECT_TRUE(d.closed());
  EXPECT_EQ(d.misoriented_edges, 3u);
  EXPECT_FALSE(d.consistentlyOriented());
  EXPECT_FALSE(d.closedSolid());
  EXPECT_THAT(d.problems(), ::testing::HasSubstr("inconsistent orientation (3 edges)"));
}

TEST(MeshTopology, WholeMeshFlippedIsInsideOut) {
  TriMesh mesh = makeBox(Vec3::Zero(), Vec3(1, 2, 3), Eigen::Vector3i(1, 1, 1));
  flipOrientation(mesh);
  const MeshDiagnosis d = diagnose(mesh);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.consistentlyOriented());
  EXPECT_THAT(d.signed_volume_m3, IsRelNear(-6.0, kRelVolume));
  EXPECT_FALSE(d.closedSolid());
  EXPECT_EQ(d.problems(), "inside out (negative volume)");
}

TEST(MeshTopology, ThreeTrianglesOnAnEdgeAreNonManifold) {
  TriMesh mesh = makeBox(Vec3::Zero(), Vec3::Ones(), Eigen::Vector3i(1, 1, 1));
  // A fin: a new triangle on the existing edge between triangle 0's first two corners.
  const Tri t0 = mesh.triangles[0];
  mesh.vertices.push_back(Vec3(0.5, 0.5, 3.0));
  mesh.triangles.emplace_back(t0[0], t0[1], static_cast<int>(mesh.vertexCount() - 1));
  const MeshDiagnosis d = diagnose(mesh);
  EXPECT_EQ(d.nonmanifold_edges, 1u);
  EXPECT_EQ(d.boundary_edges, 2u);  // the fin's two free edges
  EXPECT_FALSE(d.closed());
  EXPECT_THAT(d.problems(), ::testing::HasSubstr("non-manifold (1 edges"));
}

TEST(MeshTopology, DegenerateTrianglesAreCounted) {
  TriMesh mesh = makeBox(Vec3::Zero(), Vec3::Ones(), Eigen::Vector3i(1, 1, 1));
  // A zero-area sliver: three collinear points.
  const int base = static_cast<int>(mesh.vertexCount());
  mesh.vertices.insert(mesh.vertices.end(), {Vec3(5, 0, 0), Vec3(6, 0, 0), Vec3(7, 0, 0)});
  mesh.triangles.emplace_back(base, base + 1, base + 2);
  EXPECT_EQ(diagnose(mesh).degenerate_triangles, 1u);
}

TEST(MeshTopology, EmptyMeshHasNoProblemsButIsNoSolid) {
  const MeshDiagnosis d = diagnose(TriMesh{});
  EXPECT_TRUE(d.closed());
  EXPECT_EQ(d.signed_volume_m3, 0.0);
  EXPECT_FALSE(d.closedSolid());
}

}  // namespace
}  // namespace quern
