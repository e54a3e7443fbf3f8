// Unit tests of engine/analysis/contact_pressure: a flat block (1 cm square, 1 mm node spacing)
// pressed by a load P onto a ground with the same spacing under it. Two-way contact under a
// pressure law: each side's own pressure is half the interface's, the combined one is the whole,
// P / A. One-way: the ground (master) receives the whole load through the transfer.
#include "engine/analysis/contact_pressure.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/scene.h"

namespace quern {
namespace {

using testing::buildScene;
using testing::makePart;

constexpr double kHalf_m = 5e-3;
constexpr double kLoad_N = 50.0;
constexpr double kPressure_N_per_m3 = 2e13;  // kappa: 0.5 MPa at 25 nm of penetration
const Vec3 kCentre_W(0.02, 0.0, 0.01);

io::BuiltModel blockOnGround(io::ContactMode mode) {
  PartSet parts;
  // Ground 2 cm square, 20 cells: its nodes lie under the block's (both 1 mm apart).
  parts.parts.push_back(makePart("ground", Jaw::kUpper, "R",
                                 makeBox(kCentre_W + Vec3(-0.01, -0.004, -0.01),
                                         kCentre_W + Vec3(0.01, 0.0, 0.01), {20, 1, 20})));
  parts.parts.push_back(makePart("block", Jaw::kLower, "R",
                                 makeBox(kCentre_W + Vec3(-kHalf_m, 0.0, -kHalf_m),
                                         kCentre_W + Vec3(kHalf_m, 4e-3, kHalf_m), {10, 2, 10})));
  io::Scenario s;
  s.mass.density_kg_per_m3 = 7800.0;
  s.default_law.penalty.law = StiffnessLaw::kPressure;
  s.default_law.penalty.pressure_N_per_m3 = kPressure_N_per_m3;
  s.default_mode = mode;
  s.nodes.push_back({"C", "", Vec3(kCentre_W + Vec3(0, 2e-3, 0))});
  io::LoadSettings load;
  load.node = "C";
  load.force[1] = testing::constantLaw(-kLoad_N);
  s.loads.push_back(load);
  // Critical damping of the vertical mode: k = kappa A, m = 7800 kg/m^3 * 0.4 cm^3.
  const double mass = 7800.0 * 4 * kHalf_m * kHalf_m * 4e-3;
  const double omega = std::sqrt(kPressure_N_per_m3 * 4 * kHalf_m * kHalf_m / mass);
  s.time.mass_damping_per_s = 2.0 * omega;
  s.time.dt_s = 0.05 / omega;
  s.time.duration_s = 4000 * *s.time.dt_s;
  s.time.output_interval_s = s.time.duration_s;
  return buildScene(parts, s);
}

int surfaceOf(const Model& model, Jaw jaw) {
  for (std::size_t s = 0; s < model.surfaces.size(); ++s)
    if (model.surfaces[s].jaw == jaw) return int(s);
  return -1;
}

// The block settled on the ground: the simulation at its end, each surface's pressures, and which
// surface is the block's (lower) and which the ground's (upper).
struct Settled {
  explicit Settled(io::ContactMode mode) : built(blockOnGround(mode)), sim(built.model) {
    while (!sim.done()) sim.step();
    sim.finish();
    p = contactPressures(sim);
    block = surfaceOf(sim.model(), Jaw::kLower);
    ground = surfaceOf(sim.model(), Jaw::kUpper);
  }
  io::BuiltModel built;
  Simulation sim;
  std::vector<SurfacePressure> p;
  int block = -1, ground = -1;
};

// The surface's node nearest the block's bottom centre, in world.
std::size_t centreNode(const Simulation& sim, int surface_index) {
  const SurfaceModel& sm = sim.model().surfaces[surface_index];
  const Iso3 X_W = sm.jaw == Jaw::kLower ? sim.X_WL() : Iso3::Identity();
  std::size_t best = 0;
  double best_d = 1e9;
  for (std::size_t i = 0; i < sm.surface.nodeCount(); ++i) {
    const double d = (X_W * sm.surface.mesh().vertices[i] - kCentre_W).norm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

// The slave node's contact in a pass, or nullptr.
const NodeContact* contactOf(const ContactPassState& state, std::size_t node) {
  for (std::size_t e = 0; e < state.results.size(); ++e)
    if (state.candidates.entries[e].node == int(node) && state.results[e].active)
      return &state.results[e];
  return nullptr;
}

TEST(ContactPressure, TwoWayCombinedIsTheWholeInterfacePressure) {
  const Settled settled(io::ContactMode::kTwoWay);
  const Simulation& sim = settled.sim;
  const Model& model = sim.model();
  const std::vector<SurfacePressure>& p = settled.p;
  const int block = settled.block, ground = settled.ground;
  const std::size_t c = centreNode(sim, block), g = centreNode(sim, ground);
  ASSERT_EQ(model.pairs[0].passes.size(), 2u);
  const int block_pass = model.pairs[0].passes[0].slave_surface == block ? 0 : 1;
  const NodeContact* contact = contactOf(sim.passStates()[0][block_pass], c);
  ASSERT_NE(contact, nullptr);
  // Closed form: under a pressure law the interface pressure is kappa times the penetration.
  // Each pass applies half of it (pressure_share), so each side's own pressure is half and the
  // combined one the whole. The block and the ground's centre nodes face each other with equal
  // areas (1 mm^2) and the same penetration (a rigid flat block): equal up to rounding, 1e-9.
  const double full_Pa = kPressure_N_per_m3 * contact->penetration_m;
  EXPECT_THAT(p[block].own_Pa[c], testing::IsRelNear(0.5 * full_Pa, 1e-9));
  EXPECT_THAT(p[block].combined_Pa[c], testing::IsRelNear(full_Pa, 1e-9));
  EXPECT_THAT(p[ground].own_Pa[g], testing::IsRelNear(0.5 * full_Pa, 1e-9));
  EXPECT_THAT(p[ground].combined_Pa[g], testing::IsRelNear(full_Pa, 1e-9));
  // What is transferred onto the block is the ground pass's normal force, node area by node area
  // (barycentric weights sum to one): a sum of ~100 terms, 1e-12.
  double transferred_N = 0, ground_pass_N = 0;
  const ContactSurface& b = model.surfaces[block].surface;
  for (std::size_t i = 0; i < b.nodeCount(); ++i)
    transferred_N += (p[block].combined_Pa[i] - p[block].own_Pa[i]) * b.nodeArea(i);
  for (const NodeContact& nc : sim.passStates()[0][1 - block_pass].results)
    if (nc.active) ground_pass_N += nc.normal_force_N;
  EXPECT_THAT(transferred_N, testing::IsRelNear(ground_pass_N, 1e-12));
  // The region's peak is the largest combined pressure of either side.
  double largest = 0;
  for (const SurfacePressure& sp : p)
    for (double x : sp.combined_Pa) largest = std::max(largest, x);
  const std::vector<double> peak = regionPeakPressures_Pa(model, p);
  ASSERT_EQ(peak.size(), 1u);
  EXPECT_EQ(peak[0], largest);
  EXPECT_GE(largest, full_Pa);
}

TEST(ContactPressure, OneWayMasterReceivesTheWholeLoad) {
  const Settled settled(io::ContactMode::kLowerNodes);
  const Model& model = settled.sim.model();
  const std::vector<SurfacePressure>& p = settled.p;
  const int block = settled.block, ground = settled.ground;
  // The slave's combined pressure is its own; the master has no own pressure.
  EXPECT_EQ(p[block].combined_Pa, p[block].own_Pa);
  double force_N = 0, own_max = 0;
  const ContactSurface& g = model.surfaces[ground].surface;
  for (std::size_t i = 0; i < g.nodeCount(); ++i) {
    force_N += p[ground].combined_Pa[i] * g.nodeArea(i);
    own_max = std::max(own_max, p[ground].own_Pa[i]);
  }
  EXPECT_EQ(own_max, 0.0);
  // Barycentric weights sum to one: the transferred forces add up to the load (settled to 1e-9).
  EXPECT_THAT(force_N, testing::IsRelNear(kLoad_N, 1e-8));
}

}  // namespace
}  // namespace quern
