// Unit tests of engine/io/scenario_time: phases and laws that contradict themselves, and output
// or step lengths beyond the run, each an error at the file and line that wrote it (issue 14).
// Every scenario is a small YAML file in a fresh temp folder; nothing is built.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/io/scenario.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using quern::testing::expectInputError;
using quern::testing::TempDir;
using ::testing::HasSubstr;

// A scenario whose time block sits on line 1 and whose phases start on line 3.
std::string withPhases(const std::string& phases) {
  return "time: {duration_s: 0.4, output_interval_s: 0.002}\nphases:\n" + phases;
}

TEST(ScenarioTime, PhasesInOrderWithinTheRunAreAccepted) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write(
      "s.yaml", withPhases("  - {name: a, end_t_dimless: 0.5}\n  - {name: b, end_s: 0.4}\n")));
  ASSERT_EQ(s.phases.size(), 2u);
  EXPECT_EQ(s.phases[1].at.line, 4);
}

TEST(ScenarioTime, PhasesOutOfOrderAreAnErrorAtTheLaterPhase) {
  TempDir dir;
  const std::string file = dir.write(
      "s.yaml", withPhases("  - {name: a, end_s: 0.3}\n  - {name: b, end_t_dimless: 0.5}\n"));
  const InputError e = expectInputError([&] { loadScenario(file); });
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.key(), "phases[1]");
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.what(), HasSubstr("phase 'b' ends at 0.2"));
  EXPECT_THAT(e.what(), HasSubstr("time order"));
}

TEST(ScenarioTime, APhaseAtTheStartIsAnError) {
  TempDir dir;
  const InputError e = expectInputError(
      [&] { loadScenario(dir.write("s.yaml", withPhases("  - {name: a, end_s: 0}\n"))); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.what(), HasSubstr("not after the start"));
}

TEST(ScenarioTime, APhaseBeyondTheEndIsAnError) {
  TempDir dir;
  const InputError e = expectInputError([&] {
    loadScenario(
        dir.write("s.yaml", withPhases("  - {name: a, end_s: 0.2}\n  - {name: b, end_s: 0.5}\n")));
  });
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.what(), HasSubstr("after the end of the run (0.4"));
}

TEST(ScenarioTime, ADerivedFileThatShortensTheRunIsCheckedAgainstTheBasePhases) {
  TempDir dir;
  const std::string base =
      dir.write("base.yaml", withPhases("  - {name: a, end_s: 0.2}\n  - {name: b, end_s: 0.4}\n"));
  const InputError e = expectInputError(
      [&] { loadScenario(dir.write("child.yaml", "base: base.yaml\ntime: {duration_s: 0.3}\n")); });
  // The phase is where it was written: in the base.
  EXPECT_EQ(e.file(), base);
  EXPECT_EQ(e.line(), 4);
}

TEST(ScenarioTime, DuplicatePhaseNamesAreAnErrorAtTheSecond) {
  TempDir dir;
  const InputError e = expectInputError([&] {
    loadScenario(
        dir.write("s.yaml", withPhases("  - {name: a, end_s: 0.2}\n  - {name: a, end_s: 0.4}\n")));
  });
  EXPECT_EQ(e.key(), "phases[1].name");
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.what(), HasSubstr("a second phase named 'a'"));
}

TEST(ScenarioTime, AnEmptyListOfPhasesIsAnError) {
  TempDir dir;
  const InputError e =
      expectInputError([&] { loadScenario(dir.write("s.yaml", "name: x\nphases: []\n")); });
  EXPECT_EQ(e.key(), "phases");
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.what(), HasSubstr("empty"));
}

TEST(ScenarioTime, ARampThatEndsBeforeItStartsIsAnError) {
  TempDir dir;
  // Both as fractions: caught where the law is read, at t1.
  const InputError same = expectInputError([&] {
    loadScenario(dir.write("a.yaml",
                           "loads:\n  - node: NC\n    Fz: {law: ramp, to_N: 1, t0_t_dimless: 0.8,\n"
                           "         t1_t_dimless: 0.5}\n"));
  });
  EXPECT_EQ(same.key(), "loads[0].Fz.t1_t_dimless");
  EXPECT_EQ(same.line(), 4);
  EXPECT_THAT(same.what(), HasSubstr("t1 < t0"));
  // One in seconds, one a fraction: compared once the duration is known, at the law.
  const Scenario mixed = loadScenario(dir.write(
      "b.yaml",
      "time: {duration_s: 0.4}\nloads:\n  - node: NC\n    Fz: {law: ramp, to_N: 1, t0_s: 0.3, "
      "t1_t_dimless: 0.5}\n"));
  const InputError late = expectInputError([&] { mixed.loads[0].force[2].resolve(0.4); });
  EXPECT_EQ(late.line(), 4);
  EXPECT_THAT(late.what(), HasSubstr("before it starts at 0.3"));
  EXPECT_NO_THROW(mixed.loads[0].force[2].resolve(0.8));  // t1 = 0.4 s > t0 = 0.3 s
}

TEST(ScenarioTime, AnOutputIntervalLongerThanTheRunIsAnError) {
  TempDir dir;
  const InputError e = expectInputError([&] {
    loadScenario(
        dir.write("s.yaml", "name: x\ntime:\n  duration_s: 0.4\n  output_interval_s: 1\n"));
  });
  EXPECT_EQ(e.key(), "time.output_interval_s");
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.what(), HasSubstr("longer than the duration"));
}

TEST(ScenarioTime, AStepLongerThanTheRunIsAnErrorAtItsLine) {
  TempDir dir;
  const std::string base = dir.write("base.yaml", "time:\n  dt_s: 0.02\n");
  const InputError e = expectInputError(
      [&] { loadScenario(dir.write("s.yaml", "base: base.yaml\ntime: {duration_s: 0.01}\n")); });
  EXPECT_EQ(e.file(), base);
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.what(), HasSubstr("longer than the duration"));
}

TEST(ScenarioTime, VtkFramesBeyondAnIntAreAnError) {
  TempDir dir;
  const InputError e = expectInputError(
      [&] { loadScenario(dir.write("s.yaml", "output:\n  vtk_frames: 1.0e12\n")); });
  EXPECT_EQ(e.key(), "output.vtk_frames");
  EXPECT_EQ(e.line(), 2);
}

}  // namespace
}  // namespace quern::io
