// Unit tests of engine/dynamics/muscle_path: length, lengthening speed and the wrench of a muscle
// path (straight, over a fixed via point, over via points on the mandible), each against a direct
// computation, and the wrench's Jacobian against central differences of the pose and velocity
// perturbations that engine/core/wrench.h defines.
#include "engine/dynamics/muscle_path.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "tests/support/matchers.h"
#include "tests/support/wrench_differences.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

// A jaw pose away from the identity, so that frames matter: C off the origin, turned 0.3 rad.
Iso3 jawPose() {
  Iso3 X = Iso3::Identity();
  X.linear() = Eigen::AngleAxisd(0.3, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
  X.translation() = Vec3(0.004, -0.0095, 0.036);
  return X;
}
const Vec3 kV(0.02, -0.05, 0.01), kW(0.4, -0.2, 0.9);

// A tension law with all three terms: T = T0 + k (l - l0) + c v.
struct TestLaw {
  double T0 = 80, k = 3000, l0 = 0.05, c = 20;
  MuscleTension at(const PathState& s) const {
    MuscleTension t;
    t.force_N = T0 + k * (s.length_m - l0) + c * s.lengthening_m_per_s;
    t.dF_dl_N_per_m = k;
    t.dF_dv_N_s_per_m = c;
    return t;
  }
};

Vec6 wrenchAt(const MusclePath& path, const Iso3& X, const Vec3& v, const Vec3& w) {
  const PathState s = path.evaluate(X, v, w);
  return pathWrench(s, TestLaw().at(s).force_N).asVector();
}

void expectJacobianMatchesDifferences(const MusclePath& path) {
  const Iso3 X = jawPose();
  const PathState s = path.evaluate(X, kV, kW);
  const WrenchJacobian J = pathWrenchJacobian(s, TestLaw().at(s));
  // Steps of 1e-7 m and rad on a 5 cm path: truncation ~ (1e-7 / 0.05)^2 relative, rounding
  // ~ 1e-16 x 100 N / 1e-7 = 1e-7 N/m, against entries of ~1e3-1e5: 1e-6 of the largest.
  const double h = 1e-7;
  const testing::WrenchDifferences fd = testing::wrenchDifferences(
      [&](const Iso3& Y, const Vec3& v, const Vec3& w) { return wrenchAt(path, Y, v, w); }, X, kV,
      kW, h);
  const Mat6 &fd_q = fd.dw_dq, &fd_u = fd.dw_du;
  const double scale = std::max(fd_q.cwiseAbs().maxCoeff(), 1.0);
  EXPECT_LT((J.dw_dq - fd_q).cwiseAbs().maxCoeff(), 1e-6 * scale) << "analytic\n"
                                                                  << J.dw_dq << "\nfd\n"
                                                                  << fd_q;
  EXPECT_LT((J.dw_du - fd_u).cwiseAbs().maxCoeff(), 1e-6 * scale) << "analytic\n"
                                                                  << J.dw_du << "\nfd\n"
                                                                  << fd_u;
}

const Vec3 kOrigin_W(0.058, -0.009, 0.144);  // the F1 left anterior temporalis, in m
const Vec3 kInsertion_L(0.03, 0.02, 0.01);

TEST(MusclePath, StraightPathHasTheDistanceAsLengthAndPullsTheInsertionTowardTheOrigin) {
  const MusclePath path({{PathFrame::kWorld, kOrigin_W}, {PathFrame::kMandible, kInsertion_L}});
  const Iso3 X = jawPose();
  const Vec3 p_I = X * kInsertion_L, r = p_I - X.translation();
  const PathState s = path.evaluate(X, kV, kW);
  EXPECT_THAT(s.length_m, IsRelNear((p_I - kOrigin_W).norm(), 1e-15));
  const Vec3 e = (kOrigin_W - p_I).normalized();
  EXPECT_THAT(s.insertion_dir_W, IsNearVec(e, 1e-15));
  // Lengthening: the insertion's velocity away from the origin.
  EXPECT_THAT(s.lengthening_m_per_s, IsRelNear(-(kV + kW.cross(r)).dot(e), 1e-14));
  const Wrench w = pathWrench(s, 100.0);
  EXPECT_THAT(w.F_W, IsNearVec(100.0 * e, 1e-13));
  EXPECT_THAT(w.T_W, IsNearVec(r.cross(100.0 * e), 1e-14));
  const auto pts = path.pointsW(X);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_THAT(pts[1], IsNearVec(p_I, 1e-16));
}

TEST(MusclePath, LengtheningSpeedIsTheTimeDerivativeOfTheLength) {
  const MusclePath path({{PathFrame::kWorld, kOrigin_W},
                         {PathFrame::kWorld, Vec3(0.05, 0.0, 0.09)},
                         {PathFrame::kMandible, Vec3(0.0, 0.01, 0.02)},
                         {PathFrame::kMandible, kInsertion_L}});
  const Iso3 X = jawPose();
  const double dt = 1e-7;
  auto at = [&](double t) {
    Iso3 Y = X;
    Y.translation() += kV * t;
    Y.linear() = Eigen::AngleAxisd(kW.norm() * t, kW.normalized()) * X.linear();
    return path.evaluate(Y, kV, kW).length_m;
  };
  // Central difference over 1e-7 s: truncation ~ dt^2 |l'''|, rounding 1e-16 x 0.1 m / 1e-7 s.
  EXPECT_THAT(path.evaluate(X, kV, kW).lengthening_m_per_s,
              IsRelNear((at(dt) - at(-dt)) / (2 * dt), 1e-7));
}

TEST(MusclePath, FixedViaPointBendsThePullAtTheInsertion) {
  const Vec3 via_W(0.05, 0.0, 0.09);  // over the coronoid
  const MusclePath path({{PathFrame::kWorld, kOrigin_W},
                         {PathFrame::kWorld, via_W},
                         {PathFrame::kMandible, kInsertion_L}});
  const Iso3 X = jawPose();
  const Vec3 p_I = X * kInsertion_L;
  const PathState s = path.evaluate(X, kV, kW);
  EXPECT_THAT(s.length_m, IsRelNear((via_W - kOrigin_W).norm() + (p_I - via_W).norm(), 1e-15));
  // The jaw feels the pull toward the via point, not toward the origin.
  EXPECT_THAT(pathWrench(s, 50.0).F_W, IsNearVec(50.0 * (via_W - p_I).normalized(), 1e-13));
}

TEST(MusclePath, ViaPointOnTheMandibleCarriesBothSegmentsPulls) {
  const Vec3 via_L(0.0, 0.01, 0.02);
  const Vec3 end_W(0.07, 0.03, 0.05);
  // A muscle from the skull over a pulley on the jaw back to the skull.
  const MusclePath path(
      {{PathFrame::kWorld, kOrigin_W}, {PathFrame::kMandible, via_L}, {PathFrame::kWorld, end_W}});
  const Iso3 X = jawPose();
  const Vec3 p = X * via_L, r = p - X.translation();
  const Vec3 f = 60.0 * ((kOrigin_W - p).normalized() + (end_W - p).normalized());
  const Wrench w = pathWrench(path.evaluate(X, kV, kW), 60.0);
  EXPECT_THAT(w.F_W, IsNearVec(f, 1e-13));
  EXPECT_THAT(w.T_W, IsNearVec(r.cross(f), 1e-14));
}

TEST(MusclePath, SegmentBetweenTwoMandiblePointsAddsNoWrench) {
  const Vec3 via_L(0.0, 0.01, 0.02);
  const MusclePath wrapped({{PathFrame::kWorld, kOrigin_W},
                            {PathFrame::kMandible, via_L},
                            {PathFrame::kMandible, kInsertion_L}});
  const MusclePath direct({{PathFrame::kWorld, kOrigin_W}, {PathFrame::kMandible, via_L}});
  const Iso3 X = jawPose();
  const Wrench a = pathWrench(wrapped.evaluate(X, kV, kW), 70.0);
  const Wrench b = pathWrench(direct.evaluate(X, kV, kW), 70.0);
  EXPECT_THAT(a.F_W, IsNearVec(b.F_W, 1e-12));
  EXPECT_THAT(a.T_W, IsNearVec(b.T_W, 1e-13));
  EXPECT_THAT(
      wrapped.evaluate(X, kV, kW).length_m,
      IsRelNear(direct.evaluate(X, kV, kW).length_m + (kInsertion_L - via_L).norm(), 1e-14));
}

TEST(MusclePath, JacobianMatchesCentralDifferencesForEveryKindOfPath) {
  expectJacobianMatchesDifferences(
      MusclePath({{PathFrame::kWorld, kOrigin_W}, {PathFrame::kMandible, kInsertion_L}}));
  expectJacobianMatchesDifferences(MusclePath({{PathFrame::kWorld, kOrigin_W},
                                               {PathFrame::kWorld, Vec3(0.05, 0.0, 0.09)},
                                               {PathFrame::kMandible, kInsertion_L}}));
  expectJacobianMatchesDifferences(MusclePath({{PathFrame::kWorld, kOrigin_W},
                                               {PathFrame::kMandible, Vec3(0.0, 0.01, 0.02)},
                                               {PathFrame::kWorld, Vec3(0.07, 0.03, 0.05)}}));
  expectJacobianMatchesDifferences(MusclePath({{PathFrame::kWorld, kOrigin_W},
                                               {PathFrame::kMandible, Vec3(0.0, 0.01, 0.02)},
                                               {PathFrame::kMandible, kInsertion_L}}));
}

TEST(MusclePath, RejectsPathsThatCannotPullTheJaw) {
  EXPECT_THROW(MusclePath({{PathFrame::kWorld, kOrigin_W}}), std::invalid_argument);
  EXPECT_THROW(MusclePath({{PathFrame::kWorld, kOrigin_W}, {PathFrame::kWorld, Vec3::Zero()}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace quern
