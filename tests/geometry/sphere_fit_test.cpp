// Unit tests of engine/geometry/sphere_fit: exact, noisy and partial (cap) data, and the invalid
// inputs the header documents (fewer than 4 points, a planar set).
#include "engine/geometry/sphere_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/tolerances.h"
#include "engine/core/units.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

// Exact data: Gauss-Newton converges quadratically to rounding (1e-16 x 0.1 m); one reference
// length (1 nm) leaves eight orders of margin while still being 1e-5 of a contact penetration.
constexpr double kExact_m = tol::kLength_m;

std::vector<Vec3> onSphere(const Vec3& c, double r, int n, testing::Random& rng,
                           double max_polar_rad = units::kPi, const Vec3& pole = Vec3::UnitY(),
                           double noise_m = 0.0) {
  // Uniform on the cap around `pole` of half-angle max_polar_rad (cos(theta) uniform).
  const Mat3 R = Quat::FromTwoVectors(Vec3::UnitZ(), pole).toRotationMatrix();
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const double ct = rng.uniform(std::cos(max_polar_rad), 1.0);
    const double st = std::sqrt(std::max(0.0, 1 - ct * ct));
    const double phi = rng.uniform(0, 2 * units::kPi);
    const Vec3 u = R * Vec3(st * std::cos(phi), st * std::sin(phi), ct);
    pts.push_back(c + (r + (noise_m > 0 ? rng.normal(noise_m) : 0.0)) * u);
  }
  return pts;
}

TEST(SphereFit, ExactPointsGiveExactSphere) {
  testing::Random rng(1);
  const Vec3 c(0.03, -0.12, 0.045);  // the seed's occlusal sphere lies well off the origin
  const double r = 0.085;
  const SphereFit fit = fitSphere(onSphere(c, r, 200, rng));
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.points, 200u);
  EXPECT_THAT(fit.centre, IsNearVec(c, kExact_m));
  EXPECT_NEAR(fit.radius_m, r, kExact_m);
  EXPECT_LT(fit.rms_residual_m, kExact_m);
}

TEST(SphereFit, FourPointsDetermineTheSphere) {
  // A regular tetrahedron's vertices: the minimum point count.
  const Vec3 c(1e-3, 2e-3, 3e-3);
  const double r = 0.01;
  std::vector<Vec3> pts;
  for (const Vec3& v : {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)})
    pts.push_back(c + r * v.normalized());
  const SphereFit fit = fitSphere(pts);
  ASSERT_TRUE(fit.valid);
  EXPECT_THAT(fit.centre, IsNearVec(c, kExact_m));
  EXPECT_NEAR(fit.radius_m, r, kExact_m);
}

TEST(SphereFit, NoisyPointsWithinStatisticalBounds) {
  // Radial Gaussian noise sigma on N points uniform over the sphere. The Fisher information of
  // the geometric fit is sum n n^T = N/3 I for the centre and N for the radius (uncoupled for full
  // coverage), so each centre coordinate has standard deviation sigma sqrt(3/N), the radius
  // sigma / sqrt(N). Bounds at 5 standard deviations (|e|^2 / var ~ chi^2_3: P(> 25) ~ 1e-5).
  testing::Random rng(2);
  const Vec3 c(0.01, 0.02, -0.03);
  const double r = 0.05, sigma = 20e-6;  // 20 um: the scale of a scanned tooth surface
  const int n = 2000;
  const SphereFit fit = fitSphere(onSphere(c, r, n, rng, units::kPi, Vec3::UnitY(), sigma));
  ASSERT_TRUE(fit.valid);
  EXPECT_LE((fit.centre - c).norm(), 5.0 * sigma * std::sqrt(3.0 / n));
  EXPECT_NEAR(fit.radius_m, r, 5.0 * sigma / std::sqrt(n));
  // The rms residual estimates sigma; its relative spread is 1/sqrt(2N) = 1.6 %, allow 10 %.
  EXPECT_THAT(fit.rms_residual_m, IsRelNear(sigma, 0.1));
}

TEST(SphereFit, CapOfASphereGivesTheWholeSphere) {
  // Occlusal and articular surfaces cover a small cap of their sphere: 25 degrees half-angle.
  testing::Random rng(3);
  const Vec3 c(0.0, -0.1, 0.02);
  const double r = 0.12;
  const Vec3 pole = Vec3(0.2, 1.0, -0.1).normalized();
  const SphereFit fit = fitSphere(onSphere(c, r, 500, rng, 25 * units::kDegree, pole));
  ASSERT_TRUE(fit.valid);
  EXPECT_THAT(fit.centre, IsNearVec(c, kExact_m));
  EXPECT_NEAR(fit.radius_m, r, kExact_m);
}

TEST(SphereFit, NoisyCapStaysWithinItsWeakerConditioning) {
  // On a cap of half-angle a, a shift of the centre along the pole and a change of radius move the
  // points almost alike (by -cos(theta) and -1 along the normal), so what separates them is the
  // spread of cos(theta): uniform on [cos a, 1], variance (1 - cos a)^2 / 12. The information left
  // for the pole coordinate (and so for r) is N Var(cos theta) / sigma^2: a standard deviation of
  // sigma / sqrt(N Var) = 2 um here; across the pole it is N E[sin^2] / 2 / sigma^2, 0.3 um.
  // Bound both at 20 um (10 of the weaker standard deviation).
  testing::Random rng(4);
  const Vec3 c(0.0, -0.1, 0.0);
  const double r = 0.1, sigma = 5e-6;
  const int n = 4000;
  const SphereFit fit =
      fitSphere(onSphere(c, r, n, rng, 30 * units::kDegree, Vec3::UnitY(), sigma));
  ASSERT_TRUE(fit.valid);
  EXPECT_LE((fit.centre - c).norm(), 20e-6);
  EXPECT_NEAR(fit.radius_m, r, 20e-6);
  // The fit minimises the residuals, so its rms is at most the truth's, which is sigma within
  // 5 / sqrt(2N) = 5.6 % at five standard deviations.
  EXPECT_LT(fit.rms_residual_m, sigma * (1 + 5 / std::sqrt(2.0 * n)));
}

TEST(SphereFit, FewerThanFourPointsIsInvalid) {
  for (std::size_t n = 0; n < 4; ++n) {
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < n; ++i) pts.push_back(Vec3(double(i), double(i * i), 1.0));
    const SphereFit fit = fitSphere(pts);
    EXPECT_FALSE(fit.valid) << n << " points";
    EXPECT_EQ(fit.points, n);
  }
}

TEST(SphereFit, PointsOnACircleArePlanarAndInvalid) {
  // The header: "valid = false for fewer than 4 points or a planar set". Points on a circle lie
  // on infinitely many spheres (any centre on the circle's axis): no unique fit.
  testing::Random rng(5);
  std::vector<Vec3> pts;
  for (int i = 0; i < 50; ++i) {
    const double phi = rng.uniform(0, 2 * units::kPi);
    pts.push_back(Vec3(0.01 + 0.02 * std::cos(phi), 0.005, 0.02 * std::sin(phi)));
  }
  const SphereFit fit = fitSphere(pts);
  EXPECT_FALSE(fit.valid) << "centre " << fit.centre.transpose() << ", radius " << fit.radius_m;
}

TEST(SphereFit, ScatteredPlanarPointsAreInvalid) {
  testing::Random rng(6);
  const Mat3 R = rng.rotation();
  std::vector<Vec3> pts;
  for (int i = 0; i < 100; ++i)
    pts.push_back(Vec3(0.01, 0.02, 0.03) +
                  R * Vec3(rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), 0.0));
  const SphereFit fit = fitSphere(pts);
  EXPECT_FALSE(fit.valid) << "centre " << fit.centre.transpose() << ", radius " << fit.radius_m;
}

TEST(SphereFit, CoincidentPointsAreInvalid) {
  const SphereFit fit = fitSphere(std::vector<Vec3>(10, Vec3(1e-3, 2e-3, 3e-3)));
  EXPECT_FALSE(fit.valid);
}

}  // namespace
}  // namespace quern
