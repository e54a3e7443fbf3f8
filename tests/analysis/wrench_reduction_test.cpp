// Unit tests of engine/analysis/wrench_reduction: the central axis of a force system.
#include "engine/analysis/wrench_reduction.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

// Forces of 1-100 N at points within 0.1 m: moments ~10 N m, computed with a few cross products.
// Positions come out of M / F divisions: 1e-15 m (a few ulps of 0.1 m); moments 1e-13 N m.
constexpr double kPosition_m = 1e-15;
constexpr double kMoment_Nm = 1e-13;

CentralAxis reduce(const std::vector<std::pair<Vec3, Vec3>>& forces_at,
                   const Vec3& about = Vec3::Zero()) {
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  for (const auto& [f, r] : forces_at) {
    F += f;
    M += (r - about).cross(f);
  }
  return reduceToCentralAxis(F, M);
}

TEST(WrenchReduction, SingleForceActsAtTheFootOfThePerpendicular) {
  testing::Random rng(1);
  for (int i = 0; i < 200; ++i) {
    const Vec3 f = rng.unitVector() * rng.uniform(1, 100);
    const Vec3 p = rng.inBall(0.1);
    const CentralAxis a = reduce({{f, p}});
    EXPECT_EQ(a.kind, ResultantKind::kForce);
    // The foot of the perpendicular from O onto the line p + s f.
    const Vec3 u = f.normalized();
    EXPECT_THAT(a.r, IsNearVec(Vec3(p - p.dot(u) * u), kPosition_m));
    EXPECT_NEAR(a.r.dot(u), 0.0, kPosition_m);
    // A single force has no couple along itself: zero pitch.
    EXPECT_THAT(a.M_c, IsNearVec(Vec3::Zero(), kMoment_Nm));
    EXPECT_NEAR(a.pitch_m, 0.0, kPosition_m);
    EXPECT_THAT(a.M_p, IsNearVec(a.M_O, kMoment_Nm));
    EXPECT_THAT(a.F, IsNearVec(f, 0.0));
  }
}

TEST(WrenchReduction, InvariantsDoNotDependOnTheOrigin) {
  // M_Q = M_O - Q x F about another point Q: M.F, M_c and the pitch stay, and the action point
  // found about Q lies on the same central axis.
  testing::Random rng(2);
  for (int i = 0; i < 200; ++i) {
    std::vector<std::pair<Vec3, Vec3>> system;
    for (int k = 0; k < 5; ++k)
      system.push_back({rng.unitVector() * rng.uniform(1, 50), rng.inBall(0.05)});
    const Vec3 Q = rng.inBall(0.1);
    const CentralAxis o = reduce(system);
    const CentralAxis q = reduce(system, Q);
    ASSERT_EQ(o.kind, ResultantKind::kForce);
    EXPECT_NEAR(o.M_O.dot(o.F), q.M_O.dot(q.F), 1e-10);  // ~1e3 N^2 m, 1e-13 relative
    EXPECT_THAT(q.M_c, IsNearVec(o.M_c, 1e-12));
    EXPECT_NEAR(q.pitch_m, o.pitch_m, 1e-13);
    // About Q, r is relative to Q: the point Q + r_Q is on the axis through r_O along F.
    const Vec3 d = Q + q.r - o.r;
    EXPECT_LE(d.cross(o.F.normalized()).norm(), 1e-13) << i;
    // Decomposition: M_O = M_c + M_p with M_c parallel and M_p perpendicular to F.
    EXPECT_THAT(Vec3(o.M_c + o.M_p), IsNearVec(o.M_O, kMoment_Nm));
    EXPECT_LE(o.M_c.cross(o.F).norm(), 1e-10);
    EXPECT_NEAR(o.M_p.dot(o.F.normalized()), 0.0, 1e-12);
    // The system about its action point is F plus the parallel couple: M_O = r x F + M_c.
    EXPECT_THAT(Vec3(o.r.cross(o.F) + o.M_c), IsNearVec(o.M_O, 1e-12));
  }
}

TEST(WrenchReduction, PureCoupleIsACoupleWithoutActionPoint) {
  // Two opposite 10 N forces 2 cm apart: F = 0, M = 0.2 N m.
  const CentralAxis a =
      reduce({{Vec3(10, 0, 0), Vec3(0, 0.01, 0)}, {Vec3(-10, 0, 0), Vec3(0, -0.01, 0)}});
  EXPECT_EQ(a.kind, ResultantKind::kCouple);
  EXPECT_TRUE(a.r.allFinite());
  EXPECT_TRUE(a.M_c.allFinite());
  EXPECT_TRUE(std::isfinite(a.pitch_m));
  EXPECT_EQ(a.F, Vec3::Zero());
  EXPECT_THAT(a.M_O, IsNearVec(Vec3(0, 0, -0.2), kMoment_Nm));
  EXPECT_THAT(a.M_p, IsNearVec(a.M_O, 0.0));
}

TEST(WrenchReduction, NothingIsNone) {
  const CentralAxis a = reduceToCentralAxis(Vec3::Zero(), Vec3::Zero());
  EXPECT_EQ(a.kind, ResultantKind::kNone);
  EXPECT_TRUE(a.r.allFinite());
  EXPECT_EQ(a.pitch_m, 0.0);
}

TEST(WrenchReduction, ForceFloorScalesWithTheForceScale) {
  // Below force_scale * 1e-12 a force is no force: with a 300 N clench, 1e-10 N is rounding.
  const CentralAxis tiny = reduceToCentralAxis(Vec3(1e-10, 0, 0), Vec3(0, 0, 1.0), 300.0);
  EXPECT_EQ(tiny.kind, ResultantKind::kCouple);
  const CentralAxis kept = reduceToCentralAxis(Vec3(1e-10, 0, 0), Vec3(0, 0, 1e-12), 1e-3);
  EXPECT_EQ(kept.kind, ResultantKind::kForce);
  EXPECT_TRUE(kept.r.allFinite());
}

TEST(WrenchReduction, TwoParallelForcesActAtTheLeverPoint) {
  // F1 at p1 and F2 at p2, both along -y: the resultant acts through p1 + F2/(F1+F2) (p2 - p1).
  const double f1 = 30, f2 = 10;
  const Vec3 p1(0.02, 0.0, 0.01), p2(-0.02, 0.005, 0.03);
  const CentralAxis a = reduce({{Vec3(0, -f1, 0), p1}, {Vec3(0, -f2, 0), p2}});
  ASSERT_EQ(a.kind, ResultantKind::kForce);
  const Vec3 lever = p1 + f2 / (f1 + f2) * (p2 - p1);
  // On the vertical line through the lever point, at the height of the origin (the foot).
  EXPECT_THAT(a.r, IsNearVec(Vec3(lever.x(), 0.0, lever.z()), kPosition_m));
  EXPECT_NEAR(a.pitch_m, 0.0, kPosition_m);
}

TEST(WrenchReduction, WrenchWithPitch) {
  // A 20 N force along z through (0.01, 0.02, 0) plus a 0.5 N m couple along z: pitch 0.025 m.
  const Vec3 F(0, 0, 20), p(0.01, 0.02, 0.0), C(0, 0, 0.5);
  const CentralAxis a = reduceToCentralAxis(F, p.cross(F) + C);
  ASSERT_EQ(a.kind, ResultantKind::kForce);
  EXPECT_NEAR(a.pitch_m, 0.025, 1e-16);
  EXPECT_THAT(a.M_c, IsNearVec(C, 1e-15));
  EXPECT_THAT(a.r, IsNearVec(Vec3(0.01, 0.02, 0.0), 1e-16));
  // A couple against the force: negative pitch.
  EXPECT_NEAR(reduceToCentralAxis(F, p.cross(F) - C).pitch_m, -0.025, 1e-16);
}

}  // namespace
}  // namespace quern
