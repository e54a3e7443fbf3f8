// quern run interrupted as users interrupt it: Ctrl-C or SIGTERM to a real `quern run` process
// mid-run leaves a valid summary.json marked incomplete (who stopped it, when) and CSVs ending at
// a row boundary, exit 130 or 143; a rerun into an earlier run's folder never shows the old
// summary; kill -9 at random times never leaves a half-written file; a folder that holds other
// files is refused unless --overwrite.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/io/csv_writer.h"
#include "engine/io/run_folder.h"
#include "tests/support/cli.h"
#include "tests/support/random.h"
#include "tests/support/run_folder_checks.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::sourcePath;

// The coarse goat of the CLI tests, run long enough (2 s simulated, a minute or more of wall
// time) that a signal always finds it running: on the explicit path, whose steps are many and
// even (the shipped quasi-static default would finish the clench in a few load steps).
std::string longGoat(const testing::TempDir& dir, int vtk_frames = 4, double duration_s = 2.0) {
  return dir.write("long_goat.yaml",
                   "base: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
                       "\nname: long_goat\ntime: {integrator: explicit, duration_s: " +
                       std::to_string(duration_s) +
                       "}\noutput: {vtk_frames: " + std::to_string(vtk_frames) + "}\n");
}

// Waits until the file has at least `rows` data rows (the run is under way); false after 5 min.
bool waitForRows(const std::string& csv, long rows) {
  for (int k = 0; k < 3000; ++k) {
    if (fs::exists(csv) && testing::wholeCsvRows(csv) >= rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

nlohmann::json summaryOf(const std::string& dir) {
  return nlohmann::json::parse(testing::readFile(dir + "/summary.json"));
}

// The run is signalled once it has written 10 output times (40 rows of 4 regions).
void expectStoppedBy(int signal, const std::string& name, const testing::TempDir& dir) {
  const std::string out = dir.file("run");
  const pid_t pid = testing::startQuern({"run", longGoat(dir), "--out", out}, dir.file("log"));
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(waitForRows(out + "/resultants.csv", 40));
  kill(pid, signal);
  EXPECT_EQ(testing::waitQuern(pid), 128 + signal);
  const std::string log = testing::readFile(dir.file("log"));
  EXPECT_THAT(log, HasSubstr("stopped by " + name));

  const nlohmann::json s = summaryOf(out);
  EXPECT_EQ(s["status"], "stopped");
  EXPECT_FALSE(s["completed"].get<bool>());
  EXPECT_EQ(s["stopped_by"], name);
  const double reached = s["run"]["simulated_s"].get<double>();
  const double last_output = s["run"]["last_output_s"].get<double>();
  EXPECT_GT(last_output, 0.018);  // at least the 10th output time, 0.018 s
  EXPECT_LT(reached, 2.0);
  EXPECT_LE(last_output, reached);
  // Whole rows, every region at every output time, the last at the summary's last output time.
  const long rows = testing::wholeCsvRows(out + "/resultants.csv");
  EXPECT_GE(rows, 40);
  EXPECT_EQ(rows % 4, 0);
  const long pose_rows = testing::wholeCsvRows(out + "/pose.csv");
  EXPECT_EQ(pose_rows, rows / 4);
  const std::string csv = testing::readFile(out + "/pose.csv");
  const std::size_t last = csv.rfind('\n', csv.size() - 2) + 1;
  EXPECT_EQ(csv.substr(last, csv.find(',', last) - last), io::formatNumber(last_output));
  EXPECT_GE(testing::wholeContacts(out + "/contacts"), 1);
  // The readers see an incomplete run and say so.
  const io::RunFolder run = io::readRunFolder(out);
  EXPECT_FALSE(run.completed);
  EXPECT_EQ(io::incompleteReason(run).rfind("stopped by " + name, 0), 0u);
  EXPECT_EQ(static_cast<long>(run.times_s.size()), pose_rows);
}

TEST(RunCommand, SigintLeavesAnIncompleteSummaryAndWholeRowsAndExits130) {
  testing::TempDir dir;
  expectStoppedBy(SIGINT, "SIGINT", dir);
  // quern plot draws it as far as it got, and says it is incomplete (on stderr and in the titles).
  const testing::CliResult plot = testing::runQuern("plot " + dir.file("run"), dir);
  EXPECT_EQ(plot.exit_code, 0) << plot.out << plot.err;
  EXPECT_THAT(plot.err, HasSubstr("an incomplete run (stopped by SIGINT at t = "));
  for (const char* png : {"fig4_action_points.png", "fig5_vertical_shares.png"})
    EXPECT_GT(fs::file_size(dir.file("run/") + png), 20000u) << png;
}

TEST(RunCommand, SigtermLeavesAnIncompleteSummaryAndWholeRowsAndExits143) {
  testing::TempDir dir;
  expectStoppedBy(SIGTERM, "SIGTERM", dir);
}

TEST(RunCommand, ARerunIntoAnEarlierRunsFolderNeverShowsTheOldSummary) {
  // The case: a finished 0.04 s run, then a longer rerun into its folder, interrupted.
  testing::TempDir dir;
  const std::string out = dir.file("run");
  const testing::CliResult first = testing::runQuern(
      "run " + sourcePath("tests/scenarios/data/goat_small.yaml") + " -q --out " + out, dir);
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  ASSERT_EQ(summaryOf(out)["status"], "completed");
  const pid_t pid =
      testing::startQuern({"run", longGoat(dir, 200), "--out", out, "-q"}, dir.file("log"));
  // While it runs, summary.json is absent for a moment or says the new run is under way; once
  // it says so, resultants.csv is the new run's.
  bool running = false;
  for (int k = 0; k < 15000 && !(running && testing::wholeCsvRows(out + "/resultants.csv") >= 40);
       ++k) {
    if (fs::exists(out + "/summary.json")) {
      const nlohmann::json s = summaryOf(out);
      if (s["status"] == "completed") {
        EXPECT_EQ(s["scenario"]["name"], "goat_small");  // the old run, not yet cleared
        EXPECT_FALSE(running) << "the old summary came back";
      } else {
        EXPECT_EQ(s["status"], "running");
        EXPECT_EQ(s["scenario"]["name"], "long_goat");
        running = true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(running);
  kill(pid, SIGINT);
  EXPECT_EQ(testing::waitQuern(pid), 130);
  const nlohmann::json s = summaryOf(out);
  EXPECT_EQ(s["status"], "stopped");
  EXPECT_EQ(s["scenario"]["name"], "long_goat");
  // The contacts are the new run's alone: the index lists every frame in the folder.
  int frames = 0;
  for (const auto& e : fs::directory_iterator(out + "/contacts"))
    frames += e.path().extension() == ".vtp";
  // (The first run's five frames would be more than the new run's index lists.)
  EXPECT_GE(frames, 1);
  EXPECT_EQ(testing::wholeContacts(out + "/contacts"), frames);
}

TEST(RunCommand, KillNineAtRandomTimesNeverLeavesAHalfWrittenFile) {
  // A frame at every output (1.1 MB each, the .pvd rewritten each time), killed outright 18 times
  // at random moments, each rerun into the same folder.
  testing::TempDir dir;
  const std::string scenario = longGoat(dir, 100, 0.2);
  const std::string out = dir.file("run");
  testing::Random random(14);
  int frames_seen = 0;
  for (int kill_k = 0; kill_k < 18; ++kill_k) {
    const pid_t pid = testing::startQuern({"run", scenario, "--out", out, "-q"}, dir.file("log"));
    std::this_thread::sleep_for(std::chrono::milliseconds(random.integer(300, 3000)));
    kill(pid, SIGKILL);
    testing::waitQuern(pid);
    SCOPED_TRACE("kill " + std::to_string(kill_k));
    if (!fs::exists(out + "/summary.json")) continue;  // killed before the run began
    const nlohmann::json s = summaryOf(out);           // parses: never half a file
    if (s["status"] == "completed") {
      EXPECT_DOUBLE_EQ(s["run"]["simulated_s"].get<double>(), 0.2);
    } else {
      EXPECT_EQ(s["status"], "running");
    }
    for (const char* csv : {"resultants.csv", "pose.csv"})
      if (fs::exists(out + "/" + csv)) {
        EXPECT_GE(testing::wholeCsvRows(out + "/" + csv), 0) << csv;
      }
    const int frames = testing::wholeContacts(out + "/contacts");
    EXPECT_GE(frames, 0);
    frames_seen += frames;
    const io::RunFolder run = io::readRunFolder(out);
    EXPECT_EQ(run.completed, s["status"] == "completed");
  }
  EXPECT_GT(frames_seen, 18) << "the kills all came before the runs wrote anything";
}

TEST(RunCommand, AFolderOfOtherFilesIsRefusedUnlessOverwritten) {
  testing::TempDir dir;
  dir.write("mine/table.csv", "keep\n");
  dir.write("mine/notes.txt", "keep\n");
  const std::string scenario = sourcePath("tests/scenarios/data/goat_small.yaml");
  const testing::CliResult refused =
      testing::runQuern("run " + scenario + " -q --out " + dir.file("mine"), dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr(dir.file("mine")));
  EXPECT_THAT(refused.err, HasSubstr("--overwrite"));
  EXPECT_EQ(testing::readFile(dir.file("mine/table.csv")), "keep\n");
  const testing::CliResult overwritten =
      testing::runQuern("run " + scenario + " -q --overwrite --out " + dir.file("mine"), dir);
  EXPECT_EQ(overwritten.exit_code, 0) << overwritten.err;
  EXPECT_FALSE(fs::exists(dir.file("mine/table.csv")));
  EXPECT_EQ(testing::readFile(dir.file("mine/notes.txt")), "keep\n");
  EXPECT_EQ(summaryOf(dir.file("mine"))["status"], "completed");
}

}  // namespace
}  // namespace quern
