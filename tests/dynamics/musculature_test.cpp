// Unit tests of engine/dynamics/musculature.h: the muscles' summed wrench and its Jacobian (what an
// implicit integrator's MuscleElement will wrap) on a set of F1 muscles of all three laws, checked
// against central differences of the sum, and the sum equal to the muscles' own wrenches.
#include "engine/dynamics/musculature.h"

#include <gtest/gtest.h>

#include "engine/io/muscle_table.h"
#include "tests/support/anatomy_dir.h"
#include "tests/support/wrench_differences.h"

namespace quern {
namespace {

Iso3 f1Pose() {
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0, -9.5e-3, 36.1e-3);  // F1's centre of mass (anatomy README)
  return X;
}

// The F1 closers and lateral pterygoids, laws in turn Hill, Peck and given, off their optima so
// that length and speed terms are exercised; one muscle wraps over a via point on the mandible.
Musculature f1Set() {
  const io::MuscleTable table =
      io::readMuscleTable((testing::anatomyDir() / "human-f1" / "muscles_mm.csv").string());
  const io::MuscleAttachment a = io::attachMuscles(table, io::defaultBodyRoles());
  Musculature out;
  const MuscleLaw::Kind kinds[] = {MuscleLaw::Kind::kHill, MuscleLaw::Kind::kPeck,
                                   MuscleLaw::Kind::kGiven};
  for (std::size_t i = 0; i < a.attached.size(); ++i) {
    const io::AttachedMuscle& m = a.attached[i];
    MusclePath path = io::straightPath(m, f1Pose().inverse());
    if (i == 0) {  // a via point on the mandible, 3 mm lateral of the path's middle
      std::vector<PathPoint> pts = path.points();
      const Vec3 mid_W = 0.5 * (m.p_fixed_W + m.p_mandible_W) + Vec3(3e-3, 0, 0);
      pts.insert(pts.begin() + 1, {PathFrame::kMandible, f1Pose().inverse() * mid_W});
      path = MusclePath(pts);
    }
    Muscle mu{m.row.tag, path, {}, {}, {}};
    mu.law.kind = kinds[i % 3];
    const double l0 = mu.path.evaluate(f1Pose(), Vec3::Zero(), Vec3::Zero()).length_m;
    mu.law.peck = rebasedToInitialLength(
        {m.row.max_force_N, m.row.optimal_length_m, m.row.max_length_m, m.row.tendon_ratio},
        0.9 * l0);
    mu.law.hill.max_force_N = m.row.max_force_N;
    mu.law.hill.tendon_length_m = m.row.tendon_ratio * l0;
    mu.law.hill.optimal_fibre_length_m = 0.9 * (1 - m.row.tendon_ratio) * l0;
    mu.law.given.force_N = m.row.max_force_N;
    out.muscles.push_back(std::move(mu));
  }
  return out;
}

TEST(Musculature, TheSumIsTheMusclesOwnWrenches) {
  const Musculature set = f1Set();
  ASSERT_GE(set.muscles.size(), 12u);
  std::vector<double> a(set.muscles.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    a[i] = 0.1 + 0.8 * static_cast<double>(i) / static_cast<double>(a.size());
  std::vector<MuscleOutput> each;
  const Wrench w = musclesWrench(set, a, f1Pose(), Vec3::Zero(), Vec3::Zero(), nullptr, &each);
  ASSERT_EQ(each.size(), set.muscles.size());
  Wrench sum;
  for (const MuscleOutput& o : each) sum += o.wrench;
  EXPECT_EQ(w.asVector(), sum.asVector());  // the same additions in the same order
  EXPECT_GT(w.F_W.norm(), 100.0);
  EXPECT_THROW(musclesWrench(set, {0.5}, f1Pose(), Vec3::Zero(), Vec3::Zero()),
               std::invalid_argument);
}

TEST(Musculature, JacobianOfTheSumMatchesCentralDifferences) {
  const Musculature set = f1Set();
  std::vector<double> a(set.muscles.size(), 0.6);
  Iso3 X = f1Pose();
  X.linear() = Eigen::AngleAxisd(0.04, Vec3(0.3, 1, 0.1).normalized()).toRotationMatrix();
  const Vec3 v(0.02, -0.01, -0.05), w(0.4, -0.3, 0.2);
  WrenchJacobian J;
  musclesWrench(set, a, X, v, w, &J);
  auto wrench = [&](const Iso3& Y, const Vec3& vv, const Vec3& ww) {
    return musclesWrench(set, a, Y, vv, ww).asVector();
  };
  // Central differences with steps of 1e-7 (m, rad, m/s, rad/s): truncation (h / 1 cm)^2 ~ 1e-10
  // and rounding 1e-16 x 1e3 N / 1e-7 ~ 1e-6 N/m against entries of 1e3-1e5: 1e-6 of the largest.
  const double h = 1e-7;
  const testing::WrenchDifferences fd = testing::wrenchDifferences(wrench, X, v, w, h);
  const Mat6 &fd_q = fd.dw_dq, &fd_u = fd.dw_du;
  const double scale = fd_q.cwiseAbs().maxCoeff();
  EXPECT_GT(fd_u.cwiseAbs().maxCoeff(), 0.0);  // the Hill muscles' speed term is exercised
  EXPECT_LT((J.dw_dq - fd_q).cwiseAbs().maxCoeff(), 1e-6 * scale);
  EXPECT_LT((J.dw_du - fd_u).cwiseAbs().maxCoeff(), 1e-6 * scale);
}

}  // namespace
}  // namespace quern
