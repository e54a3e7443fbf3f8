// Unit tests of engine/dynamics/stable_time_step: the stiffest mode of a rigid body on springs
// and the semi-implicit Euler stability limit with mass-proportional damping.
#include "engine/dynamics/stable_time_step.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/model/model.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsRelNear;

// The eigen-solver is backward stable: eigenvalues to ~1e-15 of the largest, omega to half that.
constexpr double kRelEigen = 1e-12;
constexpr double kMass_kg = 0.2;  // the findings note's lower jaw
constexpr double kK_N_per_m = 60000.0;

const Mat3 kInertia = Vec3(2e-4, 3e-4, 4e-4).asDiagonal();

TEST(StableTimeStep, SingleSpringThroughTheCentreOfMass) {
  const Vec3 com(0.01, 0.02, 0.03);
  const StableStep s =
      estimateStableStep(kMass_kg, kInertia, com, {{com, Vec3::UnitY(), kK_N_per_m, false}}, 0.0);
  const double omega = std::sqrt(kK_N_per_m / kMass_kg);
  EXPECT_THAT(s.omega_max_rad_per_s, IsRelNear(omega, kRelEigen));
  EXPECT_THAT(s.critical_dt_s, IsRelNear(2.0 / omega, kRelEigen));
  EXPECT_EQ(s.springs, 1u);
}

TEST(StableTimeStep, NSpringsInParallel) {
  // N nodes through the centre: omega = sqrt(N k / m), the note's dt = 2 sqrt(m / (N k)).
  const int n = 25;
  std::vector<LinearSpring> springs(n,
                                    LinearSpring{Vec3::Zero(), Vec3::UnitY(), kK_N_per_m, false});
  const StableStep s = estimateStableStep(kMass_kg, kInertia, Vec3::Zero(), springs, 0.0);
  EXPECT_THAT(s.critical_dt_s, IsRelNear(2.0 * std::sqrt(kMass_kg / (n * kK_N_per_m)), kRelEigen));
}

TEST(StableTimeStep, DampedLimitFollowsTheHeaderFormula) {
  const double omega = std::sqrt(kK_N_per_m / kMass_kg);
  for (const double alpha : {10.0, 300.0, 3000.0}) {
    const StableStep s =
        estimateStableStep(kMass_kg, kInertia, Vec3::Zero(),
                           {{Vec3::Zero(), Vec3::UnitX(), kK_N_per_m, false}}, alpha);
    const double zeta = alpha / (2 * omega);
    EXPECT_THAT(s.critical_dt_s,
                IsRelNear(2.0 * (std::sqrt(1 + zeta * zeta) - zeta) / omega, kRelEigen))
        << alpha;
    EXPECT_LT(s.critical_dt_s, 2.0 / omega);  // damping only shortens the step
  }
}

// Semi-implicit Euler on x'' = -omega^2 x - alpha x' (forces from the state at the step start,
// as the simulation hands them to Bullet). Returns the growth of the amplitude: max |x| over the
// last quarter of the run over max |x| over the first quarter (infinite once it blows up).
double growth(double omega, double alpha, double dt, int steps) {
  double x = 1.0, v = 0.0, first = 0.0, last = 0.0;
  for (int i = 0; i < steps; ++i) {
    v += dt * (-omega * omega * x - alpha * v);
    x += dt * v;
    if (!(std::abs(x) < 1e100)) return std::numeric_limits<double>::infinity();
    if (i < steps / 4) first = std::max(first, std::abs(x));
    if (i >= 3 * steps / 4) last = std::max(last, std::abs(x));
  }
  return last / first;
}

TEST(StableTimeStep, TheLimitSeparatesDecayFromGrowthInTheIntegrator) {
  // The formula itself, checked against the scheme it claims to bound: 2 % below the critical
  // step the amplitude does not grow (undamped: the orbit is a fixed ellipse, sampled alike in
  // both quarters to 1 %; damped: it decays), 2 % above it grows without bound.
  const double omega = std::sqrt(kK_N_per_m / kMass_kg);
  for (const double alpha : {0.0, 100.0, 1000.0}) {
    const double dt = estimateStableStep(kMass_kg, kInertia, Vec3::Zero(),
                                         {{Vec3::Zero(), Vec3::UnitZ(), kK_N_per_m, false}}, alpha)
                          .critical_dt_s;
    EXPECT_LE(growth(omega, alpha, 0.98 * dt, 20000), 1.01) << alpha;
    EXPECT_GT(growth(omega, alpha, 1.02 * dt, 20000), 1e3) << alpha;
  }
}

TEST(StableTimeStep, SpringOffTheCentreCouplesTranslationAndRotation) {
  // A spring along y at r = (a, 0, 0): J = [e_y, r x e_y] = [e_y, a e_z]. In (y, theta_z):
  //   K = k [[1, a], [a, a^2]],  M = diag(m, I_zz),
  // det(K - lambda M) = 0 gives lambda = 0 and lambda = k (1/m + a^2 / I_zz).
  for (const double a : {0.0, 0.01, 0.03, 0.1}) {
    const Vec3 com(0.02, -0.01, 0.005);
    const StableStep s = estimateStableStep(
        kMass_kg, kInertia, com, {{com + Vec3(a, 0, 0), Vec3::UnitY(), kK_N_per_m, false}}, 0.0);
    const double lambda = kK_N_per_m * (1.0 / kMass_kg + a * a / kInertia(2, 2));
    EXPECT_THAT(s.omega_max_rad_per_s, IsRelNear(std::sqrt(lambda), kRelEigen)) << a;
  }
}

TEST(StableTimeStep, RotatedInertiaGivesTheSameModes) {
  // Rotating the whole system (inertia, springs) leaves the spectrum unchanged.
  testing::Random rng(1);
  std::vector<LinearSpring> springs;
  for (int i = 0; i < 6; ++i)
    springs.push_back({rng.inBall(0.03), rng.unitVector(), rng.uniform(1e4, 1e5), i % 3 == 0});
  const StableStep base = estimateStableStep(kMass_kg, kInertia, Vec3::Zero(), springs, 0.0);
  const Mat3 R = rng.rotation();
  std::vector<LinearSpring> rotated = springs;
  for (LinearSpring& s : rotated) {
    s.p_W = R * s.p_W;
    s.n_W = R * s.n_W;
  }
  const StableStep turned =
      estimateStableStep(kMass_kg, R * kInertia * R.transpose(), Vec3::Zero(), rotated, 0.0);
  EXPECT_THAT(turned.omega_max_rad_per_s, IsRelNear(base.omega_max_rad_per_s, 1e-10));
}

TEST(StableTimeStep, IsotropicSpringActsInAllThreeDirections) {
  // Through the centre: three springs k along x, y, z, so every translation has k / m.
  const StableStep iso = estimateStableStep(kMass_kg, kInertia, Vec3::Zero(),
                                            {{Vec3::Zero(), Vec3::UnitY(), kK_N_per_m, true}}, 0.0);
  EXPECT_THAT(iso.omega_max_rad_per_s, IsRelNear(std::sqrt(kK_N_per_m / kMass_kg), kRelEigen));
  // At r = (0, 0, a): rotations about x and y see k a^2; the y translation couples with theta_x,
  // the x translation with theta_y: lambda = k (1/m + a^2 / I) for each pair.
  const double a = 0.05;
  const StableStep off = estimateStableStep(
      kMass_kg, kInertia, Vec3::Zero(), {{Vec3(0, 0, a), Vec3::UnitY(), kK_N_per_m, true}}, 0.0);
  const double lambda =
      kK_N_per_m * (1.0 / kMass_kg + a * a / std::min(kInertia(0, 0), kInertia(1, 1)));
  EXPECT_THAT(off.omega_max_rad_per_s, IsRelNear(std::sqrt(lambda), kRelEigen));
}

TEST(StableTimeStep, NoSpringsNoLimit) {
  const StableStep s = estimateStableStep(kMass_kg, kInertia, Vec3::Zero(), {}, 10.0);
  EXPECT_EQ(s.omega_max_rad_per_s, 0.0);
  EXPECT_TRUE(std::isinf(s.critical_dt_s));
  EXPECT_EQ(s.springs, 0u);
}

TEST(StableTimeStep, InitialEstimateOfAModelWithClenchSprings) {
  // A model with no contact: only its clench springs (isotropic), here one at the centre of
  // mass and one 3 cm in front along x, with the jaw's principal axes turned by the pose.
  Model model;
  model.lower_body.mass_kg = kMass_kg;
  model.lower_body.principal_inertia_kg_m2 = Vec3(2e-4, 3e-4, 4e-4);
  testing::Random rng(2);
  model.lower_body.X_WL0 = rng.transform(0.05);
  model.X_LW0 = model.lower_body.X_WL0.inverse();
  ClenchSpringSettings at_com;
  at_com.p_WN0 = model.lower_body.X_WL0.translation();
  at_com.stiffness_N_per_m = 50000.0;
  model.springs.emplace_back(at_com, model.X_LW0);
  const StableStep one = estimateInitialStableStep(model);
  EXPECT_THAT(one.omega_max_rad_per_s, IsRelNear(std::sqrt(50000.0 / kMass_kg), kRelEigen));
  EXPECT_EQ(one.springs, 1u);
  // The same answer as the general estimate with the world inertia R diag R^T.
  ClenchSpringSettings front = at_com;
  front.p_WN0 += model.lower_body.X_WL0.linear() * Vec3(0.03, 0, 0);
  model.springs.emplace_back(front, model.X_LW0);
  const Mat3 R = model.lower_body.X_WL0.linear();
  const Mat3 I_W = R * model.lower_body.principal_inertia_kg_m2.asDiagonal() * R.transpose();
  const StableStep general = estimateStableStep(
      kMass_kg, I_W, model.lower_body.X_WL0.translation(),
      {{at_com.p_WN0, Vec3::UnitY(), 50000.0, true}, {front.p_WN0, Vec3::UnitY(), 50000.0, true}},
      0.0);
  EXPECT_THAT(estimateInitialStableStep(model).omega_max_rad_per_s,
              IsRelNear(general.omega_max_rad_per_s, kRelEigen));
}

}  // namespace
}  // namespace quern
