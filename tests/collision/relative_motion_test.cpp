// Unit tests of engine/collision/relative_motion: motionBound is an upper bound of the
// displacement of every point of the bounding sphere, tight for translations and rotations.
#include "engine/collision/relative_motion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsNearVec;

// Displacements of cm-scale points: rounding 1e-17 m per operation. The bound may only be
// exceeded by rounding, 1e-15 m (1e-6 of the 1 nm reference length).
constexpr double kRounding_m = 1e-15;

TEST(RelativeMotion, BoundHoldsForRandomTransformsAndPoints) {
  testing::Random rng(1);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 centre = rng.inBox(Vec3::Constant(-0.05), Vec3::Constant(0.05));
    const double radius = rng.uniform(0.001, 0.05);
    const Iso3 X_b = rng.transform(0.05);
    // From small steps (as between time steps) to large ones.
    const double scale = std::pow(10.0, rng.uniform(-6, 0));
    Iso3 X_a = X_b;
    X_a.prerotate(Eigen::AngleAxisd(scale * rng.uniform(0, 3.14159), rng.unitVector()));
    X_a.pretranslate(scale * 0.01 * rng.unitVector());
    const double bound = motionBound(X_a, X_b, centre, radius);
    for (int k = 0; k < 20; ++k) {
      // Points on the sphere's surface (the worst case of the bound's linear term) and inside.
      const Vec3 p = centre + (k % 2 ? rng.inBall(radius) : Vec3(radius * rng.unitVector()));
      EXPECT_LE((X_a * p - X_b * p).norm(), bound + kRounding_m) << "trial " << trial;
    }
  }
}

TEST(RelativeMotion, BoundIsExactForPureTranslation) {
  testing::Random rng(2);
  for (int trial = 0; trial < 100; ++trial) {
    const Iso3 X_b = rng.transform(0.05);
    Iso3 X_a = X_b;
    const Vec3 t = rng.inBall(1e-3);
    X_a.pretranslate(t);
    // Same rotation: the rotational term vanishes and every point moves by exactly |t|.
    EXPECT_NEAR(motionBound(X_a, X_b, rng.inBall(0.05), 0.03), t.norm(), kRounding_m);
  }
  EXPECT_EQ(motionBound(Iso3::Identity(), Iso3::Identity(), Vec3(1, 2, 3), 4.0), 0.0);
}

TEST(RelativeMotion, BoundIsAttainedForRotationAboutTheCentre) {
  // Rotation by theta about an axis through the centre: the points of the sphere's equator move
  // by exactly 2 r sin(theta / 2), which is the bound.
  testing::Random rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 c = rng.inBox(Vec3::Constant(-0.05), Vec3::Constant(0.05));
    const double r = 0.02, theta = rng.uniform(0, 3.1);
    const Vec3 axis = rng.unitVector();
    Iso3 X_a = Iso3::Identity();
    X_a.translate(c).rotate(Eigen::AngleAxisd(theta, axis)).translate(-c);  // rotation about c
    const double bound = motionBound(X_a, Iso3::Identity(), c, r);
    EXPECT_NEAR(bound, 2 * r * std::sin(theta / 2), 1e-15);
    Vec3 u = rng.unitVector();
    u = (u - u.dot(axis) * axis).normalized();
    const Vec3 p = c + r * u;
    EXPECT_NEAR((X_a * p - p).norm(), bound, 1e-15);
  }
}

TEST(RelativeMotion, BoundIsSymmetricAndUsesTheShortRotation) {
  testing::Random rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const Iso3 X_a = rng.transform(0.05), X_b = rng.transform(0.05);
    const Vec3 c = rng.inBall(0.05);
    EXPECT_NEAR(motionBound(X_a, X_b, c, 0.01), motionBound(X_b, X_a, c, 0.01), 1e-15);
    // Never more than the sphere's diameter plus the centre's displacement.
    EXPECT_LE(motionBound(X_a, X_b, c, 0.01), (X_a * c - X_b * c).norm() + 0.02 + 1e-15);
  }
}

TEST(RelativeMotion, VelocityAtIsRigidBodyField) {
  // Finite difference of a rigid motion X(t) = exp(t [w]) about a point and a drift v: the
  // velocity of the material point at p is v_o + w x p (1e-7 step: O(h) error ~ 1e-9 m/s).
  RelativeMotion m;
  m.w_MS_M = Vec3(0.3, -1.2, 0.7);
  m.v_MSo_M = Vec3(0.01, 0.02, -0.03);
  const double h = 1e-7;
  Iso3 X = Iso3::Identity();
  X.rotate(Eigen::AngleAxisd(h * m.w_MS_M.norm(), m.w_MS_M.normalized()));
  X.pretranslate(h * m.v_MSo_M);
  for (const Vec3& p : {Vec3(0.01, 0.02, 0.03), Vec3(-0.05, 0, 0.01)}) {
    const Vec3 fd = (X * p - p) / h;
    EXPECT_THAT(m.velocityAt(p), IsNearVec(fd, 1e-8));
  }
}

}  // namespace
}  // namespace quern
