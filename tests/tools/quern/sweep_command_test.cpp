// quern sweep locally: nine derived cases of the displaced goat arch, run in parallel and
// collected into one tidy table; Ctrl-C passed on to the running cases, and sweep.csv of what they
// reached. (The Slurm array is tests/tools/quern/slurm_sweep_test.sh.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "tests/support/cli.h"
#include "tests/support/run_folder_checks.h"
#include "tests/support/run_scenario.h"

namespace quern {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::sourcePath;

TEST(SweepCommand, NineCasesIntoOneTable) {
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "sweep " + sourcePath("studies/goat_rda_offset_sweep.yaml") + " --out " + dir.file("s"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto rows = testing::readCsv(dir.file("s/sweep.csv"));
  ASSERT_EQ(rows.size(), 9u * 2u * 4u);  // cases x phases x regions
  std::map<std::string, double> rda_static;
  for (const auto& row : rows)
    if (row.at("phase") == "static_clench" && row.at("region") == "RDA")
      rda_static[row.at("lift_mm")] = std::stod(row.at("vertical_share_pct"));
  ASSERT_EQ(rda_static.size(), 9u);
  // The lowered arch carries nothing at first; lifted back by 4 mm it carries its healthy share.
  EXPECT_LT(rda_static.at("0"), 1.0);
  EXPECT_GT(rda_static.at("4"), 15.0);
  const nlohmann::json index = nlohmann::json::parse(testing::readFile(dir.file("s/sweep.json")));
  EXPECT_EQ(index["cases"].size(), 9u);
  EXPECT_DOUBLE_EQ(index["cases"][8]["parameters"]["lift_mm"].get<double>(), 4.0);
}

TEST(SweepCommand, HumanSubjectsOfTheSeedsTable5GiveOneTableOfJointAndBiteForces) {
  // studies/human_subjects.yaml: the parametric jaw at the human FE seed's original size and
  // scaled to its four Table 5 subjects, each through the human grinding scenario.
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "sweep " + sourcePath("studies/human_subjects.yaml") + " --out " + dir.file("s"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // (subject, phase) -> region -> the force's component along the clench axis (z here), exerted on
  // the upper jaw (docs/outputs.md).
  std::map<std::string, std::map<std::string, double>> Fz;
  for (const auto& row : testing::readCsv(dir.file("s/sweep.csv")))
    if (row.at("region") == "teeth" || row.at("region") == "LJ" || row.at("region") == "RJ")
      Fz[row.at("subject") + " " + row.at("phase")][row.at("region")] = std::stod(row.at("Fz_N"));
  for (const char* subject : {"0", "1", "2", "3", "4"}) {
    const auto& clench = Fz[std::string(subject) + " clench"];
    ASSERT_EQ(clench.size(), 3u) << "subject " << subject;
    // Both joints and the bite loaded, and together they hold the springs' 300 N: the settled
    // clench is in equilibrium (1 %: the springs relax by k x closure, under 3 N).
    EXPECT_GT(clench.at("teeth"), 1.0) << "subject " << subject;
    EXPECT_GT(clench.at("LJ"), 1.0) << "subject " << subject;
    EXPECT_GT(clench.at("RJ"), 1.0) << "subject " << subject;
    EXPECT_NEAR(clench.at("teeth") + clench.at("LJ") + clench.at("RJ"), 300.0, 3.0)
        << "subject " << subject;
  }
  // The same forces, printed as one table per phase.
  EXPECT_THAT(r.out, HasSubstr("clench (end): |F| in N"));
  EXPECT_THAT(r.out, HasSubstr("case_004  subject 4  length_mm 77  width_mm 109  height_mm 93"));
}

TEST(SweepCommand, CtrlCStopsTheRunningCasesStartsNoMoreAndCollectsWhatTheyReached) {
  // Four cases, two at a time: a short one (0.04 s simulated) that finishes, then two long ones
  // (2 s) that are running when the sweep gets SIGINT, and a fourth that never starts. Explicit:
  // its many even steps keep the long cases running.
  testing::TempDir dir;
  const std::string study = dir.write(
      "stop.yaml", "name: stop\ncase: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
                       "\nparameters: {duration_s: [0.04, 2.0, 2.0, 2.0]}\nmode: zip\n"
                       "changes: {time: {integrator: explicit, duration_s: \"${duration_s}\"}, "
                       "output: {vtk_frames: 0}}\n");
  const std::string out = dir.file("s");
  const pid_t pid =
      testing::startQuern({"sweep", study, "--out", out, "--jobs", "2"}, dir.file("log"));
  const std::string third = out + "/cases/case_002/resultants.csv";
  ASSERT_TRUE(testing::pollUntil([&] {
    return std::filesystem::exists(third) && testing::wholeCsvRows(third) >= 40;
  })) << testing::readFile(dir.file("log"));
  kill(pid, SIGINT);
  EXPECT_EQ(testing::waitQuern(pid), 130);
  const std::string log = testing::readFile(dir.file("log"));
  EXPECT_THAT(log, HasSubstr("stopped by SIGINT: 2 cases stopped"));
  EXPECT_THAT(log, HasSubstr("1 not started"));
  auto status = [&](const std::string& id) {
    const std::string file = out + "/cases/" + id + "/summary.json";
    if (!std::filesystem::exists(file)) return std::string("none");
    return nlohmann::json::parse(testing::readFile(file))["status"].get<std::string>();
  };
  EXPECT_EQ(status("case_000"), "completed");
  EXPECT_EQ(status("case_001"), "stopped");  // the signal reached it through the sweep
  EXPECT_EQ(status("case_002"), "stopped");
  EXPECT_EQ(status("case_003"), "none");
  // sweep.csv holds what the cases reached: the finished case's two phases, marked complete (the
  // long ones reached no phase end).
  const auto rows = testing::readCsv(out + "/sweep.csv");
  ASSERT_EQ(rows.size(), 2u * 4u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("case"), "case_000");
    EXPECT_EQ(row.at("completed"), "1");
  }
}

TEST(SweepCommand, CollectMarksACaseThatDidNotComplete) {
  // A case stopped after its first phase keeps that phase's rows, marked incomplete; collect
  // says so and exits 1, as for a case without results.
  testing::TempDir dir;
  const std::string study = dir.write(
      "two.yaml", "name: two\ncase: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
                      "\nparameters: {mu: [0.01, 0.02]}\n"
                      "changes: {contact: {friction: {mu: \"${mu}\"}}, output: {vtk_frames: 0}}\n");
  const std::string out = dir.file("s");
  ASSERT_EQ(testing::runQuern("sweep " + study + " --out " + out, dir).exit_code, 0);
  // case_001 as if stopped after its first phase (the stroke not reached).
  const std::string file = out + "/cases/case_001/summary.json";
  nlohmann::json s = nlohmann::json::parse(testing::readFile(file));
  s["status"] = "stopped", s["completed"] = false, s["stopped_by"] = "SIGTERM";
  s["phases"][1]["reached"] = false;
  testing::TempDir scratch;
  std::filesystem::copy_file(scratch.write("summary.json", s.dump(2)), file,
                             std::filesystem::copy_options::overwrite_existing);
  const testing::CliResult r = testing::runQuern("sweep --collect " + out, dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("case_001 is incomplete: stopped by SIGTERM"));
  std::map<std::string, int> rows_of;
  for (const auto& row : testing::readCsv(out + "/sweep.csv")) {
    ++rows_of[row.at("case")];
    EXPECT_EQ(row.at("completed"), row.at("case") == "case_000" ? "1" : "0");
    if (row.at("case") == "case_001") {
      EXPECT_EQ(row.at("phase"), "static_clench");
    }
  }
  EXPECT_EQ(rows_of["case_000"], 8);
  EXPECT_EQ(rows_of["case_001"], 4);
}

TEST(SweepCommand, AnUnknownKeyInTheStudyIsNamed) {
  testing::TempDir dir;
  const std::string study =
      dir.write("bad.yaml", "name: bad\ncase: " + sourcePath("scenarios/goat_grinding.yaml") +
                                "\nparameters: {x: [1, 2]}\nmodes: grid\n");
  const testing::CliResult r = testing::runQuern("sweep " + study + " --out " + dir.file("o"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:4: 'modes': unknown key"));
}

TEST(SweepCommand, AnUnknownKeyInTheChangesIsNamedAtItsLineInTheStudy) {
  // Not at a line of the generated case file: the user wrote the study.
  testing::TempDir dir;
  const std::string study = dir.write(
      "bad.yaml", "name: bad\ncase: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
                      "\nparameters: {lift_mm: [0, 1]}\nchanges:\n  output: {vtk_frames: 0}\n"
                      "  contact: {stifness_N_per_m: 60000}\n");
  const testing::CliResult r = testing::runQuern("sweep " + study + " --out " + dir.file("o"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.yaml:6: 'contact.stifness_N_per_m': unknown key"));
  EXPECT_THAT(r.err, Not(HasSubstr("scenario.yaml")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/cases")));
}

TEST(SweepCommand, AMissingToothStopsTheSweepBeforeAnyCaseRuns) {
  // Teeth 46 and 47 are gone from the base case: moving 46 is a mistake of the study, found when
  // the cases are prepared (each is built, not run) and reported once, at its line in the study,
  // with the case it first broke; no case runs, so no run.log holds it and no plot is attempted.
  testing::TempDir dir;
  const std::string study = dir.write(
      "tooth.yaml",
      "name: tooth\ncase: " + sourcePath("scenarios/human_missing_46_47.yaml") +
          "\nparameters: {dz_mm: [0, 0.1]}\nchanges:\n  output: {vtk_frames: 0}\n"
          "  edits:\n    - move: {jaw: lower, region: T46, translate_mm: [0, 0, \"${dz_mm}\"]}\n");
  const testing::CliResult r = testing::runQuern("sweep " + study + " --out " + dir.file("o"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("tooth.yaml:7: 'edits.move.region': no part labelled 'T46' on the "
                               "lower jaw (in case_000: dz_mm = 0"));
  EXPECT_THAT(r.err, Not(HasSubstr("quern_plot")));
  EXPECT_THAT(r.out, Not(HasSubstr("Running")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/cases")));
}

}  // namespace
}  // namespace quern
