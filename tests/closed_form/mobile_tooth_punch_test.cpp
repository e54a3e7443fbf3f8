// Flat punch on a mobile tooth: a block labelled T46 (lower) on its PDL, pressed by a load P onto
// a rigid plane (flat_punch_test.cpp without the PDL). The tooth is massless and its PDL in series
// with the N penalty springs, so at rest
//   every node's penetration  d_c = P / (N k)            (the contact carries P)
//   the tooth's intrusion     delta = F_pdl^-1(P)        (pdl_law.h: the PDL carries P)
//   the jaw's displacement    d_c + delta                (the two deflections in series)
// and no tipping (the load passes through the root's axis). Checked on the quasi-static, explicit
// and implicit paths.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/dynamics/pdl_law.h"
#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/scene.h"

namespace quern {
namespace {

using testing::buildScene;
using testing::makePart;

constexpr double kBlockHalf_m = 5e-3;
constexpr int kCellsPerSide = 10;  // 11 x 11 = 121 bottom nodes
constexpr double kStiffness_N_per_m = 60000.0;
constexpr double kLoad_N = 50.0;
const Vec3 kCentre_W(0.02, 0.0, 0.01);

// delta with F_pdl(delta) = P, by bisection on the monotonic law.
double pdlInverse(const PdlSettings& pdl, double force_N) {
  double lo = 0, hi = pdl.thickness_m;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (pdlIntrusionForce(pdl, mid).value < force_N ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

io::Scenario punchScenario(IntegratorKind kind) {
  io::Scenario s;
  s.mass.density_kg_per_m3 = 7800.0;
  s.default_law.penalty.stiffness_N_per_m = kStiffness_N_per_m;
  s.default_mode = io::ContactMode::kLowerNodes;
  // The "lower" block stands on the plane: it closes downwards, so its root points up.
  s.clench_axis_W = -Vec3::UnitY();
  s.teeth.mobile = {46};
  s.nodes.push_back({"C", "", Vec3(kCentre_W + Vec3(0, 2e-3, 0))});
  io::LoadSettings load;
  load.node = "C";
  load.force[1] = testing::constantLaw(-kLoad_N);
  s.loads.push_back(load);
  s.time.integrator = kind;
  const double m = 7800.0 * (2 * kBlockHalf_m) * (2 * kBlockHalf_m) * 4e-3;
  const double omega = std::sqrt(121 * kStiffness_N_per_m / m);
  if (kind == IntegratorKind::kExplicit) {
    // Critical damping of the contact springs' mode; the series PDL makes it slower.
    s.time.mass_damping_per_s = 2.0 * omega;
    s.time.dt_s = 0.05 / omega;
    s.time.duration_s = 8000 * *s.time.dt_s;
  } else {
    s.time.duration_s = 1.0;
    s.time.mass_damping_per_s = 2.0 * omega;
    s.time.quasi_static.load_steps = 4;
    s.time.newton.force_tolerance_N = 1e-9;
    s.time.newton.relative_tolerance = s.time.newton.stall_tolerance = 1e-15;
  }
  s.time.output_interval_s = s.time.duration_s;
  return s;
}

PartSet punchParts() {
  PartSet parts;
  parts.parts.push_back(
      makePart("ground", Jaw::kUpper, "T46",
               makeBox(Vec3(-0.05, -0.01, -0.05), Vec3(0.05, 0.0, 0.05), {4, 1, 4})));
  const Vec3 lo = kCentre_W + Vec3(-kBlockHalf_m, 0.0, -kBlockHalf_m);
  const Vec3 hi = kCentre_W + Vec3(kBlockHalf_m, 4e-3, kBlockHalf_m);
  parts.parts.push_back(
      makePart("block", Jaw::kLower, "T46", makeBox(lo, hi, {kCellsPerSide, 2, kCellsPerSide})));
  return parts;
}

struct Outcome {
  double penetration_min_m = 1, penetration_max_m = 0;
  int active = 0;
  Vec3 q = Vec3::Zero();
  double jaw_drop_m = 0;
};

Outcome run(IntegratorKind kind, double implicit_duration_s = 0) {
  io::Scenario s = punchScenario(kind);
  if (implicit_duration_s > 0) s.time.duration_s = s.time.output_interval_s = implicit_duration_s;
  const io::BuiltModel built = buildScene(punchParts(), s);
  EXPECT_EQ(built.model.mobile_teeth.size(), 1u);
  Simulation sim(built.model);
  const double y0 = sim.X_WL().translation().y();
  while (!sim.done()) sim.step();
  sim.finish();
  Outcome o;
  for (const auto& pair : sim.passStates())
    for (const ContactPassState& pass : pair)
      for (const NodeContact& c : pass.results) {
        if (!c.active) continue;
        ++o.active;
        o.penetration_min_m = std::min(o.penetration_min_m, c.penetration_m);
        o.penetration_max_m = std::max(o.penetration_max_m, c.penetration_m);
      }
  o.q = sim.mobileTeeth().q(0);
  o.jaw_drop_m = y0 - sim.X_WL().translation().y();
  return o;
}

void expectSeriesSprings(const Outcome& o, double rel) {
  const double d_c = kLoad_N / (121 * kStiffness_N_per_m);
  const double delta = pdlInverse(PdlSettings{}, kLoad_N);
  EXPECT_EQ(o.active, 121);
  EXPECT_THAT(o.penetration_min_m, testing::IsRelNear(d_c, rel));
  EXPECT_THAT(o.penetration_max_m, testing::IsRelNear(d_c, rel));
  EXPECT_THAT(o.q.x(), testing::IsRelNear(delta, rel));
  EXPECT_THAT(o.jaw_drop_m, testing::IsRelNear(d_c + delta, rel));
  // No tipping: the load's lever about the axis is rounding; 1e-9 rad turns the block's edge by
  // 5 pm against the micrometres above.
  EXPECT_LT(o.q.tail<2>().norm(), 1e-9);
  // The tooth intrudes by the tens of micrometres the PDL gives under a bite (pdl_law.h: its
  // stiffening length 2 h / alpha = 2.2 um), far more than the contact's 6.9 um.
  EXPECT_GT(delta, 10e-6);
  EXPECT_LT(delta, 30e-6);
}

TEST(MobileToothPunch, QuasiStaticTeethAndContactDeflectInSeries) {
  // Newton holds the jaw to 1e-9 N and each tooth to 1e-6 N (mobile_tooth.h) against the PDL's
  // slope of ~1e7 N/m: 1e-13 m of 2e-5, so 1e-6 relative leaves a margin.
  expectSeriesSprings(run(IntegratorKind::kQuasiStatic), 1e-6);
}

TEST(MobileToothPunch, ImplicitTeethAndContactDeflectInSeries) {
  // Long after the transient (the damped mode decays as exp(-omega t), omega ~ 1e4 /s): at rest
  // to within the same tolerances.
  expectSeriesSprings(run(IntegratorKind::kImplicit, 0.05), 1e-6);
}

TEST(MobileToothPunch, ExplicitTeethAndContactDeflectInSeries) {
  // Dynamic relaxation over 8000 steps (400 / omega at critical damping of the stiffer contact
  // mode): 1e-6 relative, the bound flat_punch_test holds to 1e-9 without the slower PDL mode.
  expectSeriesSprings(run(IntegratorKind::kExplicit), 1e-6);
}

}  // namespace
}  // namespace quern
