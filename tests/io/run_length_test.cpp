// Unit tests of engine/io/run_length: step and output counts that overflow or are absurd are
// refused with their count, a phase end between outputs is an error, and more VTK frames than
// outputs is clamped with a warning (issue 14). The scene is a block over a plate (closed forms
// play no part: every check is on counts and times).
#include "engine/io/run_length.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/geometry/primitives.h"
#include "tests/support/expect_error.h"
#include "tests/support/scene.h"

namespace quern::io {
namespace {

using quern::testing::buildScene;
using quern::testing::expectInputError;
using quern::testing::makePart;
using ::testing::HasSubstr;

PartSet blockOnPlate() {
  PartSet parts;
  parts.parts.push_back(
      makePart("plate", Jaw::kUpper, "R",
               makeBox(Vec3(-0.02, -0.01, -0.02), Vec3(0.02, 0, 0.02), {2, 1, 2})));
  parts.parts.push_back(
      makePart("block", Jaw::kLower, "R",
               makeBox(Vec3(-0.005, 0, -0.005), Vec3(0.005, 0.004, 0.005), {2, 2, 2})));
  return parts;
}

// 10 ms at dt 10 us, an output every ms, the time keys written at lines 5 to 7 of s.yaml.
Scenario scenario() {
  Scenario s;
  s.file = "s.yaml";
  s.time.duration_s = 0.01;
  s.time.dt_s = 1e-5;
  s.time.output_interval_s = 1e-3;
  s.time.duration_at = {"s.yaml", 5};
  s.time.dt_at = {"s.yaml", 6};
  s.time.output_interval_at = {"s.yaml", 7};
  return s;
}

TEST(RunLength, AStepCountThatOverflowsIsRefusedWithItsCount) {
  Scenario s = scenario();
  // 10^21 steps: std::lround would give LONG_MIN, and the run 0 steps, "completed".
  s.time.duration_s = 1e12;
  s.time.dt_s = 1e-9;
  s.time.output_interval_s = 1e6;
  const InputError e = expectInputError([&] { buildScene(blockOnPlate(), s); });
  EXPECT_EQ(e.key(), "time.dt");
  EXPECT_EQ(e.line(), 6);
  EXPECT_THAT(e.what(), HasSubstr("asks for 1e+21 steps"));
}

TEST(RunLength, AnAbsurdStepCountIsRefusedWithItsCount) {
  Scenario s = scenario();
  s.time.dt_s = 1e-12;  // 10^10 steps for 10 ms
  const InputError e = expectInputError([&] { buildScene(blockOnPlate(), s); });
  EXPECT_THAT(e.what(), HasSubstr("asks for 1e+10 steps"));
  // A billion steps is the limit; a hundred thousand is an ordinary run.
  s.time.dt_s = 1e-7;
  EXPECT_NO_THROW(buildScene(blockOnPlate(), s));
}

TEST(RunLength, AnAbsurdOutputCountIsRefusedWithItsCount) {
  Scenario s = scenario();
  s.time.duration_s = 100;
  s.time.dt_s = 1e-4;
  s.time.output_interval_s = 1e-6;  // 10^8 outputs
  const InputError e = expectInputError([&] { buildScene(blockOnPlate(), s); });
  EXPECT_EQ(e.key(), "time.output_interval");
  EXPECT_EQ(e.line(), 7);
  EXPECT_THAT(e.what(), HasSubstr("asks for 1e+08 outputs"));
}

TEST(RunLength, APhaseEndBetweenTwoOutputsIsAnError) {
  Scenario s = scenario();
  s.phases = {{"press", {0.0005, false}, {"s.yaml", 9}}, {"hold", {0.01, false}, {"s.yaml", 10}}};
  const InputError e = expectInputError([&] { buildScene(blockOnPlate(), s); });
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_EQ(e.key(), "phases[0]");
  EXPECT_EQ(e.line(), 9);
  // It would have been reported at t = 0, the output before its end.
  EXPECT_THAT(e.what(), HasSubstr("between two outputs"));
  EXPECT_THAT(e.what(), HasSubstr("at 0 s"));
  // At a whole number of outputs, or at the end of the run, a phase end is an output.
  s.phases[0].end = {0.004, false};
  EXPECT_NO_THROW(buildScene(blockOnPlate(), s));
}

TEST(RunLength, TheImplicitIntegratorsStopAtEveryPhaseEnd) {
  Scenario s = scenario();
  s.time.integrator = IntegratorKind::kQuasiStatic;
  s.phases = {{"press", {0.0005, false}, {}}};
  EXPECT_NO_THROW(buildScene(blockOnPlate(), s));
}

TEST(RunLength, MoreVtkFramesThanOutputsAreClampedWithAWarning) {
  Scenario s = scenario();
  s.output.vtk_frames = 100000000;
  s.output.vtk_frames_at = {"s.yaml", 12};
  const BuiltModel built = buildScene(blockOnPlate(), s);
  ASSERT_FALSE(built.warnings.empty());
  EXPECT_THAT(built.warnings.back(), HasSubstr("s.yaml:12: output.vtk_frames"));
  EXPECT_THAT(built.warnings.back(), HasSubstr("the run has 11 outputs"));
  // As many frames as outputs: no warning.
  s.output.vtk_frames = 11;
  for (const std::string& w : buildScene(blockOnPlate(), s).warnings)
    EXPECT_THAT(w, ::testing::Not(HasSubstr("vtk_frames")));
}

}  // namespace
}  // namespace quern::io
