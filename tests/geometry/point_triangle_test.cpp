// Unit tests of engine/geometry/point_triangle: the seven Voronoi regions with hand-made points,
// then random points and random (including sliver) triangles against dense brute-force sampling.
#include "engine/geometry/point_triangle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsNearVec;

// Closed-form points on a unit triangle: a handful of flops on O(1) numbers, 1e-15 absolute.
constexpr double kUnitFp = 1e-15;

struct Case {
  const char* name;
  Vec3 p;
  Vec3 closest;
  TriangleFeature feature;
};

// Right triangle a = 0, b = x, c = y at z = 0; points lifted by h above the plane.
TEST(PointTriangle, EachOfTheSevenRegions) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const double h = 0.3;
  const Case cases[] = {
      {"face", Vec3(0.2, 0.3, h), Vec3(0.2, 0.3, 0), TriangleFeature::kFace},
      {"face below", Vec3(0.1, 0.1, -h), Vec3(0.1, 0.1, 0), TriangleFeature::kFace},
      {"vertex 0", Vec3(-1, -0.5, h), a, TriangleFeature::kVertex0},
      {"vertex 1", Vec3(2, -0.5, h), b, TriangleFeature::kVertex1},
      {"vertex 2", Vec3(-0.5, 2, h), c, TriangleFeature::kVertex2},
      {"edge 01", Vec3(0.4, -1, h), Vec3(0.4, 0, 0), TriangleFeature::kEdge01},
      {"edge 12", Vec3(1, 0.8, h), Vec3(0.6, 0.4, 0), TriangleFeature::kEdge12},
      {"edge 20", Vec3(-1, 0.7, h), Vec3(0, 0.7, 0), TriangleFeature::kEdge20},
  };
  for (const Case& k : cases) {
    const ClosestOnTriangle q = closestPointOnTriangle(k.p, a, b, c);
    EXPECT_THAT(q.point, IsNearVec(k.closest, kUnitFp)) << k.name;
    EXPECT_EQ(q.feature, k.feature) << k.name;
    EXPECT_NEAR(q.u + q.v + q.w, 1.0, kUnitFp) << k.name;
    EXPECT_THAT(Vec3(q.u * a + q.v * b + q.w * c), IsNearVec(k.closest, kUnitFp)) << k.name;
    EXPECT_NEAR(squaredDistanceToTriangle(k.p, a, b, c), (k.p - k.closest).squaredNorm(), kUnitFp)
        << k.name;
  }
}

TEST(PointTriangle, PointOnTheTriangleIsItsOwnClosestPoint) {
  const Vec3 a(0.1, 0.2, 0.3), b(0.4, 0.1, 0.2), c(0.2, 0.5, 0.1);
  const Vec3 p = 0.2 * a + 0.3 * b + 0.5 * c;
  const ClosestOnTriangle q = closestPointOnTriangle(p, a, b, c);
  EXPECT_EQ(q.feature, TriangleFeature::kFace);
  EXPECT_THAT(q.point, IsNearVec(p, kUnitFp));
  EXPECT_NEAR(q.u, 0.2, 1e-14);
  EXPECT_NEAR(q.v, 0.3, 1e-14);
  EXPECT_NEAR(q.w, 0.5, 1e-14);
}

TEST(PointTriangle, CollinearTriangleGivesDistanceToItsSegment) {
  // A fully degenerate triangle (a zero-area sliver) still answers with its hull segment [a, c].
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  for (const Vec3& p :
       {Vec3(0.5, 1, 0), Vec3(1.5, 1, 0.3), Vec3(-1, 0.2, 0), Vec3(3, -1, 0), Vec3(1, 0, 2)}) {
    const ClosestOnTriangle q = closestPointOnTriangle(p, a, b, c);
    const Vec3 expected(std::clamp(p.x(), 0.0, 2.0), 0, 0);
    EXPECT_TRUE(q.point.allFinite());
    EXPECT_THAT(q.point, IsNearVec(expected, kUnitFp)) << p.transpose();
  }
}

enum class Shape { kRandom, kNeedle, kCap };

// Random triangles of three kinds: well spread, needles (two corners 1e-4 apart) and caps (one
// corner 1e-4 of the length off the opposite edge): slivers in both senses.
std::array<Vec3, 3> randomTriangle(testing::Random& rng, Shape shape) {
  const Vec3 lo = Vec3::Constant(-1e-2), hi = Vec3::Constant(1e-2);  // a 2 cm cube, jaw scale
  Vec3 a = rng.inBox(lo, hi), b = rng.inBox(lo, hi), c = rng.inBox(lo, hi);
  const double s = 1e-4;
  if (shape == Shape::kNeedle) b = a + s * (b - a).norm() * rng.unitVector();
  if (shape == Shape::kCap)
    c = a + rng.uniform(0.1, 0.9) * (b - a) + s * (b - a).norm() * rng.unitVector();
  return {a, b, c};
}

TEST(PointTriangle, NeverFartherThanDenseSamplingAndOptimal) {
  // Brute force: the minimum over the barycentric grid (i/n, j/n), i + j <= n. Every point of the
  // triangle lies in a grid cell, within the cell's longest edge (the triangle's longest edge / n)
  // of a sample, so   exact <= brute <= exact + max_edge / n.
  // The exact result must never be beaten by a sample: allow only rounding, 1e-15 of the 1 cm
  // scale (in squared distance, 2 x 1e-17 m x distance).
  testing::Random rng(2024);
  constexpr int kGrid = 120;
  constexpr double kRounding_m = 1e-17;
  int counts[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    const Shape shape = static_cast<Shape>(trial % 3);
    const auto [a, b, c] = randomTriangle(rng, shape);
    const double max_edge = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    for (int k = 0; k < 12; ++k) {
      // Points near the triangle, so that every region is visited.
      const Vec3 p = (a + b + c) / 3.0 + rng.inBox(Vec3::Constant(-1.2e-2), Vec3::Constant(1.2e-2));
      const ClosestOnTriangle q = closestPointOnTriangle(p, a, b, c);
      ++counts[static_cast<int>(q.feature)];
      const double exact = (q.point - p).norm();
      double brute = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= kGrid; ++i)
        for (int j = 0; i + j <= kGrid; ++j) {
          const Vec3 s = a + (double(i) / kGrid) * (b - a) + (double(j) / kGrid) * (c - a);
          brute = std::min(brute, (s - p).norm());
        }
      ASSERT_GE(brute, exact - kRounding_m * 100)
          << "trial " << trial << ": a sample is closer than the exact point";
      ASSERT_LE(brute, exact + max_edge / kGrid + kRounding_m) << "trial " << trial;
      // Barycentric weights: a convex combination reproducing the point.
      EXPECT_NEAR(q.u + q.v + q.w, 1.0, 1e-12);
      for (double w : {q.u, q.v, q.w}) {
        EXPECT_GE(w, -1e-12);
        EXPECT_LE(w, 1.0 + 1e-12);
      }
      EXPECT_THAT(Vec3(q.u * a + q.v * b + q.w * c), IsNearVec(q.point, 1e-15));
      EXPECT_NEAR(squaredDistanceToTriangle(p, a, b, c), exact * exact, 1e-18);
    }
  }
  // The sample visited every region.
  for (int f = 0; f < 7; ++f) EXPECT_GT(counts[f], 0) << "feature " << f << " never seen";
}

TEST(PointTriangle, ResidualIsOrthogonalToTheReportedFeature) {
  // First-order optimality: p - q is normal to the face, orthogonal to the edge, or (at a vertex)
  // makes a non-acute angle with both edges leaving it. Tolerance: rounding of a dot product of
  // 1 cm vectors, relative 1e-12 of |p - q| |edge| (slivers included).
  testing::Random rng(99);
  for (int trial = 0; trial < 3000; ++trial) {
    const auto [a, b, c] = randomTriangle(rng, static_cast<Shape>(trial % 3));
    const Vec3 p = (a + b + c) / 3.0 + rng.inBox(Vec3::Constant(-1.5e-2), Vec3::Constant(1.5e-2));
    const ClosestOnTriangle q = closestPointOnTriangle(p, a, b, c);
    const Vec3 r = p - q.point;
    const double scale = 1e-12 * r.norm();
    auto orthogonal = [&](const Vec3& e) {
      EXPECT_NEAR(r.dot(e), 0.0, scale * e.norm()) << "trial " << trial;
    };
    auto obtuse = [&](const Vec3& e) {
      EXPECT_LE(r.dot(e), scale * e.norm()) << "trial " << trial;
    };
    switch (q.feature) {
      case TriangleFeature::kFace:
        orthogonal(b - a), orthogonal(c - a);
        break;
      case TriangleFeature::kEdge01:
        orthogonal(b - a), obtuse(c - q.point);
        break;
      case TriangleFeature::kEdge12:
        orthogonal(c - b), obtuse(a - q.point);
        break;
      case TriangleFeature::kEdge20:
        orthogonal(a - c), obtuse(b - q.point);
        break;
      case TriangleFeature::kVertex0:
        obtuse(b - a), obtuse(c - a);
        break;
      case TriangleFeature::kVertex1:
        obtuse(a - b), obtuse(c - b);
        break;
      case TriangleFeature::kVertex2:
        obtuse(a - c), obtuse(b - c);
        break;
    }
  }
}

}  // namespace
}  // namespace quern
