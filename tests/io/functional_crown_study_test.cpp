// Unit tests of engine/io/functional_crown_study.cpp: the study's keys with their units and
// defaults, and one error naming the file, the key and the line for each mistake.
#include "engine/io/functional_crown_study.h"

#include <gtest/gtest.h>

#include "engine/core/units.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using quern::testing::expectErrorAt;
using quern::testing::expectInputError;
using quern::testing::TempDir;

struct Files {
  TempDir dir;
  Files() {
    dir.write("curve.yaml", "name: curve\n");
    dir.write("clench.yaml", "name: clench\n");
  }
  std::string study(const std::string& carve, const std::string& clench = "scenario: clench.yaml") {
    return dir.write("s.yaml", "name: fgp\ncase: curve.yaml\ncarve: {" + carve + "}\nclench: {" +
                                   clench + "}\n");
  }
};

TEST(FunctionalCrownStudy, ReadsItsKeysInSIWithDefaults) {
  Files f;
  const std::string file = f.study("tooth: T46, clearance_mm: 0.05, tolerance_um: 5");
  EXPECT_TRUE(isFunctionalCrownStudy(file));
  const FunctionalCrownStudy s = loadFunctionalCrownStudy(file);
  EXPECT_EQ(s.name, "fgp");
  EXPECT_EQ(s.tooth, "T46");
  EXPECT_DOUBLE_EQ(s.clearance_m, 0.05 * units::kMillimetre);
  EXPECT_DOUBLE_EQ(s.tolerance_m, 5 * units::kMicrometre);
  EXPECT_DOUBLE_EQ(s.min_height_m, FunctionalCrownStudy{}.min_height_m);
  EXPECT_DOUBLE_EQ(s.min_contralateral_share_pct, 50.0);
  EXPECT_EQ(s.clench_file, f.dir.file("clench.yaml"));
}

TEST(FunctionalCrownStudy, AnOptimiserStudyIsNotOne) {
  TempDir dir;
  EXPECT_FALSE(isFunctionalCrownStudy(dir.write("r.yaml", "case: a.yaml\nparameters: []\n")));
}

TEST(FunctionalCrownStudy, EachMistakeIsNamedAtItsKeyAndLine) {
  struct Case {
    std::string carve, clench, key, says;
    int line;
  };
  const std::vector<Case> cases = {
      {"tooth: T46, depth_mm: 1", "scenario: clench.yaml", "carve.depth_mm", "unknown key", 3},
      {"clearance_mm: 0.02", "scenario: clench.yaml", "carve", "tooth",
       3},  // a missing key: its map
      {"tooth: molar", "scenario: clench.yaml", "carve.tooth", "FDI", 3},
      {"tooth: T46, clearance_mm: -1", "scenario: clench.yaml", "carve.clearance_mm", "", 3},
      {"tooth: T46", "scenario: none.yaml", "clench.scenario", "not found", 4},
      {"tooth: T46", "scenario: clench.yaml, min_contralateral_share_pct: 150",
       "clench.min_contralateral_share_pct", "", 4},
  };
  for (const Case& c : cases) {
    Files f;
    const std::string file = f.study(c.carve, c.clench);
    const InputError e = expectInputError([&] { loadFunctionalCrownStudy(file); });
    expectErrorAt(e, file, c.key, c.line, c.says, c.carve + " / " + c.clench);
  }
}

}  // namespace
}  // namespace quern::io
