// Unit tests of engine/collision/aabb_tree: closest() against brute force (with the max_distance
// cut-off), intersectLine() against analytic boxes and spheres and against brute force.
#include "engine/collision/aabb_tree.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"
#include "tests/support/reference_geometry.h"

namespace quern {
namespace {

using testing::IsNearVec;

// A random triangle soup: 400 triangles of up to 4 mm in a 2 cm cube (overlapping, unconnected):
// the tree must not rely on any topology.
TriMesh triangleSoup(testing::Random& rng, int n) {
  TriMesh m;
  for (int i = 0; i < n; ++i) {
    const Vec3 centre = rng.inBox(Vec3::Constant(-0.01), Vec3::Constant(0.01));
    for (int k = 0; k < 3; ++k)
      m.vertices.push_back(centre + rng.inBox(Vec3::Constant(-2e-3), Vec3::Constant(2e-3)));
    m.triangles.emplace_back(3 * i, 3 * i + 1, 3 * i + 2);
  }
  return m;
}

std::vector<TriMesh> testMeshes(testing::Random& rng) {
  return {makeIcosphere(Vec3(1e-3, 0, -2e-3), 0.01, 3),
          makeBox(Vec3(-0.01, -0.005, -0.002), Vec3(0.01, 0.005, 0.002), Eigen::Vector3i(8, 4, 2)),
          triangleSoup(rng, 400), makeSphericalShell(Vec3::Zero(), 0.006, 0.01, 2)};
}

TEST(AabbTree, ClosestEqualsBruteForce) {
  testing::Random rng(1);
  for (const TriMesh& mesh : testMeshes(rng)) {
    for (int leaf : {1, 4, 16}) {
      const AabbTree tree(mesh, leaf);
      for (int i = 0; i < 300; ++i) {
        const Vec3 p = rng.inBox(Vec3::Constant(-0.02), Vec3::Constant(0.02));
        int brute_triangle = -1;
        const double brute = testing::bruteForceDistanceSq(mesh, p, &brute_triangle);
        const AabbTree::Hit hit = tree.closest(p);
        ASSERT_TRUE(hit.found());
        // Same corners, same arithmetic: the squared distance is bitwise the brute-force minimum
        // (the triangle may differ only on an exact tie).
        EXPECT_EQ(hit.distance_sq, brute) << "leaf " << leaf << ", point " << i;
        const Vec3 a = mesh.corner(hit.triangle, 0), b = mesh.corner(hit.triangle, 1),
                   c = mesh.corner(hit.triangle, 2);
        EXPECT_EQ(squaredDistanceToTriangle(p, a, b, c), hit.distance_sq);
        EXPECT_EQ((hit.closest.point - p).squaredNorm(), hit.distance_sq);
      }
    }
  }
}

TEST(AabbTree, MaxDistanceCutsOffFartherTriangles) {
  testing::Random rng(2);
  for (const TriMesh& mesh : testMeshes(rng)) {
    const AabbTree tree(mesh);
    for (int i = 0; i < 300; ++i) {
      const Vec3 p = rng.inBox(Vec3::Constant(-0.03), Vec3::Constant(0.03));
      const double d = std::sqrt(testing::bruteForceDistanceSq(mesh, p));
      // Just beyond the nearest triangle (1e-12 relative, far above the rounding of sqrt):
      // found and the same answer; just short of it: nothing.
      const AabbTree::Hit beyond = tree.closest(p, d * (1 + 1e-12) + 1e-18);
      ASSERT_TRUE(beyond.found()) << i;
      EXPECT_EQ(beyond.distance_sq, tree.closest(p).distance_sq);
      const AabbTree::Hit short_of = tree.closest(p, d * (1 - 1e-12));
      EXPECT_FALSE(short_of.found())
          << i << ": d = " << d << ", got " << std::sqrt(short_of.distance_sq);
      EXPECT_EQ(short_of.triangle, -1);
    }
    // Zero reach finds nothing even on the surface.
    EXPECT_FALSE(tree.closest(mesh.corner(0, 0), 0.0).found());
  }
}

TEST(AabbTree, EmptyTreeFindsNothing) {
  const AabbTree tree{TriMesh{}};
  EXPECT_TRUE(tree.empty());
  EXPECT_FALSE(tree.closest(Vec3::Zero()).found());
  EXPECT_TRUE(tree.intersectLine(Vec3::Zero(), Vec3::UnitX()).empty());
  EXPECT_TRUE(AabbTree().empty());
}

TEST(AabbTree, BoundsAreTheMeshBoundingBox) {
  const TriMesh mesh = makeIcosphere(Vec3(0.1, 0.2, 0.3), 0.05, 2);
  const AabbTree tree(mesh);
  const Aabb box = boundingBox(mesh);
  EXPECT_EQ(tree.bounds().min, box.min);
  EXPECT_EQ(tree.bounds().max, box.max);
}

// Line-triangle crossing by the plane and three edge half-spaces: independent of Moeller-Trumbore.
std::vector<double> bruteForceCrossings(const TriMesh& mesh, const Vec3& p0, const Vec3& d) {
  std::vector<double> s;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Vec3 a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const Vec3 n = (b - a).cross(c - a);
    const double den = n.dot(d);
    if (den == 0.0) continue;
    const double si = n.dot(a - p0) / den;
    const Vec3 x = p0 + si * d;
    const double e0 = (b - a).cross(x - a).dot(n), e1 = (c - b).cross(x - b).dot(n),
                 e2 = (a - c).cross(x - c).dot(n);
    if (e0 >= 0 && e1 >= 0 && e2 >= 0) s.push_back(si);
  }
  std::sort(s.begin(), s.end());
  return s;
}

TEST(AabbTree, LineThroughBoxHitsItsTwoFaces) {
  const Vec3 lo(-0.01, -0.005, -0.002), hi(0.01, 0.005, 0.002);
  const AabbTree tree(makeBox(lo, hi, Eigen::Vector3i(8, 4, 2)));
  // Along x at a generic (y, z), off every grid line and diagonal; p0 outside, on the far side.
  const Vec3 p0(0.05, 1.234e-3, -0.567e-3);
  for (const double speed : {1.0, -2.5}) {
    const Vec3 d(speed, 0, 0);
    const std::vector<AabbTree::LineHit> hits = tree.intersectLine(p0, d);
    ASSERT_EQ(hits.size(), 2u);
    std::vector<double> expected{(lo.x() - p0.x()) / speed, (hi.x() - p0.x()) / speed};
    std::sort(expected.begin(), expected.end());
    // s = (x_face - x0) / d_x: one division of cm numbers, 1e-16 relative.
    EXPECT_NEAR(hits[0].s, expected[0], 1e-16);
    EXPECT_NEAR(hits[1].s, expected[1], 1e-16);
    EXPECT_LE(hits[0].s, hits[1].s);  // sorted
  }
  // A line that misses.
  EXPECT_TRUE(tree.intersectLine(Vec3(0, 0.02, 0), Vec3(1, 0, 0)).empty());
}

TEST(AabbTree, LineThroughIcosphereHitsBetweenInBallAndSphere) {
  testing::Random rng(3);
  const Vec3 c(1e-3, 2e-3, 3e-3);
  const double r = 0.01;
  const TriMesh mesh = makeIcosphere(c, r, 3);
  const AabbTree tree(mesh);
  const double r_in = testing::inRadius(mesh, c);
  for (int i = 0; i < 200; ++i) {
    const Vec3 d = rng.unitVector();
    // Offset b from the centre across the line, below the in-radius so the line must cross.
    Vec3 across = rng.unitVector();
    across -= across.dot(d) * d;
    const double b = rng.uniform(0, 0.95) * r_in;
    const Vec3 p0 = c + b * across.normalized() - 0.03 * d;
    const std::vector<AabbTree::LineHit> hits = tree.intersectLine(p0, d);
    ASSERT_EQ(hits.size(), 2u) << i;
    for (const AabbTree::LineHit& h : hits) {
      const double rho = (p0 + h.s * d - c).norm();
      // 1e-15 of rounding around the bracket.
      EXPECT_GE(rho, r_in - 1e-15);
      EXPECT_LE(rho, r + 1e-15);
    }
    // Sphere chord: s = 0.03 -+ sqrt(r^2 - b^2); a hit at radius rho in [r_in, r] has half-chord
    // sqrt(rho^2 - b^2), so it is within sqrt(r^2 - b^2) - sqrt(r_in^2 - b^2) of the sphere's.
    const double half = std::sqrt(r * r - b * b);
    const double facet = half - std::sqrt(r_in * r_in - b * b) + 1e-15;
    EXPECT_NEAR(hits[0].s, 0.03 - half, facet);
    EXPECT_NEAR(hits[1].s, 0.03 + half, facet);
  }
}

TEST(AabbTree, IntersectLineEqualsBruteForceOnTriangleSoup) {
  testing::Random rng(4);
  const TriMesh mesh = triangleSoup(rng, 400);
  const AabbTree tree(mesh);
  for (int i = 0; i < 300; ++i) {
    const Vec3 p0 = rng.inBox(Vec3::Constant(-0.012), Vec3::Constant(0.012));
    const Vec3 d = rng.unitVector() * rng.uniform(0.5, 2.0);
    const std::vector<double> expected = bruteForceCrossings(mesh, p0, d);
    const std::vector<AabbTree::LineHit> hits = tree.intersectLine(p0, d);
    ASSERT_EQ(hits.size(), expected.size()) << "line " << i;
    for (std::size_t k = 0; k < hits.size(); ++k) {
      // Two formulas for the same crossing on cm-sized data: agree to 1e-15 in s (s ~ 1e-2).
      EXPECT_NEAR(hits[k].s, expected[k], 1e-15) << "line " << i;
      const Vec3 x = p0 + hits[k].s * d;
      const int t = hits[k].triangle;
      EXPECT_LT(
          squaredDistanceToTriangle(x, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)),
          1e-28);
    }
  }
}

TEST(AabbTree, LineThroughASharedEdgeIsOneCrossing) {
  // "Every crossing of the infinite line with the surface": the line y = z = 1/2 through a unit
  // box made of one quad (two triangles) per face crosses the surface twice, once through each
  // x face - and on those faces it passes exactly through the diagonal shared by both triangles.
  // A crossing counted once per triangle would report four hits (and break an inside/outside
  // parity count or a "first hit" test that expects distinct crossings).
  const AabbTree tree(makeBox(Vec3::Zero(), Vec3::Ones(), Eigen::Vector3i(1, 1, 1)));
  const std::vector<AabbTree::LineHit> hits = tree.intersectLine(Vec3(-1, 0.5, 0.5), Vec3::UnitX());
  std::vector<double> s;
  for (const auto& h : hits) s.push_back(h.s);
  EXPECT_EQ(hits.size(), 2u) << "crossings at s = " << ::testing::PrintToString(s);
}

}  // namespace
}  // namespace quern
