// Unit tests of engine/contact/friction.h: anchor creation, stick, slip capped at mu f_n with the
// return mapping, tangential projection, and release.
#include "engine/contact/friction.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

constexpr double kK_N_per_m = 60000.0;  // the seed's per-node stiffness
// Positions are ~1 cm, where an ulp is 1.7e-18 m: a stretch p - a carries a few of them,
// 1e-17 m, and the force k_t times that, 6e-13 N. The cap itself is a rescaling of the force by
// mu f_n / |f|: relative 1e-14 (a norm and a division).
constexpr double kPositionFp_m = 1e-17;
constexpr double kForceFp_N = kK_N_per_m * kPositionFp_m;
constexpr double kRelFp = 1e-14;

FrictionSettings settings(double mu, double ratio = 1.0) {
  FrictionSettings s;
  s.mu = mu;
  s.stick_stiffness_ratio = ratio;
  return s;
}

TEST(Friction, FirstContactSetsTheAnchorWithZeroForce) {
  FrictionAnchor anchor;
  const Vec3 p(1e-3, 2e-3, 3e-3);
  const Vec3 f = frictionForce(settings(0.3), kK_N_per_m, 1.0, p, Vec3::UnitY(), anchor).f_M;
  EXPECT_EQ(f, Vec3::Zero());
  EXPECT_TRUE(anchor.valid);
  EXPECT_EQ(anchor.a_M, p);
}

TEST(Friction, NoFrictionOrNoNormalForceReleasesTheAnchor) {
  FrictionAnchor anchor{Vec3(1, 2, 3), true};
  EXPECT_EQ(frictionForce(settings(0.0), kK_N_per_m, 1.0, Vec3::Zero(), Vec3::UnitY(), anchor).f_M,
            Vec3::Zero());
  EXPECT_FALSE(anchor.valid);
  anchor.valid = true;
  EXPECT_EQ(frictionForce(settings(0.3), kK_N_per_m, 0.0, Vec3::Zero(), Vec3::UnitY(), anchor).f_M,
            Vec3::Zero());
  EXPECT_FALSE(anchor.valid);
}

TEST(Friction, StickBelowTheCapIsALinearSpring) {
  // Tangential stretch u: f = -k_t u while k_t |u| <= mu f_n. With f_n = 1.2 N, mu = 0.3 the cap is
  // 0.36 N, reached at 6 um for k_t = k.
  const Vec3 n = Vec3(0.0, 1.0, 0.0);
  const Vec3 a(0.01, 0.0, 0.02);
  for (const double ratio : {1.0, 0.25}) {
    FrictionAnchor anchor;
    frictionForce(settings(0.3, ratio), kK_N_per_m, 1.2, a, n, anchor);
    const Vec3 u(3e-6, 0.0, -1e-6);  // 3.2 um
    const Vec3 f = frictionForce(settings(0.3, ratio), kK_N_per_m, 1.2, a + u, n, anchor).f_M;
    EXPECT_THAT(f, IsNearVec(Vec3(-ratio * kK_N_per_m * u), kForceFp_N));
    EXPECT_LT(f.norm(), 0.3 * 1.2);
    EXPECT_EQ(anchor.a_M, a);  // sticking: the anchor stays
  }
}

TEST(Friction, SlipIsCappedAtExactlyMuTimesNormalForce) {
  testing::Random rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 n = rng.unitVector();
    const double mu = rng.uniform(0.05, 1.0), f_n = rng.uniform(0.1, 5.0);
    FrictionAnchor anchor;
    const Vec3 a = rng.inBall(0.01);
    frictionForce(settings(mu), kK_N_per_m, f_n, a, n, anchor);
    // A tangential displacement of 2 to 20 times the stick limit mu f_n / k.
    Vec3 t = rng.unitVector();
    t = (t - t.dot(n) * n).normalized();
    const double limit = mu * f_n / kK_N_per_m;
    const Vec3 p = a + rng.uniform(2, 20) * limit * t;
    const Vec3 f = frictionForce(settings(mu), kK_N_per_m, f_n, p, n, anchor).f_M;
    EXPECT_THAT(f.norm(), IsRelNear(mu * f_n, kRelFp)) << trial;
    EXPECT_THAT(f, IsNearVec(Vec3(-mu * f_n * t), kForceFp_N)) << trial;  // opposes the slip
    // Return mapping: the anchor now sits at the cap, a = p + f / k_t ...
    EXPECT_THAT(anchor.a_M, IsNearVec(Vec3(p + f / kK_N_per_m), kPositionFp_m));
    EXPECT_NEAR((p - anchor.a_M).norm(), limit, kPositionFp_m);
    // ... so the next evaluation at the same position gives the same capped force, and sticks.
    const Vec3 anchor_after = anchor.a_M;
    const Vec3 again = frictionForce(settings(mu), kK_N_per_m, f_n, p, n, anchor).f_M;
    EXPECT_THAT(again, IsNearVec(f, kForceFp_N)) << trial;
    EXPECT_THAT(anchor.a_M, IsNearVec(anchor_after, kPositionFp_m));
    // Moving back toward the anchor by half the limit unloads the spring: stick at half the cap.
    const Vec3 back =
        frictionForce(settings(mu), kK_N_per_m, f_n, p - 0.5 * limit * t, n, anchor).f_M;
    EXPECT_THAT(back.norm(), IsRelNear(0.5 * mu * f_n, 1e-9));
  }
}

TEST(Friction, ForceIsTangential) {
  // A stretch with a normal component: only its tangential part loads the spring, and the
  // force has no normal component (stick and slip).
  testing::Random rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 n = rng.unitVector();
    const double f_n = 2.0, mu = 0.4;
    FrictionAnchor anchor;
    const Vec3 a = rng.inBall(0.01);
    frictionForce(settings(mu), kK_N_per_m, f_n, a, n, anchor);
    const double scale = (trial % 2 ? 1e-6 : 1e-4);  // stick or slip
    const Vec3 u = scale * rng.unitVector();
    const Vec3 f = frictionForce(settings(mu), kK_N_per_m, f_n, a + u, n, anchor).f_M;
    EXPECT_NEAR(f.dot(n), 0.0, 1e-12 * std::max(f.norm(), 1e-3)) << trial;
    const Vec3 u_t = u - u.dot(n) * n;
    if (kK_N_per_m * u_t.norm() <= mu * f_n) {
      EXPECT_THAT(f, IsNearVec(Vec3(-kK_N_per_m * u_t), kForceFp_N));
    } else {
      EXPECT_THAT(f.norm(), IsRelNear(mu * f_n, kRelFp));
    }
  }
}

TEST(Friction, NormalForceDropBelowTheSpringMakesItSlip) {
  // Sticking at 0.3 N of spring force; the normal force falls so the cap is 0.15 N: it slips.
  const Vec3 n = Vec3::UnitZ(), a = Vec3::Zero();
  FrictionAnchor anchor;
  frictionForce(settings(0.5), kK_N_per_m, 1.0, a, n, anchor);
  const Vec3 p(5e-6, 0, 0);  // k u = 0.3 N < 0.5 N
  EXPECT_THAT(frictionForce(settings(0.5), kK_N_per_m, 1.0, p, n, anchor).f_M.x(),
              IsRelNear(-0.3, kRelFp));
  const Vec3 f = frictionForce(settings(0.5), kK_N_per_m, 0.3, p, n, anchor).f_M;
  EXPECT_THAT(f.x(), IsRelNear(-0.15, kRelFp));
  EXPECT_NEAR(anchor.a_M.x(), 5e-6 - 0.15 / kK_N_per_m, kPositionFp_m);
}

}  // namespace
}  // namespace quern
