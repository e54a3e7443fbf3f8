// A ball pressed into a spherical socket: every contact force is normal to the socket, so the
// resultant's line of action passes through the socket's centre, and the force/couple reduction
// must report a central axis through that centre whichever way the ball is pushed.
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

constexpr double kRadius_m = 10e-3;
constexpr double kClearance_m = 10e-6;  // the ball starts 10 um clear of the socket all round
constexpr double kLoad_N = 100.0;
// The issue's bound: the line of action within 0.01 mm of the centre.
constexpr double kAxisTolerance_m = 1e-5;

double axisMissDistance(const Vec3& push_direction) {
  const Vec3 centre(0.01, -0.02, 0.005);
  PartSet parts;
  // Socket finer than the ball, so that each ball node sees a locally spherical socket.
  parts.parts.push_back(makePart("socket", Jaw::kUpper, "R",
                                 makeSphericalShell(centre, kRadius_m + kClearance_m, 14e-3, 6)));
  parts.parts.push_back(makePart("ball", Jaw::kLower, "R", makeIcosphere(centre, kRadius_m, 5)));
  io::Scenario s;
  s.mass.density_kg_per_m3 = 7800.0;
  s.default_mode = io::ContactMode::kLowerNodes;
  s.nodes.push_back({"C", "", centre});
  io::LoadSettings load;
  load.node = "C";
  const Vec3 f = kLoad_N * push_direction.normalized();
  for (int k = 0; k < 3; ++k) load.force[k] = testing::constantLaw(f[k]);
  s.loads.push_back(load);
  s.time.dt_s = 2e-6;
  s.time.duration_s = 0.01;
  s.time.output_interval_s = 0.01;
  s.time.mass_damping_per_s = 2e4;
  const io::BuiltModel built = buildScene(parts, s);
  Simulation sim(built.model);
  while (!sim.done()) sim.step();
  sim.finish();
  const RegionResult r = reduceRegions(sim)[0];
  EXPECT_EQ(r.axis.kind, ResultantKind::kForce);
  EXPECT_GT(r.contact_nodes, 20);
  // The socket carries the load.
  EXPECT_THAT(r.axis.F, testing::IsNearVec(f, 1e-3 * kLoad_N));
  // Distance from the centre to the central axis through r along F.
  const Vec3 u = r.axis.F.normalized();
  const Vec3 d = centre - r.axis.r;
  return (d - d.dot(u) * u).norm();
}

TEST(ConcentricSpheres, ResultantPassesThroughTheCentre) {
  for (const Vec3& dir : {Vec3(0, 1, 0), Vec3(1, 2, 3), Vec3(-0.3, -1, 0.2)})
    EXPECT_LT(axisMissDistance(dir), kAxisTolerance_m) << dir.transpose();
}

}  // namespace
}  // namespace quern
