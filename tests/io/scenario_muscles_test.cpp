// Unit tests of engine/io/scenario_muscles.cpp and scenario_bolus.cpp: the `muscles`, `groups`,
// `excitation` and `bolus` keys read into settings, a derived file changing them key by key, and
// errors that name the file, the key and the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/io/scenario.h"
#include "tests/support/expect_error.h"
#include "tests/support/scenario_errors.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using testing::expectScenarioErrors;

using quern::testing::expectErrorAt;
using quern::testing::expectInputError;
using quern::testing::TempDir;

const char* kMuscles = R"(muscles:
  table: tables/muscles.csv
  bodies: {hyoid: fixed, thyroid: drop}
  law: hill
  activation: {activation_time_ms: 15}
  working_side: left
  list:
    - {name: m1, side: right, role: closer, origin_mm: [0, 0, 100], insertion_mm: [0, 0, 40],
       max_force_N: 100}
groups:
  pair: [m1, closers]
excitation:
  - {muscles: left closers, law: ramp, to: 0.5, t0_s: 0, t1_s: 0.1}
  - {muscles: m1, law: table, t_s: [0, 1], u: [0, 1]}
bolus:
  between: [46, 16]
  thickness_mm: 3
  E_MPa: 10
  crush_strain: 0.4
)";

TEST(ScenarioMuscles, KeysAreReadInSi) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write("a.yaml", kMuscles));
  const MusclesSettings& m = s.muscles;
  ASSERT_TRUE(m.present);
  EXPECT_EQ(m.table_path, dir.file("tables/muscles.csv"));  // relative to the file
  EXPECT_EQ(m.bodies.at("hyoid"), BodyRole::kFixed);
  EXPECT_EQ(m.bodies.at("thyroid"), BodyRole::kAbsent);
  EXPECT_EQ(m.bodies.at("jaw"), BodyRole::kMandible);  // the defaults stay
  EXPECT_EQ(m.law, MuscleLaw::Kind::kHill);
  EXPECT_DOUBLE_EQ(m.activation.activation_time_s, 0.015);
  EXPECT_DOUBLE_EQ(m.activation.deactivation_time_s, 0.040);  // default
  EXPECT_EQ(m.working_side, BodySide::kLeft);
  ASSERT_EQ(m.inline_rows.size(), 1u);
  EXPECT_EQ(m.inline_rows[0].tag.role, MuscleRole::kCloser);
  EXPECT_DOUBLE_EQ(m.inline_rows[0].length_m, 0.06);
  EXPECT_DOUBLE_EQ(m.inline_rows[0].optimal_length_m, 0.06);  // default: its length
  ASSERT_EQ(s.groups.size(), 1u);
  EXPECT_EQ(s.groups[0].members, (std::vector<std::string>{"m1", "closers"}));
  ASSERT_EQ(s.excitations.size(), 2u);
  EXPECT_EQ(s.excitations[0].target, "left closers");
  EXPECT_DOUBLE_EQ(s.excitations[0].law.resolve(1.0).at(0.05), 0.25);
  EXPECT_DOUBLE_EQ(s.excitations[1].law.resolve(1.0).at(0.5), 0.5);
  EXPECT_EQ(s.bolus.upper_tooth, 16);  // in either order
  EXPECT_EQ(s.bolus.lower_tooth, 46);
  EXPECT_DOUBLE_EQ(s.bolus.layer.thickness_m, 3e-3);
  EXPECT_DOUBLE_EQ(s.bolus.layer.youngs_modulus_Pa, 10e6);
  EXPECT_DOUBLE_EQ(s.bolus.layer.poisson_ratio, 0.47);  // the almond's default
  EXPECT_DOUBLE_EQ(s.bolus.layer.crush_strain, 0.4);
}

TEST(ScenarioMuscles, ADerivedFileChangesKeyByKey) {
  TempDir dir;
  dir.write("a.yaml", kMuscles);
  const Scenario s =
      loadScenario(dir.write("b.yaml", "base: a.yaml\nmuscles: {law: peck}\nbolus: {nu: 0.3}\n"));
  EXPECT_EQ(s.muscles.law, MuscleLaw::Kind::kPeck);
  EXPECT_EQ(s.muscles.table_path, dir.file("tables/muscles.csv"));
  EXPECT_EQ(s.muscles.inline_rows.size(), 1u);
  EXPECT_DOUBLE_EQ(s.bolus.layer.thickness_m, 3e-3);
  EXPECT_DOUBLE_EQ(s.bolus.layer.poisson_ratio, 0.3);
}

TEST(ScenarioMuscles, ErrorsNameFileKeyAndLine) {
  TempDir dir;
  expectScenarioErrors({
      {"muscles:\n  law: spring\n  table: t.csv\n", "muscles.law", 2, "peck"},
      {"muscles:\n  law: peck\n", "muscles", 2,
       "a table or a list"},  // a block map is marked at its first key
      {"muscles:\n  table: t.csv\n  working_side: midline\n", "muscles.working_side", 3,
       "left or right"},
      {"excitation:\n  - {muscles: all, law: ramp, to: 1, t0_s: 0, t1_s: 1, bogus: 2}\n",
       "excitation[0].bogus", 2, ""},
      {"bolus:\n  between: [16, 26]\n", "bolus.between", 2, "one upper and one lower"},
      {"bolus:\n  nu: 0.5\n", "bolus.nu", 2, "below 0.5"},
      {"bolus:\n  thickness_mm: -1\n", "bolus.thickness_mm", 2, ""},
  });
}

}  // namespace
}  // namespace quern::io
