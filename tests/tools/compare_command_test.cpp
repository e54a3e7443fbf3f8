// quern compare on the goat's healthy jaw against the lower right arch 4 mm too low must state
// the seed's findings (Skirbutis et al. 2015): three contact zones at first, then roughly equal
// joint forces, and joint action points moved by 3-4 mm.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/cli.h"
#include "tests/support/run_scenario.h"

namespace quern {
namespace {

using ::testing::HasSubstr;
using testing::sourcePath;

TEST(CompareCommand, GoatHealthyAgainstTheLoweredArch) {
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "compare " + sourcePath("scenarios/goat_grinding.yaml") + " " +
          sourcePath("scenarios/goat_rda_lowered_4mm.yaml") + " --out " + dir.file("cmp"),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("goat_rda_lowered_4mm"));
  EXPECT_THAT(r.out, HasSubstr("3 contact zones (LDA, LJ, RJ)"));
  EXPECT_THAT(r.out, HasSubstr("4 contact zones (LDA, RDA, LJ, RJ)"));
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("cmp/compare.json")));
  EXPECT_EQ(j["first_load"]["goat_rda_lowered_4mm"]["zone_count"], 3);
  // "In both joints forces of approximately equal magnitude": within 20 % (ratio >= 0.8).
  EXPECT_GE(j["joint_balance"]["static_clench"]["goat_rda_lowered_4mm"]["ratio"].get<double>(),
            0.8);
  // "the coordinates of the point of action of the resultant change through 3-4 mm": on average
  // over the two joints, each between 2 and 5 mm (as in tests/scenarios/goat_study_test.cpp).
  const double lj =
      j["phases"]["static_clench"]["LJ"]["shift_mm"]["goat_rda_lowered_4mm"].get<double>();
  const double rj =
      j["phases"]["static_clench"]["RJ"]["shift_mm"]["goat_rda_lowered_4mm"].get<double>();
  EXPECT_GE(0.5 * (lj + rj), 3.0);
  EXPECT_LE(0.5 * (lj + rj), 4.0);
  // The Markdown report says the same.
  const std::string md = testing::readFile(dir.file("cmp/compare.md"));
  EXPECT_THAT(md, HasSubstr("3 contact zones"));
  EXPECT_THAT(md, HasSubstr("## Phase static_clench"));
  // quern plot on the comparison folder redraws the overlays there.
  std::filesystem::remove(dir.file("cmp/compare_fig5_vertical_shares.png"));
  const testing::CliResult plot = testing::runQuern("plot " + dir.file("cmp"), dir);
  EXPECT_EQ(plot.exit_code, 0) << plot.out << plot.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("cmp/compare_fig5_vertical_shares.png")));
}

TEST(CompareCommand, MissingTeethAndTheirCrownsAgainstTheFullDentition) {
  // The human jaw without 46 and 47, and with mirrored crowns built to occlusion on them, against
  // the full dentition: the gap takes 46/47 and their antagonists 16/17 out of the bite and moves
  // their load to the other teeth; the crowns bring the bite back.
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "compare " + sourcePath("scenarios/human_grinding.yaml") + " " +
          sourcePath("scenarios/human_missing_46_47.yaml") + " " +
          sourcePath("scenarios/human_crowns_46_47.yaml") + " --out " + dir.file("cmp"),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("cmp/compare.json")));
  const nlohmann::json& clench = j["phases"]["clench"];
  ASSERT_TRUE(clench.is_object()) << j["phases"].dump();
  auto share = [&](const std::string& region, const std::string& run_case) {
    return clench[region][run_case]["vertical_share_pct"].get<double>();
  };
  for (const char* tooth : {"T46", "T47", "T16", "T17"}) {
    EXPECT_GT(share(tooth, "human_grinding"), 1.0)
        << tooth << " carries load in the full dentition";
    EXPECT_EQ(share(tooth, "human_missing_46_47"), 0.0)
        << tooth << " is out of the bite without 46/47";
  }
  // The load moves to the remaining right premolars.
  EXPECT_GT(share("T44", "human_missing_46_47"), share("T44", "human_grinding"));
  // Every tooth and region within 5 percentage points of the full dentition with the crowns (the
  // issue's criterion for a restoration).
  for (const auto& [region, cases] : clench.items()) {
    if (!cases.contains("human_crowns_46_47")) continue;
    EXPECT_NEAR(share(region, "human_crowns_46_47"), share(region, "human_grinding"), 5.0)
        << region;
  }
  const std::string md = testing::readFile(dir.file("cmp/compare.md"));
  EXPECT_THAT(md, HasSubstr("human_missing_46_47"));
  EXPECT_THAT(md, HasSubstr("human_crowns_46_47"));
}

TEST(CompareCommand, AFolderThatIsNotARunIsAClearError) {
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "compare " + dir.file("nothing") + " " + dir.file("nothing2") + " --out " + dir.file("o"),
      dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("summary.json is missing"));
}

}  // namespace
}  // namespace quern
