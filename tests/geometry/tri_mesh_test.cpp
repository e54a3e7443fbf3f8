// Unit tests of engine/geometry/tri_mesh: normals, areas, bounds, append, transforms, welding.
#include "engine/geometry/tri_mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "engine/core/tolerances.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

// Areas and normals are a cross product and a square root away from exact inputs: a few ulps.
constexpr double kRelFp = 1e-13;
// Sums of many triangle areas accumulate one rounding per term: 1e-12 relative for < 10^4 terms.
constexpr double kRelSum = 1e-12;

TriMesh oneTriangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  TriMesh m;
  m.vertices = {a, b, c};
  m.triangles = {Tri(0, 1, 2)};
  return m;
}

TEST(TriMesh, NormalAndAreaOfRightTriangle) {
  // Legs 3 and 4 mm in the xy plane, counter-clockwise seen from +z.
  const TriMesh m = oneTriangle(Vec3(0, 0, 0), Vec3(3e-3, 0, 0), Vec3(0, 4e-3, 0));
  EXPECT_THAT(triangleNormal(m, 0), IsNearVec(Vec3::UnitZ(), kRelFp));
  EXPECT_THAT(triangleArea(m, 0), IsRelNear(0.5 * 3e-3 * 4e-3, kRelFp));
}

TEST(TriMesh, NormalFollowsWindingAndIsUnitForArbitraryTriangles) {
  testing::Random rng(11);
  for (int i = 0; i < 200; ++i) {
    const Vec3 a = rng.inBox(Vec3::Constant(-1), Vec3::Constant(1));
    const Vec3 b = rng.inBox(Vec3::Constant(-1), Vec3::Constant(1));
    const Vec3 c = rng.inBox(Vec3::Constant(-1), Vec3::Constant(1));
    TriMesh m = oneTriangle(a, b, c);
    const Vec3 n = triangleNormal(m, 0);
    EXPECT_NEAR(n.norm(), 1.0, kRelFp);
    // Orthogonal to both edges.
    EXPECT_NEAR(n.dot((b - a).normalized()), 0.0, 1e-12);
    EXPECT_NEAR(n.dot((c - a).normalized()), 0.0, 1e-12);
    // Heron's formula: an independent area.
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm(),
                 s = 0.5 * (la + lb + lc);
    const double heron = std::sqrt(std::max(0.0, s * (s - la) * (s - lb) * (s - lc)));
    // Heron loses relative accuracy for slivers ~ eps / (relative height); random triangles are
    // well shaped enough that 1e-8 holds with a wide margin.
    EXPECT_NEAR(triangleArea(m, 0), heron, 1e-8 * std::max(heron, 1e-6));
    flipOrientation(m);
    EXPECT_THAT(triangleNormal(m, 0), IsNearVec(-n, kRelFp));
  }
}

TEST(TriMesh, DegenerateTriangleHasZeroNormalAndArea) {
  const TriMesh collapsed = oneTriangle(Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(1, 2, 3));
  EXPECT_EQ(triangleNormal(collapsed, 0), Vec3::Zero());
  EXPECT_EQ(triangleArea(collapsed, 0), 0.0);
}

TEST(TriMesh, VertexAreasSumToSurfaceAreaOfBox) {
  const Vec3 lo(-1e-2, 0, 2e-3), hi(2e-2, 5e-3, 7e-3);
  const TriMesh box = makeBox(lo, hi, Eigen::Vector3i(5, 3, 4));
  const Vec3 e = hi - lo;
  const double analytic = 2.0 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x());
  EXPECT_THAT(surfaceArea(box), IsRelNear(analytic, kRelSum));
  const std::vector<double> areas = vertexAreas(box);
  ASSERT_EQ(areas.size(), box.vertexCount());
  double sum = 0;
  for (double a : areas) {
    EXPECT_GT(a, 0.0);
    sum += a;
  }
  EXPECT_THAT(sum, IsRelNear(analytic, kRelSum));
}

TEST(TriMesh, VertexAreaIsAThirdOfEachIncidentTriangle) {
  // Two triangles sharing the edge 1-2: the shared vertices get a third of both.
  TriMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
  m.triangles = {Tri(0, 1, 2), Tri(1, 3, 2)};
  const std::vector<double> a = vertexAreas(m);
  EXPECT_NEAR(a[0], 0.5 / 3, kRelFp);
  EXPECT_NEAR(a[1], 1.0 / 3, kRelFp);
  EXPECT_NEAR(a[2], 1.0 / 3, kRelFp);
  EXPECT_NEAR(a[3], 0.5 / 3, kRelFp);
}

TEST(TriMesh, BoundingBoxIsExactAndEmptyForNoVertices) {
  const Vec3 lo(-3e-3, 1e-3, -7e-3), hi(4e-3, 2e-3, 9e-3);
  const Aabb box = boundingBox(makeBox(lo, hi, Eigen::Vector3i(2, 2, 2)));
  EXPECT_EQ(box.min, lo);  // the grid corners are the given coordinates, no arithmetic
  EXPECT_EQ(box.max, hi);
  EXPECT_TRUE(boundingBox(TriMesh{}).empty());
  EXPECT_EQ(box.squaredDistance(box.centre()), 0.0);
  EXPECT_NEAR(box.squaredDistance(hi + Vec3(3e-3, 4e-3, 0)), 25e-6, 1e-18);
}

TEST(TriMesh, AppendShiftsIndicesOfTheSecondMesh) {
  const TriMesh a = makeBox(Vec3::Zero(), Vec3::Ones(), Eigen::Vector3i(1, 1, 1));
  const TriMesh b = makeIcosphere(Vec3(3, 0, 0), 0.5, 1);
  TriMesh c = a;
  append(c, b);
  ASSERT_EQ(c.vertexCount(), a.vertexCount() + b.vertexCount());
  ASSERT_EQ(c.triangleCount(), a.triangleCount() + b.triangleCount());
  for (std::size_t t = 0; t < b.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(c.corner(a.triangleCount() + t, k), b.corner(t, k));
  for (std::size_t t = 0; t < a.triangleCount(); ++t) EXPECT_EQ(c.triangles[t], a.triangles[t]);
  int components = 0;
  triangleComponents(c, &components);
  EXPECT_EQ(components, 2);
  EXPECT_TRUE(diagnose(c).closedSolid());
}

TEST(TriMesh, TransformedMapsVerticesAndKeepsAreasAndNormals) {
  testing::Random rng(5);
  const TriMesh m = makeIcosphere(Vec3(0.01, 0.02, 0.03), 0.02, 2);
  const Iso3 X = rng.transform(0.1);
  const TriMesh t = transformed(m, X);
  ASSERT_EQ(t.triangles, m.triangles);
  for (std::size_t i = 0; i < m.vertexCount(); ++i)
    EXPECT_THAT(t.vertices[i], IsNearVec(X * m.vertices[i], 0.0));
  // A rigid motion keeps areas; normals rotate with the linear part.
  EXPECT_THAT(surfaceArea(t), IsRelNear(surfaceArea(m), kRelSum));
  for (std::size_t k = 0; k < m.triangleCount(); ++k)
    EXPECT_THAT(triangleNormal(t, k), IsNearVec(X.linear() * triangleNormal(m, k), 1e-12));
  // The round trip returns the vertices up to rounding at the 0.1 m translation scale.
  const TriMesh back = transformed(t, X.inverse());
  for (std::size_t i = 0; i < m.vertexCount(); ++i)
    EXPECT_THAT(back.vertices[i], IsNearVec(m.vertices[i], 1e-15));
}

TEST(TriMesh, ScaleMultipliesAreasBySquare) {
  TriMesh m = makeBox(Vec3::Zero(), Vec3(1, 2, 3), Eigen::Vector3i(1, 2, 3));
  const double before = surfaceArea(m);
  scale(m, 1e-3);
  EXPECT_THAT(surfaceArea(m), IsRelNear(1e-6 * before, kRelSum));
  EXPECT_THAT(boundingBox(m).max, IsNearVec(Vec3(1e-3, 2e-3, 3e-3), 1e-18));
}

// An STL-style triangle soup: every triangle gets its own three vertex copies, each moved by up
// to `jitter_m` in every coordinate.
TriMesh soup(const TriMesh& mesh, double jitter_m, testing::Random& rng) {
  TriMesh s;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    for (int k = 0; k < 3; ++k)
      s.vertices.push_back(mesh.corner(t, k) +
                           rng.inBox(Vec3::Constant(-jitter_m), Vec3::Constant(jitter_m)));
    const int b = static_cast<int>(3 * t);
    s.triangles.emplace_back(b, b + 1, b + 2);
  }
  return s;
}

TEST(TriMesh, WeldVerticesRejoinsTriangleSoupIntoClosedSolid) {
  testing::Random rng(7);
  const TriMesh box = makeBox(Vec3(0, 0, 0), Vec3(0.02, 0.01, 0.015), Eigen::Vector3i(4, 2, 3));
  // Copies of one vertex lie within 2 jitter of each other per coordinate, sqrt(3) * 2 * jitter
  // in distance: a jitter of weld/4 keeps every cluster inside the weld radius, and the grid
  // spacing (> 3 mm) keeps distinct vertices far outside it.
  const double weld = tol::kWeld_m;
  TriMesh s = soup(box, weld / 4, rng);
  ASSERT_FALSE(diagnose(s).closed());
  weldVertices(s, weld);
  EXPECT_EQ(s.vertexCount(), box.vertexCount());
  EXPECT_EQ(s.triangleCount(), box.triangleCount());
  const MeshDiagnosis d = diagnose(s);
  EXPECT_TRUE(d.closedSolid()) << d.problems();
  // Every welded vertex is one of the originals, moved by at most the jitter.
  for (const Vec3& v : s.vertices) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& o : box.vertices) best = std::min(best, (v - o).norm());
    EXPECT_LE(best, std::sqrt(3.0) * weld / 4);
  }
}

TEST(TriMesh, WeldVerticesKeepsVerticesFartherThanTheRadius) {
  TriMesh m;
  const double weld = 1e-6;
  // Same x, 2 weld apart in y: the x sweep sees them, the distance test must keep them apart.
  m.vertices = {Vec3(0, 0, 0), Vec3(0, 2 * weld, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)};
  m.triangles = {Tri(0, 2, 3), Tri(1, 3, 2)};
  weldVertices(m, weld);
  EXPECT_EQ(m.vertexCount(), 4u);
  EXPECT_EQ(m.triangleCount(), 2u);
}

TEST(TriMesh, WeldVerticesDropsTrianglesThatCollapse) {
  TriMesh m;
  const double weld = 1e-6;
  // Triangle 1 has two corners 0.1 weld apart: after welding it has a repeated index.
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1 + 0.1 * weld, 0, 0),
                Vec3(1, 1, 0)};
  m.triangles = {Tri(0, 1, 2), Tri(1, 3, 4), Tri(1, 4, 2)};
  weldVertices(m, weld);
  EXPECT_EQ(m.vertexCount(), 4u);
  ASSERT_EQ(m.triangleCount(), 2u);
  for (const Tri& t : m.triangles) {
    const std::set<int> ids{t[0], t[1], t[2]};
    EXPECT_EQ(ids.size(), 3u);
    for (int k = 0; k < 3; ++k) EXPECT_LT(t[k], 4);
  }
  EXPECT_THAT(surfaceArea(m), IsRelNear(1.0, kRelFp));
}

TEST(TriMesh, WeldVerticesIsIdempotentOnACleanMesh) {
  TriMesh m = makeIcosphere(Vec3::Zero(), 0.01, 2);
  const TriMesh before = m;
  weldVertices(m, tol::kWeld_m);
  EXPECT_EQ(m.vertices, before.vertices);
  EXPECT_EQ(m.triangles, before.triangles);
}

}  // namespace
}  // namespace quern
