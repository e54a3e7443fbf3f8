// Undamped, frictionless motion of a block on penalty contact under a constant load is
// conservative: kinetic + penalty + load potential energy must stay constant. Semi-implicit
// Euler conserves a nearby energy exactly; the true energy then oscillates with relative
// amplitude about omega dt / 2 of the oscillation's energy, with no drift. With omega dt = 1e-3
// the bound 0.1 % of the oscillation's energy (twice that amplitude) over 1e5 steps tests that
// nothing in the force path (contact, loads, Bullet's integration) adds or removes energy. The
// oscillation's energy, not the total, is the scale: the total also holds the static penalty
// energy of the resting block, about ten times larger here, which would hide a drift.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/geometry/primitives.h"
#include "tests/support/scene.h"

namespace quern {
namespace {

using testing::buildScene;
using testing::makePart;

constexpr double kStiffness_N_per_m = 60000.0;
constexpr double kLoad_N = 40.0;
constexpr long kSteps = 100000;

TEST(Energy, UndampedContactConservesEnergy) {
  PartSet parts;
  parts.parts.push_back(
      makePart("plane", Jaw::kUpper, "R",
               makeBox(Vec3(-0.03, -0.01, -0.03), Vec3(0.03, 0, 0.03), {4, 1, 4})));
  // The load rests the block slightly inside the plane; it oscillates about that rest.
  const double n_nodes = 11 * 11;
  const double rest = kLoad_N / (n_nodes * kStiffness_N_per_m);
  parts.parts.push_back(makePart(
      "block", Jaw::kLower, "R",
      makeBox(Vec3(-0.005, -rest, -0.005), Vec3(0.005, 0.004 - rest, 0.005), {10, 2, 10})));
  io::Scenario s;
  s.mass.density_kg_per_m3 = 7800.0;
  s.default_mode = io::ContactMode::kLowerNodes;
  s.default_law.penalty.stiffness_N_per_m = kStiffness_N_per_m;
  s.nodes.push_back({"C", "", Vec3(0, 0.002, 0)});
  io::LoadSettings load;
  load.node = "C";
  load.force[1] = testing::constantLaw(-kLoad_N);
  s.loads.push_back(load);
  const double mass = 7800.0 * 0.01 * 0.01 * 0.004;
  const double omega = std::sqrt(n_nodes * kStiffness_N_per_m / mass);
  s.time.dt_s = 1e-3 / omega;
  s.time.duration_s = kSteps * *s.time.dt_s;
  s.time.output_interval_s = s.time.duration_s;
  const io::BuiltModel built = buildScene(parts, s);
  Simulation sim(built.model);
  // Vertical and rocking motion whose amplitude stays below the rest penetration, so every node
  // remains in contact and the system stays linear.
  const double amplitude = 0.3 * rest;
  sim.setVelocity(Vec3(0, amplitude * omega, 0),
                  Vec3(0.3 * rest / 0.005 * omega, 0, 0.2 * rest / 0.005 * omega));
  const Vec3 load_W(0, -kLoad_N, 0);
  const Vec3 p_LC = built.model.loads[0].p_LN;
  const Vec3 p_WC0 = built.model.lower_body.X_WL0 * p_LC;
  auto energy = [&]() {
    sim.finish();  // refresh the contact state at the current pose
    const double load_potential = -load_W.dot(sim.X_WL() * p_LC - p_WC0);
    return sim.kineticEnergy_J() + sim.contactEnergy_J() + load_potential;
  };
  // The block starts at its rest pose, where the potential is least: the oscillation's energy
  // is the kinetic energy it is given.
  const double e_oscillation = sim.kineticEnergy_J();
  const double e0 = energy();
  double worst = 0;
  while (sim.stepIndex() < kSteps) {
    sim.step();
    if (sim.stepIndex() % 100 == 0)
      worst = std::max(worst, std::abs(energy() - e0) / e_oscillation);
  }
  EXPECT_LT(worst, 1e-3);
  RecordProperty("worst_relative_to_oscillation", std::to_string(worst));
}

}  // namespace
}  // namespace quern
