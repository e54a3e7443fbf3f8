// quern rehab: started with the goat's lower right arch 4 mm too low, the optimiser must put it
// back within 0.3 mm of its proper place in at most 100 case evaluations; for the human jaw
// without 46 and 47 it must find crown heights that restore the full dentition's tooth shares
// within 5 percentage points.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli.h"
#include "tests/support/run_scenario.h"

namespace quern {
namespace {

using ::testing::HasSubstr;
using testing::sourcePath;

TEST(RehabCommand, PutsTheGoatArchBack) {
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "rehab " + sourcePath("studies/goat_rda_rehab.yaml") + " --out " + dir.file("rehab"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("rehab/rehab.json")));
  // The lift that restores the arch is 4 mm (the case lowered it by 4 mm).
  EXPECT_NEAR(j["optimum"]["lift_mm"].get<double>(), 4.0, 0.3);
  EXPECT_LE(j["evaluations"].get<int>(), 100);
  EXPECT_EQ(j["path"].size(), j["evaluations"].get<std::size_t>());
  EXPECT_LT(j["residual_pp"].get<double>(), 1.0);
  EXPECT_GT(j["wall_s_per_evaluation"].get<double>(), 0.0);
  EXPECT_THAT(r.out, HasSubstr("Optimum after"));
  // The path starts where the study said.
  EXPECT_DOUBLE_EQ(j["path"][0]["parameters"]["lift_mm"].get<double>(), 0.0);
}

// The last row of each tooth in a teeth.csv: "jaw T##" -> share_pct at the end of the run.
std::map<std::string, double> finalToothShares(const std::string& teeth_csv) {
  std::map<std::string, double> shares;
  for (const auto& row : testing::readCsv(teeth_csv))
    shares[row.at("jaw") + " T" + row.at("tooth_fdi")] = std::stod(row.at("share_pct"));
  return shares;
}

TEST(RehabCommand, CrownsOn46And47RestoreTheFullDentitionsToothShares) {
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "rehab " + sourcePath("studies/human_crowns_rehab.yaml") + " --out " + dir.file("rehab"),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("rehab/rehab.json")));
  EXPECT_LE(j["evaluations"].get<int>(), 100);
  // The study starts with both crowns 0.3 mm high; the optimum must have moved off that.
  EXPECT_DOUBLE_EQ(j["path"][0]["parameters"]["h46_mm"].get<double>(), 0.3);
  EXPECT_LT(j["optimum"]["h46_mm"].get<double>(), 0.3);
  EXPECT_LT(j["optimum"]["h47_mm"].get<double>(), 0.3);
  // Checked from the files the runs wrote, not from the optimiser's own bookkeeping: at the end of
  // the clench every tooth's share of its jaw's bite (the virtual T-Scan) in the optimum's run is
  // within 5 percentage points of the full dentition's, the issue's criterion.
  char id[32];
  std::snprintf(id, sizeof id, "eval_%03d", j["optimum_evaluation"].get<int>());
  const auto target = finalToothShares(dir.file("rehab/target/teeth.csv"));
  const auto restored = finalToothShares(dir.file(std::string("rehab/") + id + "/teeth.csv"));
  ASSERT_FALSE(target.empty());
  double largest = 0;
  for (const auto& [tooth, want] : target) {
    ASSERT_TRUE(restored.count(tooth)) << tooth << " is missing from the restored case";
    largest = std::max(largest, std::abs(restored.at(tooth) - want));
    EXPECT_NEAR(restored.at(tooth), want, 5.0) << tooth;
  }
  // The crowns carry load: 46 and 47 are back in the bite as in the full dentition.
  EXPECT_GT(restored.at("lower T46") + restored.at("lower T47"),
            0.5 * (target.at("lower T46") + target.at("lower T47")));
  // What the command reports agrees with the files (its shares are those of the phase's end).
  EXPECT_NEAR(j["largest_difference"]["pp"].get<double>(), largest, 1e-6);
}

TEST(RehabCommand, ATargetRunFolderIsReadFromItsSummary) {
  // The healthy case run before (its summary.json) as the target. The study's first evaluation is
  // that same case (lift 0): runs are deterministic, so its residual is exactly zero; a moved arch
  // is not.
  testing::TempDir dir;
  const std::string scenario = sourcePath("tests/scenarios/data/goat_small.yaml");
  ASSERT_EQ(testing::runQuern("run " + scenario + " --out " + dir.file("healthy"), dir).exit_code,
            0);
  const std::string study = dir.write(
      "study.yaml",
      "name: back\ncase: " + scenario +
          "\nchanges:\n  output: {vtk_frames: 0}\n"
          "  edits:\n    - move: {jaw: lower, region: RDA, translate_mm: [0, \"${lift_mm}\", 0]}\n"
          "parameters:\n  - {name: lift_mm, initial: 0, lower: -2, upper: 1, step: 1}\n"
          "target: {run: " +
          dir.file("healthy") +
          "}\n"
          "optimizer: {algorithm: cobyla, max_evaluations: 3}\n");
  const testing::CliResult r =
      testing::runQuern("rehab " + study + " --out " + dir.file("rehab"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("rehab/rehab.json")));
  ASSERT_EQ(j["path"].size(), 3u);
  EXPECT_EQ(j["path"][0]["residual_pp"].get<double>(), 0.0);
  EXPECT_GT(j["path"][1]["residual_pp"].get<double>(), 1.0);  // the arch 1 mm off
  EXPECT_EQ(j["optimum"]["lift_mm"].get<double>(), 0.0);
  EXPECT_EQ(j["nlopt_algorithms"][0],
            "COBYLA (Constrained Optimization BY Linear Approximations) (local, no-derivative)");
  // A folder that is no run is one clear error naming the study's key.
  const std::string bad =
      dir.write("bad.yaml",
                testing::readFile(study).replace(testing::readFile(study).find(dir.file("healthy")),
                                                 dir.file("healthy").size(), dir.file("nothing")));
  const testing::CliResult e =
      testing::runQuern("rehab " + bad + " --out " + dir.file("rehab2"), dir);
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_THAT(e.err, HasSubstr("target.run"));
  EXPECT_THAT(e.err, HasSubstr("summary.json is missing"));
}

TEST(RehabCommand, APolishWithoutAGlobalSearchIsRejected) {
  testing::TempDir dir;
  const std::string study = dir.write(
      "p.yaml", "name: p\ncase: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
                    "\nparameters:\n  - {name: x_mm, initial: 0, lower: -1, upper: 1}\n"
                    "target: {shares: {LJ: 30}}\noptimizer: {algorithm: bobyqa, polish: cobyla}\n");
  const testing::CliResult r = testing::runQuern("rehab " + study + " --out " + dir.file("o"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("optimizer.polish"));
}

TEST(RehabCommand, APlaceholderWithoutParameterIsNamed) {
  testing::TempDir dir;
  const std::string study = dir.write(
      "bad.yaml", "name: bad\ncase: " + sourcePath("scenarios/goat_rda_lowered_4mm.yaml") +
                      "\nchanges:\n  edits:\n    - move: {jaw: lower, region: RDA, translate_mm: "
                      "[0, \"${lfit_mm}\", 0]}\n"
                      "parameters:\n  - {name: lift_mm, initial: 0, lower: -2, upper: 8}\n"
                      "target: {shares: {LJ: 30, RJ: 30}}\n");
  const testing::CliResult r = testing::runQuern("rehab " + study + " --out " + dir.file("o"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("${lfit_mm}"));
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:5"));
}

}  // namespace
}  // namespace quern
