// Unit tests of engine/io/scenario_teeth.cpp: the `teeth` key read into SI settings, and errors
// that name the file, the key and the line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/io/scenario.h"
#include "engine/io/scenario_json.h"
#include "tests/support/expect_error.h"
#include "tests/support/scenario_errors.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using testing::expectScenarioErrors;

using quern::testing::expectErrorAt;
using quern::testing::expectInputError;
using quern::testing::TempDir;

TEST(ScenarioTeeth, OffByDefault) {
  TempDir dir;
  EXPECT_FALSE(loadScenario(dir.write("a.yaml", "name: a\n")).teeth.any());
}

TEST(ScenarioTeeth, KeysAreReadInSi) {
  TempDir dir;
  const TeethSettings t = loadScenario(dir.write("a.yaml", R"(teeth:
  mobile: [46, 47]
  pdl: {ogden_mu_MPa: 1.0e-4, ogden_alpha: 200, thickness_um: 200}
)"))
                              .teeth;
  EXPECT_EQ(t.mobile, (std::vector<int>{46, 47}));
  EXPECT_FALSE(t.all_mobile);
  EXPECT_DOUBLE_EQ(t.pdl.ogden_mu_Pa, 100.0);
  EXPECT_DOUBLE_EQ(t.pdl.ogden_alpha, 200.0);
  EXPECT_DOUBLE_EQ(t.pdl.thickness_m, 200e-6);
  EXPECT_EQ(t.at.line, 2);  // teeth.mobile's, for the model builder's errors
  EXPECT_TRUE(loadScenario(dir.write("b.yaml", "teeth: {mobile: all}\n")).teeth.all_mobile);
}

TEST(ScenarioTeeth, TheEffectiveScenarioReadsBackAsTheKey) {
  // summary.json's scenario holds `teeth` in the key's own form: read back, the same settings.
  TempDir dir;
  const Scenario s = loadScenario(dir.write(
      "a.yaml", "teeth: {mobile: [46, 35], pdl: {ogden_alpha: 200, thickness_um: 200}}\n"));
  Scenario back = loadScenario(dir.write("b.yaml", "name: b\n"));
  ASSERT_FALSE(back.teeth.any());
  const nlohmann::json j = toJson(s);
  applyScenarioKeys(back, YAML::Load(nlohmann::json{{"teeth", j.at("teeth")}}.dump()), "<json>",
                    dir.file(""));
  EXPECT_EQ(back.teeth.mobile, s.teeth.mobile);
  EXPECT_DOUBLE_EQ(back.teeth.pdl.ogden_alpha, 200.0);
  EXPECT_DOUBLE_EQ(back.teeth.pdl.thickness_m, s.teeth.pdl.thickness_m);
  EXPECT_DOUBLE_EQ(back.teeth.pdl.ogden_mu_Pa, s.teeth.pdl.ogden_mu_Pa);
  EXPECT_FALSE(toJson(loadScenario(dir.file("b.yaml"))).contains("teeth"));  // off: no key
}

TEST(ScenarioTeeth, ErrorsNameFileKeyAndLine) {
  expectScenarioErrors({
      {"name: x\nteeth: {mobile: [16]}\n", "teeth.mobile", 2, "not a lower tooth"},
      {"teeth:\n  mobile: [46, 49]\n", "teeth.mobile", 2, "not a lower tooth"},
      {"teeth: {mobile: some}\n", "teeth.mobile", 1, "or all"},
      {"teeth:\n  pdl: {thickness_um: -1}\n", "teeth.pdl.thickness_um", 2, ""},
      {"teeth:\n  pdl: {stiffness_N_per_m: 1}\n", "teeth.pdl.stiffness_N_per_m", 2, ""},
      {"teeth:\n  mobil: [46]\n", "teeth.mobil", 2, ""},
  });
}

}  // namespace
}  // namespace quern::io
