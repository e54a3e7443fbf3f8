// quern rehab: started with the goat's lower right arch 4 mm too low, the optimiser must put it
// back within 0.3 mm of its proper place in at most 100 case evaluations; for the human jaw
// without 46 and 47 it must find the heights of generic crowns that restore the full dentition's
// tooth shares within 5 percentage points.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli.h"
#include "tests/support/run_scenario.h"

namespace quern {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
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
  // Generic crowns (not the mirrored contralateral molars, which on the mirror-symmetric jaw are
  // the removed teeth and restore them by construction), started 0.05 mm short of first touch.
  EXPECT_DOUBLE_EQ(j["path"][0]["parameters"]["h46_mm"].get<double>(), -0.05);
  EXPECT_DOUBLE_EQ(j["path"][0]["parameters"]["h47_mm"].get<double>(), -0.05);
  const auto target = finalToothShares(dir.file("rehab/target/teeth.csv"));
  ASSERT_FALSE(target.empty());
  // The start is far from the target (some tooth more than 5 pp off, 46 and 47 barely loaded):
  // the optimiser has to find the heights.
  const auto start = finalToothShares(dir.file("rehab/eval_000/teeth.csv"));
  double start_largest = 0;
  for (const auto& [tooth, want] : target)
    start_largest = std::max(start_largest, std::abs(start.at(tooth) - want));
  EXPECT_GT(start_largest, 5.0);
  EXPECT_GT(j["optimum"]["h46_mm"].get<double>(), -0.05);
  EXPECT_GT(j["optimum"]["h47_mm"].get<double>(), -0.05);
  // Checked from the files the runs wrote, not from the optimiser's own bookkeeping: at the end of
  // the clench every tooth's share of its jaw's bite (the virtual T-Scan) in the optimum's run is
  // within 5 percentage points of the full dentition's, the issue's criterion.
  char id[32];
  std::snprintf(id, sizeof id, "eval_%03d", j["optimum_evaluation"].get<int>());
  const auto restored = finalToothShares(dir.file(std::string("rehab/") + id + "/teeth.csv"));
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

TEST(RehabCommand, AMistakeInTheChangesIsNamedAtItsLineBeforeAnythingRuns) {
  // An unknown key inside `changes` and an edit of a region no part has: each is named at its
  // line in the study (not line 0 of a copy), exits 2, and stops the study before the target or a
  // first evaluation has run (the case is built once with the initial values, not simulated).
  testing::TempDir dir;
  const std::string scenario = sourcePath("tests/scenarios/data/goat_small.yaml");
  auto study = [&](const std::string& file, const std::string& changes) {
    return dir.write(file, "name: bad\ncase: " + scenario + "\nchanges:\n" + changes +
                               "parameters:\n  - {name: lift_mm, initial: 0, lower: -2, upper: 1}\n"
                               "target: {scenario: " +
                               scenario + "}\n");
  };
  const std::string key = study("badkey.yaml",
                                "  output: {vtk_frames: 0}\n"
                                "  contact: {stifness_N_per_m: 60000}\n"
                                "  edits:\n    - move: {jaw: lower, region: RDA, translate_mm: "
                                "[0, \"${lift_mm}\", 0]}\n");
  const testing::CliResult k = testing::runQuern("rehab " + key + " --out " + dir.file("k"), dir);
  EXPECT_EQ(k.exit_code, 2);
  EXPECT_THAT(k.err, HasSubstr("badkey.yaml:5: 'contact.stifness_N_per_m': unknown key"));
  EXPECT_FALSE(std::filesystem::exists(dir.file("k/target")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("k/eval_000")));

  const std::string region = study("badregion.yaml",
                                   "  output: {vtk_frames: 0}\n"
                                   "  edits:\n    - move: {jaw: lower, region: RDX, translate_mm: "
                                   "[0, \"${lift_mm}\", 0]}\n");
  const testing::CliResult g =
      testing::runQuern("rehab " + region + " --out " + dir.file("g"), dir);
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_THAT(g.err, HasSubstr("badregion.yaml:6: 'edits.move.region': no part labelled 'RDX'"));
  EXPECT_THAT(g.out, Not(HasSubstr("eval_000")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("g/target")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("g/eval_000")));
}

TEST(RehabCommand, ATargetRegionTheCaseHasNotIsNamed) {
  testing::TempDir dir;
  const std::string study =
      dir.write("t.yaml", "name: t\ncase: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
                              "\nparameters:\n  - {name: x_mm, initial: 0, lower: -1, upper: 1}\n"
                              "target:\n  balance:\n    - {regions: [LJ, RJX], within_pct: 5}\n");
  const testing::CliResult r = testing::runQuern("rehab " + study + " --out " + dir.file("o"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("t.yaml:7: 'target.balance[0].regions': the case has no region "
                               "'RJX'"));
}

TEST(RehabCommand, SigtermEndsTheSearchWithTheBestPointSoFar) {
  // A search of up to 60 evaluations, stopped after three have finished: rehab.json says so and
  // reports the best evaluation that finished; the one the signal stopped is kept, not counted.
  testing::TempDir dir;
  const std::string study = dir.write(
      "stop.yaml",
      "name: stop\ncase: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
          "\nchanges:\n  output: {vtk_frames: 0}\n  edits:\n"
          "    - move: {jaw: lower, region: RDA, translate_mm: [0, \"${lift_mm}\", 0]}\n"
          "parameters:\n  - {name: lift_mm, initial: -1, lower: -2, upper: 2, step: 0.5}\n"
          "target:\n  shares: {LDA: 25, RDA: 25}\n"
          "optimizer: {algorithm: direct, max_evaluations: 60}\n");
  const std::string out = dir.file("r");
  const pid_t pid = testing::startQuern({"rehab", study, "--out", out}, dir.file("log"));
  // eval_003 under way: three evaluations have finished (each ran, or failed and was scored).
  const std::string fourth = out + "/eval_003/summary.json";
  ASSERT_TRUE(testing::pollUntil([&] { return std::filesystem::exists(fourth); }))
      << testing::readFile(dir.file("log"));
  kill(pid, SIGTERM);
  EXPECT_EQ(testing::waitQuern(pid), 143);
  EXPECT_THAT(testing::readFile(dir.file("log")), HasSubstr("stopped by SIGTERM after"));
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(out + "/rehab.json"));
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_EQ(j["stopped_by"], "SIGTERM");
  const std::size_t n = j["evaluations"].get<std::size_t>();
  EXPECT_GE(n, 3u);
  EXPECT_LT(n, 60u);
  ASSERT_EQ(j["path"].size(), n);
  double best = 1e9;
  for (const auto& e : j["path"]) best = std::min(best, e["residual_pp"].get<double>());
  EXPECT_DOUBLE_EQ(j["residual_pp"].get<double>(), best);
  const std::size_t k = j["optimum_evaluation"].get<std::size_t>();
  EXPECT_DOUBLE_EQ(j["optimum"]["lift_mm"].get<double>(),
                   j["path"][k]["parameters"]["lift_mm"].get<double>());
  EXPECT_EQ(testing::readCsv(out + "/rehab_path.csv").size(), n);
  // The evaluation under way when the signal came stopped where it was.
  char next[32];
  std::snprintf(next, sizeof next, "/eval_%03zu/summary.json", n);
  if (std::filesystem::exists(out + next)) {
    EXPECT_EQ(nlohmann::json::parse(testing::readFile(out + next))["status"], "stopped");
  }
}

// The vertical share of each region at a phase's end, from a run's summary.json.
std::map<std::string, double> phaseShares(const std::string& summary_json,
                                          const std::string& phase) {
  std::map<std::string, double> shares;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(summary_json));
  for (const nlohmann::json& p : j["phases"])
    if (p["name"] == phase)
      for (const auto& [region, r] : p["regions"].items())
        shares[region] = r["vertical_share_pct"].get<double>();
  return shares;
}

TEST(RehabCommand, BalancesTheArchesWithinTheirTolerance) {
  // The target is no run but a balance: the left and right dental arches' shares of the static
  // clench within 5 percentage points of each other. Started with the right arch 1 mm low (it
  // carries too little: the spread is beyond the tolerance), the optimiser must lift it until the
  // two agree within 5 pp, checked from the optimum's own run folder.
  testing::TempDir dir;
  const std::string study = dir.write(
      "balance.yaml",
      "name: balance\ncase: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
          "\nchanges:\n  output: {vtk_frames: 0}\n"
          "  edits:\n    - move: {jaw: lower, region: RDA, translate_mm: [0, \"${lift_mm}\", 0]}\n"
          "parameters:\n  - {name: lift_mm, initial: -1, lower: -2, upper: 1, step: 0.5}\n"
          "target:\n  balance:\n    - {regions: [LDA, RDA], within_pct: 5}\n"
          "  phases: [static_clench]\n"
          "optimizer: {algorithm: cobyla, max_evaluations: 20}\n");
  const testing::CliResult r =
      testing::runQuern("rehab " + study + " --out " + dir.file("rehab"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("rehab/rehab.json")));
  EXPECT_LE(j["evaluations"].get<int>(), 20);
  // The start is out of balance, by more than a rounding (the arch is 1 mm low).
  const auto start = phaseShares(dir.file("rehab/eval_000/summary.json"), "static_clench");
  EXPECT_GT(start.at("LDA") - start.at("RDA"), 5.0 + 1.0);
  EXPECT_GT(j["path"][0]["residual_pp"].get<double>(), 1.0);
  // The optimum is balanced, in its run's files; the residual is the spread beyond 5 pp: none.
  char id[32];
  std::snprintf(id, sizeof id, "eval_%03d", j["optimum_evaluation"].get<int>());
  const auto best =
      phaseShares(dir.file(std::string("rehab/") + id + "/summary.json"), "static_clench");
  EXPECT_LE(std::abs(best.at("LDA") - best.at("RDA")), 5.0);
  EXPECT_GT(best.at("RDA"), 1.0);  // balanced by loading the arch, not by unloading both
  EXPECT_EQ(j["residual_pp"].get<double>(), 0.0);
  EXPECT_GT(j["optimum"]["lift_mm"].get<double>(), -1.0);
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
