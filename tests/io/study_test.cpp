// Unit tests of engine/io/study.cpp and case_template.cpp: a sweep's parameters of words (a
// choice of a scenario key) beside numbers, substituted as written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/io/study.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using quern::testing::expectInputError;
using quern::testing::TempDir;
using ::testing::HasSubstr;

const char* kBase = "name: base\ntime: {duration_s: 0.1}\n";

TEST(SweepStudy, WordsAreValuesSubstitutedAsWritten) {
  TempDir dir;
  dir.write("base.yaml", kBase);
  const SweepStudy s = loadSweepStudy(dir.write("s.yaml", R"(case: base.yaml
parameters:
  t_mm: [2.3, 5]
  orientation: [vertical, incisor_axis]
plot_regions: [T31]
changes:
  bite_plate: {thickness_mm: "${t_mm}", orientation: "${orientation}"}
)"));
  const auto cases = s.combinations();
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[1].at("orientation").word, "incisor_axis");  // the last varies fastest
  EXPECT_DOUBLE_EQ(cases[1].at("t_mm").number, 2.3);
  EXPECT_EQ(s.plot_regions, (std::vector<std::string>{"T31"}));
  const YAML::Node changes = substitute(s.cases, cases[1]);
  EXPECT_EQ(changes["bite_plate"]["orientation"].as<std::string>(), "incisor_axis");
  EXPECT_EQ(changes["bite_plate"]["thickness_mm"].as<std::string>(), "2.2999999999999998");
}

TEST(SweepStudy, NumbersAndWordsDoNotMix) {
  TempDir dir;
  dir.write("base.yaml", kBase);
  const InputError e = expectInputError([&] {
    loadSweepStudy(dir.write("s.yaml", "case: base.yaml\nparameters:\n  x: [1, vertical]\n"));
  });
  EXPECT_EQ(e.key(), "parameters.x");
  EXPECT_THAT(e.what(), HasSubstr("not both"));
}

}  // namespace
}  // namespace quern::io
