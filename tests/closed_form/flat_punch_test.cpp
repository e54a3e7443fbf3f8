// Flat punch: a rigid block whose flat bottom carries N nodes, pressed by a load P onto a rigid
// plane. With the per-node penalty law every node settles at the same penetration
//   delta = P / (N k),
// and the resultant acts through the centroid of the bottom face.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/analysis/region_report.h"
#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/scene.h"

namespace quern {
namespace {

using testing::buildScene;
using testing::makePart;

constexpr double kBlockHalf_m = 5e-3;
constexpr int kCellsPerSide = 10;               // 11 x 11 = 121 bottom nodes
constexpr double kStiffness_N_per_m = 60000.0;  // the seed's per-node stiffness
constexpr double kLoad_N = 50.0;
const Vec3 kCentre_W(0.02, 0.0, 0.01);  // off the origin so the action point is not trivial

io::BuiltModel punchModel(StiffnessLaw law, double pressure_N_per_m3) {
  PartSet parts;
  parts.parts.push_back(
      makePart("ground", Jaw::kUpper, "R",
               makeBox(Vec3(-0.05, -0.01, -0.05), Vec3(0.05, 0.0, 0.05), {4, 1, 4})));
  const Vec3 lo = kCentre_W + Vec3(-kBlockHalf_m, 0.0, -kBlockHalf_m);
  const Vec3 hi = kCentre_W + Vec3(kBlockHalf_m, 4e-3, kBlockHalf_m);
  parts.parts.push_back(
      makePart("block", Jaw::kLower, "R", makeBox(lo, hi, {kCellsPerSide, 2, kCellsPerSide})));

  io::Scenario s;
  s.mass.density_kg_per_m3 = 7800.0;
  s.default_law.penalty.law = law;
  s.default_law.penalty.stiffness_N_per_m = kStiffness_N_per_m;
  s.default_law.penalty.pressure_N_per_m3 = pressure_N_per_m3;
  s.default_mode = io::ContactMode::kLowerNodes;  // one-way: the block's nodes on the plane
  s.nodes.push_back({"C", "", Vec3(kCentre_W + Vec3(0, 2e-3, 0))});
  io::LoadSettings load;
  load.node = "C";
  load.force[1] = testing::constantLaw(-kLoad_N);
  s.loads.push_back(load);
  // Critical damping of the vertical mode, omega = sqrt(N k / m) with m = 7800 kg/m^3 * 0.4 cm^3.
  const double mass = 7800.0 * (2 * kBlockHalf_m) * (2 * kBlockHalf_m) * 4e-3;
  const double omega = std::sqrt(121 * kStiffness_N_per_m / mass);
  s.time.mass_damping_per_s = 2.0 * omega;
  s.time.dt_s = 0.05 / omega;
  s.time.duration_s = 4000 * *s.time.dt_s;
  s.time.output_interval_s = s.time.duration_s;
  return buildScene(parts, s);
}

TEST(FlatPunch, SettlesAtLoadOverNodesTimesStiffness) {
  const io::BuiltModel built = punchModel(StiffnessLaw::kPerNode, 0);
  Simulation sim(built.model);
  while (!sim.done()) sim.step();
  sim.finish();

  const double expected = kLoad_N / (121 * kStiffness_N_per_m);
  const auto& results = sim.passStates()[0][0].results;
  int active = 0;
  for (const NodeContact& c : results) {
    if (!c.active) continue;
    ++active;
    // 1e-9: the issue's bound; dynamic relaxation converges far below it in 4000 steps.
    EXPECT_THAT(c.penetration_m, testing::IsRelNear(expected, 1e-9));
  }
  EXPECT_EQ(active, 121);

  const std::vector<RegionResult> regions = reduceRegions(sim);
  ASSERT_EQ(regions.size(), 1u);
  const RegionResult& r = regions[0];
  ASSERT_EQ(r.axis.kind, ResultantKind::kForce);
  // The plane carries the load: F = (0, -P, 0) on the upper body.
  EXPECT_THAT(r.axis.F, testing::IsNearVec(Vec3(0, -kLoad_N, 0), 1e-9 * kLoad_N));
  // The central axis is the vertical through the centroid of the bottom face; its point nearest
  // the origin is (x_c, 0, z_c). 1e-9 of the block size, as for the penetration.
  EXPECT_THAT(r.axis.r,
              testing::IsNearVec(Vec3(kCentre_W.x(), 0, kCentre_W.z()), 1e-9 * kBlockHalf_m));
  // The contact points are the block's bottom nodes, a penetration below the plane.
  EXPECT_THAT(r.centroid_W,
              testing::IsNearVec(Vec3(kCentre_W - expected * Vec3::UnitY()), 1e-9 * kBlockHalf_m));
  ASSERT_TRUE(r.has_pierce);
  EXPECT_THAT(r.pierce_W, testing::IsNearVec(kCentre_W, 1e-9 * kBlockHalf_m));
  EXPECT_EQ(r.contact_nodes, 121);
  EXPECT_DOUBLE_EQ(r.vertical_share_pct, 100.0);
}

TEST(FlatPunch, PressureLawGivesPressureIndependentOfMesh) {
  // kappa in N/m^3: the patch pressure is p = kappa delta, so delta = P / (A kappa) whatever the
  // node count. A = (10 mm)^2.
  constexpr double kKappa = 1e12;
  const io::BuiltModel built = punchModel(StiffnessLaw::kPressure, kKappa);
  Simulation sim(built.model);
  while (!sim.done()) sim.step();
  sim.finish();
  const double area = (2 * kBlockHalf_m) * (2 * kBlockHalf_m);
  const double expected = kLoad_N / (area * kKappa);
  for (const NodeContact& c : sim.passStates()[0][0].results) {
    if (!c.active) continue;
    EXPECT_THAT(c.penetration_m, testing::IsRelNear(expected, 1e-9));
  }
  const RegionResult r = reduceRegions(sim)[0];
  // Contact area: the node areas of the bottom face, which sum to the face (exactly, up to
  // rounding).
  EXPECT_THAT(r.area_m2, testing::IsRelNear(area, 1e-12));
}

}  // namespace
}  // namespace quern
