// The `motion:` key's reader (engine/io/scenario_motion.cpp): values land in SI, and each mistake
// is one InputError naming the file, the key and its line.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/units.h"
#include "engine/io/scenario.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using quern::testing::expectInputError;
using quern::testing::TempDir;

std::string write(TempDir& dir, const std::string& text) {
  const std::string path = dir.file("s.yaml");
  std::ofstream(path) << "name: m\n" << text;
  return path;
}

TEST(ScenarioMotion, ReadsTheCurveWithItsUnitsAndTheStrokePreset) {
  TempDir dir;
  const Scenario s =
      loadScenario(write(dir,
                         "motion:\n"
                         "  mode: guided\n"
                         "  joint:\n"
                         "    condyles_mm: {left: [50, 30, 80], right: [-50, 30, 80]}\n"
                         "    dofs: {Rx: {min_deg: -5, max_deg: 30}}\n"
                         "  curve: {cx_deg: 10, cz_mm: 2, stroke: grinding, cycles: 4}\n"
                         "  guide: {stiffness_N_per_m: [1, 2, 3]}\n"));
  ASSERT_TRUE(s.motion && s.motion->curve);
  const MotionSettings& m = *s.motion;
  EXPECT_EQ(m.mode, MotionSettings::Mode::kGuided);
  EXPECT_DOUBLE_EQ(m.condyle_left_W->x(), 0.05);
  EXPECT_DOUBLE_EQ(m.joint.rx.min, -5 * units::kDegree);
  EXPECT_DOUBLE_EQ(m.curve->cx_rad, 10 * units::kDegree);
  EXPECT_DOUBLE_EQ(m.curve->cz_m, 2e-3);
  EXPECT_EQ(m.curve->cycles, 4);
  // The preset opens the lateral harmonics (motion/stroke_type.h); the seed's curve has none.
  EXPECT_EQ(m.stroke, StrokeType::kGrinding);
  EXPECT_NE(m.curve->cy2_rad, 0.0);
  EXPECT_DOUBLE_EQ(m.guide.stiffness_N_per_m.z(), 3.0);
}

TEST(ScenarioMotion, EachMistakeNamesTheFileTheKeyAndTheLine) {
  TempDir dir;
  struct Case {
    std::string text, key;
    int line;
  };
  const std::vector<Case> cases = {
      {"motion:\n  curve: {}\n  recorded: {file: a.csv}\n", "motion.recorded", 4},
      {"motion:\n  poses: {file: pose.csv}\n  curve: {}\n", "motion.poses", 3},
      {"motion:\n  poses: {file: pose.csv, columns: all}\n", "motion.poses.columns", 3},
      {"motion:\n  curve: {stroke: zigzag}\n", "motion.curve.stroke", 3},
      {"motion:\n  curve: {}\n  guide: {stiffness_N_per_m: [1, 1, 1]}\n", "motion.guide", 4},
      {"motion:\n  mode: kinematic\n", "motion", 3},
      {"motion:\n  curve: {cx: 3}\n", "motion.curve.cx", 3},
      {"motion:\n  joint: {dofs: {Rx: {min_deg: 5, max_deg: 1}}}\n  curve: {}\n",
       "motion.joint.dofs.Rx", 3},
  };
  for (const Case& c : cases) {
    const std::string path = write(dir, c.text);
    const InputError e = expectInputError([&] { loadScenario(path); });
    EXPECT_EQ(e.file(), path) << c.text;
    EXPECT_EQ(e.key(), c.key) << c.text << e.what();
    EXPECT_EQ(e.line(), c.line) << c.text << e.what();
  }
}

}  // namespace
}  // namespace quern::io
