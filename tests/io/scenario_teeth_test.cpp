// Unit tests of engine/io/scenario_teeth.cpp: the `teeth` key read into SI settings, and errors
// that name the file, the key and the line.
#include <gtest/gtest.h>

#include "engine/io/scenario.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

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

TEST(ScenarioTeeth, ErrorsNameFileKeyAndLine) {
  struct Case {
    const char* yaml;
    const char* key;
    int line;
    const char* says;
  };
  const Case cases[] = {
      {"name: x\nteeth: {mobile: [16]}\n", "teeth.mobile", 2, "not a lower tooth"},
      {"teeth:\n  mobile: [46, 49]\n", "teeth.mobile", 2, "not a lower tooth"},
      {"teeth: {mobile: some}\n", "teeth.mobile", 1, "or all"},
      {"teeth:\n  pdl: {thickness_um: -1}\n", "teeth.pdl.thickness_um", 2, ""},
      {"teeth:\n  pdl: {stiffness_N_per_m: 1}\n", "teeth.pdl.stiffness_N_per_m", 2, ""},
      {"teeth:\n  mobil: [46]\n", "teeth.mobil", 2, ""},
  };
  for (const Case& c : cases) {
    TempDir dir;
    const InputError e = expectInputError([&] { loadScenario(dir.write("bad.yaml", c.yaml)); });
    expectErrorAt(e, dir.file("bad.yaml"), c.key, c.line, c.says, c.yaml);
  }
}

}  // namespace
}  // namespace quern::io
