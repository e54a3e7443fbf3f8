// Thickness offsets: contact between surfaces with offsets t_a and t_b starts when their
// separation falls below t_a + t_b, and the penetration is t_a + t_b - separation.
#include <gtest/gtest.h>

#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/scene.h"

namespace quern {
namespace {

using testing::buildScene;
using testing::makePart;

constexpr double kOffsetUpper_m = 0.5e-3;  // two cartilage layers, as on the seed's joints
constexpr double kOffsetLower_m = 0.9e-3;
// The block's edges fall between the plane's 5 mm grid lines, so no node sits on an edge.
constexpr double kBlockHalf_m = 4.5e-3;
// Nodes in contact: the block's 6 x 6 bottom grid, and the one plane node under the block.
constexpr int kExpectedActive = 36 + 1;

// Penetrations and active-node counts of both passes with the block `gap` above the plane.
struct Probe {
  int active = 0;
  double max_penetration_m = 0;
  double min_penetration_m = 1;
};

Probe probe(double gap_m) {
  PartSet parts;
  parts.parts.push_back(
      makePart("plane", Jaw::kUpper, "R",
               makeBox(Vec3(-0.02, -0.01, -0.02), Vec3(0.02, 0, 0.02), {8, 1, 8})));
  parts.parts.push_back(
      makePart("block", Jaw::kLower, "R",
               makeBox(Vec3(-kBlockHalf_m, gap_m, -kBlockHalf_m),
                       Vec3(kBlockHalf_m, gap_m + 0.004, kBlockHalf_m), {5, 2, 5})));
  io::Scenario s;
  s.regions.push_back({"R", kOffsetUpper_m, kOffsetLower_m});
  s.time.dt_s = 1e-6;
  s.time.duration_s = 1e-6;
  const io::BuiltModel built = buildScene(parts, s);
  Simulation sim(built.model);
  sim.finish();  // evaluate contact at the initial pose
  Probe p;
  for (const auto& pass : sim.passStates()[0])
    for (const NodeContact& c : pass.results) {
      if (!c.active) continue;
      ++p.active;
      p.max_penetration_m = std::max(p.max_penetration_m, c.penetration_m);
      p.min_penetration_m = std::min(p.min_penetration_m, c.penetration_m);
    }
  return p;
}

// 1 nm: the length scale of engine/core/tolerances.h, a millionth of the offsets.
constexpr double kStep_m = 1e-9;

TEST(Offsets, ContactStartsAtTheSumOfTheOffsets) {
  const double sum = kOffsetUpper_m + kOffsetLower_m;
  EXPECT_EQ(probe(sum + kStep_m).active, 0);
  const Probe inside = probe(sum - kStep_m);
  EXPECT_EQ(inside.active, kExpectedActive);
  // Penetration = t_a + t_b - separation, to rounding of millimetre coordinates (1e-15 m).
  EXPECT_NEAR(inside.max_penetration_m, kStep_m, 1e-15);
  EXPECT_NEAR(inside.min_penetration_m, kStep_m, 1e-15);
}

TEST(Offsets, WithoutOffsetsContactStartsAtTouch) {
  // Regression guard for the offset bookkeeping: the same geometry with zero offsets.
  PartSet parts;
  parts.parts.push_back(
      makePart("plane", Jaw::kUpper, "R",
               makeBox(Vec3(-0.02, -0.01, -0.02), Vec3(0.02, 0, 0.02), {8, 1, 8})));
  parts.parts.push_back(makePart("block", Jaw::kLower, "R",
                                 makeBox(Vec3(-kBlockHalf_m, -kStep_m, -kBlockHalf_m),
                                         Vec3(kBlockHalf_m, 0.004, kBlockHalf_m), {5, 2, 5})));
  io::Scenario s;
  s.time.dt_s = 1e-6;
  s.time.duration_s = 1e-6;
  const io::BuiltModel built = buildScene(parts, s);
  Simulation sim(built.model);
  sim.finish();
  int active = 0;
  for (const auto& pass : sim.passStates()[0])
    for (const NodeContact& c : pass.results) active += c.active;
  EXPECT_EQ(active, kExpectedActive);
}

}  // namespace
}  // namespace quern
