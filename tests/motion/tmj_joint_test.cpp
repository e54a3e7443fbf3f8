// The TMJ joint on F1's condyles: its frame, the seed's composition order (DOF LIMs, then the
// joint's, then the jaw's), the directions of its DOFs, and clamping.
#include "engine/motion/tmj_joint.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/core/error.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"
#include "tools/generators/f1_landmarks.h"

namespace quern {
namespace {

using testing::IsNearVec;
namespace f1 = generators::f1;
using units::kMillimetre;

// An arbitrary imported pose of the jaw's body frame (a centre of mass with principal axes).
Iso3 someBodyPose() {
  testing::Random rng(7);
  return rng.transform(0.05);
}

TmjJoint f1Joint(const Iso3& X_WL0 = Iso3::Identity(), TmjSettings settings = {}) {
  return makeTmjJoint(f1::kTmjLeft_mm * kMillimetre, f1::kTmjRight_mm * kMillimetre,
                      f1::kSuperior_W, X_WL0, settings);
}

TEST(TmjJoint, FrameSitsBetweenTheCondyles) {
  const TmjJoint j = f1Joint();
  EXPECT_THAT(Vec3(j.X_WJ.translation()), IsNearVec(Vec3(0, 31.45, 79.64) * kMillimetre, 1e-15));
  EXPECT_THAT(Vec3(j.X_WJ.linear().col(0)), IsNearVec(f1::kLeft_W, 1e-15));
  EXPECT_THAT(Vec3(j.X_WJ.linear().col(1)), IsNearVec(f1::kSuperior_W, 1e-15));
  EXPECT_THAT(Vec3(j.X_WJ.linear().col(2)), IsNearVec(Vec3(0, -1, 0), 1e-15));  // anterior
  ASSERT_EQ(j.dofs.size(), 3u);
  EXPECT_EQ(j.dofIndex("Tz"), 0);
  EXPECT_EQ(j.dofIndex("Ry"), 1);
  EXPECT_EQ(j.dofIndex("Rx"), 2);
  EXPECT_EQ(j.dofIndex("Rz"), -1);
}

TEST(TmjJoint, RestValuesGiveTheImportedPose) {
  const Iso3 X_WL0 = someBodyPose();
  const TmjJoint j = f1Joint(X_WL0);
  EXPECT_LT((j.X_WL(j.restValues()).matrix() - X_WL0.matrix()).cwiseAbs().maxCoeff(), 1e-15);
}

// GIM = X_WJ LIM_Tz LIM_Ry LIM_Rx X_JL, written out by hand.
TEST(TmjJoint, ComposesInTheSeedsOrder) {
  const Iso3 X_WL0 = someBodyPose();
  const TmjJoint j = f1Joint(X_WL0);
  const double tz = 3 * kMillimetre, ry = 0.07, rx = 0.25;
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(0, 0, tz);
  const Iso3 expected = j.X_WJ * T * Eigen::AngleAxisd(ry, Vec3::UnitY()) *
                        Eigen::AngleAxisd(rx, Vec3::UnitX()) * j.X_WJ.inverse() * X_WL0;
  EXPECT_LT((j.X_WL({tz, ry, rx}).matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  // The other order gives another pose: the order is what the test pins.
  const Iso3 swapped = j.X_WJ * T * Eigen::AngleAxisd(rx, Vec3::UnitX()) *
                       Eigen::AngleAxisd(ry, Vec3::UnitY()) * j.X_WJ.inverse() * X_WL0;
  EXPECT_GT((j.X_WL({tz, ry, rx}).matrix() - swapped.matrix()).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(TmjJoint, DofsOpenTurnAndProtrudeTheJaw) {
  const TmjJoint j = f1Joint();
  const Vec3 incisor = f1::kIncisor_mm * kMillimetre, midpoint = j.X_WJ.translation();
  const Vec3 opened = j.X_WL({0, 0, 0.2}) * incisor;
  EXPECT_LT(opened.z(), incisor.z() - 10 * kMillimetre);  // down by about 87 mm x 0.2
  EXPECT_NEAR((opened - midpoint).norm(), (incisor - midpoint).norm(), 1e-15);  // a hinge
  EXPECT_THAT(Vec3(j.X_WL({0, 0, 0.2}) * midpoint), IsNearVec(midpoint, 1e-15));
  EXPECT_GT((j.X_WL({0, 0.05, 0}) * incisor).x(),
            incisor.x() + 3 * kMillimetre);  // toward the left
  const Vec3 protruded = j.X_WL({4 * kMillimetre, 0, 0}) * incisor;
  EXPECT_THAT(protruded,
              IsNearVec(Vec3(incisor + Vec3(0, -4 * kMillimetre, 0)), 1e-15));  // anterior
}

TEST(TmjJoint, CondylarInclinationTiltsTheSlideForwardAndDown) {
  TmjSettings s;
  s.condylar_inclination_rad = 40 * units::kDegree;
  const TmjJoint j = f1Joint(Iso3::Identity(), s);
  const Vec3 p = f1::kTmjLeft_mm * kMillimetre;
  const Vec3 d = j.X_WL({10 * kMillimetre, 0, 0}) * p - p;
  EXPECT_NEAR(d.norm(), 10 * kMillimetre, 1e-15);
  EXPECT_NEAR(-d.z(), 10 * kMillimetre * std::sin(40 * units::kDegree), 1e-15);  // down
  EXPECT_NEAR(-d.y(), 10 * kMillimetre * std::cos(40 * units::kDegree), 1e-15);  // forward
}

TEST(TmjJoint, ValuesPastTheLimitsAreClamped) {
  const TmjJoint j = f1Joint();
  const double max_rx = j.dofs[2].limits.max;
  EXPECT_EQ(j.X_WL({0, 0, max_rx + 0.3}).matrix(), j.X_WL({0, 0, max_rx}).matrix());
  EXPECT_NE(j.X_WL({0, 0, max_rx - 0.01}).matrix(), j.X_WL({0, 0, max_rx}).matrix());
}

TEST(TmjJoint, BadInputIsRefused) {
  EXPECT_THROW(makeTmjJoint(Vec3::Zero(), Vec3::Zero(), Vec3::UnitZ(), Iso3::Identity()),
               InputError);
  EXPECT_THROW(makeTmjJoint(Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitX(), Iso3::Identity()),
               InputError);
  TmjSettings s;
  s.rx.min = 1.0;  // above its maximum
  EXPECT_THROW(f1Joint(Iso3::Identity(), s), InputError);
  EXPECT_THROW(f1Joint().X_WL({0, 0}), InputError);
}

}  // namespace
}  // namespace quern
