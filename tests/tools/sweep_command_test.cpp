// quern sweep locally: nine derived cases of the displaced goat arch, run in parallel and
// collected into one tidy table. (The Slurm array is tests/tools/slurm_sweep_test.sh.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "tests/support/cli.h"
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
