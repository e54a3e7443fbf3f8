// Unit tests of engine/dynamics/rigid_body: Bullet's semi-implicit Euler under constant force
// and torque, velocity setters, pose, inertia, and that the body never sleeps.
#include "engine/dynamics/rigid_body.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

constexpr double kMass_kg = 0.2;
const Vec3 kInertia(2e-4, 3e-4, 4e-4);
constexpr double kDt_s = 1e-4;

RigidBodySettings settings(const Iso3& X_WL0 = Iso3::Identity()) {
  RigidBodySettings s;
  s.mass_kg = kMass_kg;
  s.principal_inertia_kg_m2 = kInertia;
  s.X_WL0 = X_WL0;
  return s;
}

TEST(RigidBody, StartsAtItsInitialPoseAtRest) {
  testing::Random rng(1);
  const Iso3 X0 = rng.transform(0.05);
  const RigidBody body(settings(X0));
  EXPECT_THAT(body.pose().translation(), IsNearVec(X0.translation(), 1e-17));
  EXPECT_LE((body.pose().linear() - X0.linear()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(body.linearVelocity(), Vec3::Zero());
  EXPECT_EQ(body.angularVelocity(), Vec3::Zero());
  EXPECT_THAT(body.mass(), IsRelNear(kMass_kg, 1e-15));
  // Inertia in world axes: R diag(I) R^T.
  const Mat3 expected = X0.linear() * kInertia.asDiagonal() * X0.linear().transpose();
  EXPECT_LE((body.inertiaWorld() - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(RigidBody, ConstantForceFollowsSemiImplicitEulerExactly) {
  // v_n = a dt n and x_n = x_0 + a dt^2 n (n + 1) / 2: symplectic Euler updates the velocity
  // first, then the position with the new velocity. (Explicit Euler would give n (n - 1) / 2,
  // the exact solution n^2 / 2.) Rounding over 1000 steps: 1e-12 relative.
  const Vec3 x0(0.01, -0.02, 0.03);
  Iso3 X0 = Iso3::Identity();
  X0.translation() = x0;
  RigidBody body(settings(X0));
  const Vec3 F(0.3, -1.2, 0.5);
  const Vec3 a = F / kMass_kg;
  for (int n = 1; n <= 1000; ++n) {
    body.step(kDt_s, F, Vec3::Zero());
    if (n % 100 == 0 || n <= 3) {
      EXPECT_THAT(body.linearVelocity(),
                  IsNearVec(Vec3(a * kDt_s * n), 1e-12 * a.norm() * kDt_s * n))
          << n;
      const Vec3 dx = a * kDt_s * kDt_s * 0.5 * n * (n + 1);
      EXPECT_THAT(Vec3(body.pose().translation() - x0), IsNearVec(dx, 1e-12 * dx.norm() + 1e-17))
          << n;
    }
  }
  EXPECT_EQ(body.angularVelocity(), Vec3::Zero());
}

TEST(RigidBody, TorqueAboutAPrincipalAxisGivesTOverI) {
  // Each principal axis in turn, with the body frame turned in the world: omega_n = T / I dt n
  // along the axis (no gyroscopic term about a principal axis), and the rotation angle after n
  // steps is T / I dt^2 n (n + 1) / 2.
  testing::Random rng(2);
  const Iso3 X0 = rng.transform(0.05);
  for (int k = 0; k < 3; ++k) {
    RigidBody body(settings(X0));
    const Vec3 axis_W = X0.linear().col(k);
    const double T = 2e-3;  // N m
    const int steps = 500;
    for (int n = 0; n < steps; ++n) body.step(kDt_s, Vec3::Zero(), T * axis_W);
    const double alpha = T / kInertia[k];
    EXPECT_THAT(body.angularVelocity(),
                IsNearVec(Vec3(alpha * kDt_s * steps * axis_W), 1e-10 * alpha * kDt_s * steps))
        << k;
    const Eigen::AngleAxisd turned(body.pose().linear() * X0.linear().transpose());
    const double angle = alpha * kDt_s * kDt_s * 0.5 * steps * (steps + 1);
    // Bullet integrates the orientation by the exponential map of omega dt: the angle adds up
    // exactly as the positions do, to rounding of the quaternion products (1e-10 relative).
    EXPECT_THAT(turned.angle(), IsRelNear(angle, 1e-10)) << k;
    EXPECT_NEAR(std::abs(turned.axis().dot(axis_W)), 1.0, 1e-10) << k;
    EXPECT_THAT(body.pose().translation(), IsNearVec(X0.translation(), 1e-16));  // torque only
  }
}

TEST(RigidBody, SetVelocityThenDriftsUniformly) {
  RigidBody body(settings());
  const Vec3 v(0.01, -0.02, 0.005);
  body.setVelocity(v, Vec3::Zero());
  EXPECT_EQ(body.linearVelocity(), v);
  for (int n = 0; n < 100; ++n) body.step(kDt_s, Vec3::Zero(), Vec3::Zero());
  EXPECT_THAT(body.linearVelocity(), IsNearVec(v, 1e-18));
  EXPECT_THAT(body.pose().translation(), IsNearVec(Vec3(100 * kDt_s * v), 1e-16));
  const Vec3 w(0, 0, 0.5);
  body.setVelocity(Vec3::Zero(), w);
  EXPECT_EQ(body.angularVelocity(), w);
  EXPECT_EQ(body.linearVelocity(), Vec3::Zero());
}

TEST(RigidBody, NeverSleeps) {
  // Bullet deactivates a body resting longer than 2 s below its sleeping thresholds. After 3 s
  // of rest (30000 steps of 0.1 ms) a force must still move it.
  RigidBody body(settings());
  for (int n = 0; n < 30000; ++n) body.step(kDt_s, Vec3::Zero(), Vec3::Zero());
  EXPECT_EQ(body.pose().translation(), Vec3::Zero());
  const Vec3 F(0, 0.5, 0);
  body.step(kDt_s, F, Vec3::Zero());
  EXPECT_THAT(body.linearVelocity(), IsNearVec(Vec3(F / kMass_kg * kDt_s), 1e-15));
  EXPECT_THAT(body.pose().translation(), IsNearVec(Vec3(F / kMass_kg * kDt_s * kDt_s), 1e-18));
  // And a slow drift (below Bullet's default 0.8 m/s sleeping threshold) is kept going.
  RigidBody slow(settings());
  slow.setVelocity(Vec3(1e-4, 0, 0), Vec3(0, 1e-3, 0));
  for (int n = 0; n < 30000; ++n) slow.step(kDt_s, Vec3::Zero(), Vec3::Zero());
  EXPECT_THAT(slow.linearVelocity(), IsNearVec(Vec3(1e-4, 0, 0), 1e-18));
  EXPECT_THAT(slow.pose().translation(), IsNearVec(Vec3(3e-4, 0, 0), 1e-15));
}

TEST(RigidBody, ForcesDoNotAccumulateAcrossSteps) {
  // A force applied in one step only: the velocity gains F dt / m once.
  RigidBody body(settings());
  const Vec3 F(1.0, 0, 0);
  body.step(kDt_s, F, Vec3::Zero());
  body.step(kDt_s, Vec3::Zero(), Vec3::Zero());
  body.step(kDt_s, Vec3::Zero(), Vec3::Zero());
  EXPECT_THAT(body.linearVelocity(), IsNearVec(Vec3(F / kMass_kg * kDt_s), 1e-15));
}

}  // namespace
}  // namespace quern
