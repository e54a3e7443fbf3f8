// Unit tests of engine/dynamics/muscle.h: a muscle's path and law evaluated together. On the F1
// table's closers with Peck's law re-based to the initial pose, each pulls with exactly Fmax at
// full activation and the mirror-symmetric pairs cancel sideways; with Hill's law the combined
// wrench Jacobian (length and speed terms, turning lever arms) matches central differences.
#include "engine/dynamics/muscle.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/io/muscle_table.h"
#include "tests/support/anatomy_dir.h"
#include "tests/support/matchers.h"
#include "tests/support/wrench_differences.h"

namespace quern {
namespace {

using testing::IsRelNear;

// F1's centre of mass (anatomy README), the jaw frame's origin at the table's pose.
Iso3 f1Pose() {
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0, -9.5e-3, 36.1e-3);
  return X;
}

std::vector<Muscle> f1Muscles(MuscleLaw::Kind kind) {
  const io::MuscleTable table =
      io::readMuscleTable((testing::anatomyDir() / "human-f1" / "muscles_mm.csv").string());
  const io::MuscleAttachment a = io::attachMuscles(table, io::defaultBodyRoles());
  std::vector<Muscle> out;
  for (const io::AttachedMuscle& m : a.attached) {
    Muscle mu{m.row.tag, io::straightPath(m, f1Pose().inverse()), {}, {}, {}};
    mu.law.kind = kind;
    const double l0 = mu.path.evaluate(f1Pose(), Vec3::Zero(), Vec3::Zero()).length_m;
    mu.law.peck = rebasedToInitialLength(
        {m.row.max_force_N, m.row.optimal_length_m, m.row.max_length_m, m.row.tendon_ratio}, l0);
    mu.law.hill.max_force_N = m.row.max_force_N;
    mu.law.hill.tendon_length_m = m.row.tendon_ratio * l0;
    mu.law.hill.optimal_fibre_length_m = 0.9 * (1 - m.row.tendon_ratio) * l0;  // off the optimum
    out.push_back(std::move(mu));
  }
  return out;
}

TEST(Muscle, F1ClosersPullWithTheirMaximalForceAndCancelSideways) {
  Wrench total;
  double magnitudes = 0, fmax = 0;
  for (const Muscle& m : f1Muscles(MuscleLaw::Kind::kPeck)) {
    if (m.tag.role != MuscleRole::kCloser) continue;
    const MuscleOutput out = evaluateMuscle(m, 1.0, f1Pose(), Vec3::Zero(), Vec3::Zero());
    // Re-based: the initial pose is the optimum, where the passive part is still zero.
    EXPECT_THAT(out.tension.force_N, IsRelNear(m.law.peck.max_force_N, 1e-14)) << m.tag.name;
    EXPECT_THAT(out.wrench.F_W.norm(), IsRelNear(out.tension.force_N, 1e-14));
    total += out.wrench;
    magnitudes += out.wrench.F_W.norm();
    fmax += m.law.peck.max_force_N;
  }
  EXPECT_NEAR(fmax, 2 * 776.0, 1.0);  // 776 N of closers per side (the ArtiSynth model)
  // Mirror symmetry about x = 0 (the table's points to 1 um): no lateral force, no roll or yaw.
  EXPECT_LT(std::abs(total.F_W.x()), 1e-3);
  EXPECT_LT(std::abs(total.T_W.y()), 1e-4);
  EXPECT_LT(std::abs(total.T_W.z()), 1e-4);
  // The closers lift the jaw (+z superior in the F1 frame) with most of their force.
  EXPECT_GT(total.F_W.z(), 0.8 * magnitudes);
}

TEST(Muscle, WrenchJacobianOfAHillMuscleMatchesCentralDifferences) {
  const Muscle m = f1Muscles(MuscleLaw::Kind::kHill)[0];
  Iso3 X = f1Pose();
  X.linear() = Eigen::AngleAxisd(0.05, Vec3(1, 0.2, 0).normalized()).toRotationMatrix();
  const Vec3 v(0.01, 0.0, -0.03), w(0.5, 0.1, -0.2);
  const MuscleOutput out = evaluateMuscle(m, 0.7, X, v, w);
  auto wrench = [&](const Iso3& Y, const Vec3& vv, const Vec3& ww) {
    return evaluateMuscle(m, 0.7, Y, vv, ww).wrench.asVector();
  };
  // Steps of 1e-7 m, rad, m/s, rad/s: rounding 1e-16 x 100 N / 1e-7, truncation (1e-7 / 0.05)^2;
  // 1e-6 of the largest entry.
  const double h = 1e-7;
  const testing::WrenchDifferences fd = testing::wrenchDifferences(wrench, X, v, w, h);
  const Mat6 &fd_q = fd.dw_dq, &fd_u = fd.dw_du;
  const double scale = fd_q.cwiseAbs().maxCoeff();
  EXPECT_GT(out.tension.dF_dv_N_s_per_m, 0.0);  // the speed term is exercised
  EXPECT_LT((out.jacobian.dw_dq - fd_q).cwiseAbs().maxCoeff(), 1e-6 * scale);
  EXPECT_LT((out.jacobian.dw_du - fd_u).cwiseAbs().maxCoeff(), 1e-6 * scale);
  // Without the Jacobian: the same wrench, bit for bit, and no Jacobian.
  const MuscleOutput bare = evaluateMuscle(m, 0.7, X, v, w, false);
  EXPECT_EQ(bare.wrench.asVector(), out.wrench.asVector());
  EXPECT_EQ(bare.jacobian.dw_dq, Mat6::Zero());
}

}  // namespace
}  // namespace quern
