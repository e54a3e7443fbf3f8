// The quern command line as a user meets it: a run writes every documented output, the outputs
// read back in VTK and plot, and every kind of bad input gives one clear error naming the file,
// the key and the line, a non-zero exit, and no crash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/units.h"
#include "engine/geometry/primitives.h"
#include "engine/io/mesh_io.h"
#include "tests/support/cli.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using ::testing::HasSubstr;
using testing::sourcePath;

struct Result {
  int exit_code;
  std::string out;  // stdout and stderr together
  std::string err;  // stderr alone
};

Result run(const std::string& args, const testing::TempDir& dir) {
  const testing::CliResult c = testing::runQuern(args, dir);
  return {c.exit_code, c.out + c.err, c.err};
}

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// A valid one-region scenario with two box meshes, into which each test writes one mistake.
struct BoxScenario {
  explicit BoxScenario(const testing::TempDir& dir) : dir_(dir) {
    io::saveMesh(dir.file("upper.stl"),
                 makeBox(Vec3(-0.02, -0.01, -0.02), Vec3(0.02, 0, 0.02), {4, 1, 4}),
                 units::kMillimetre);
    io::saveMesh(dir.file("lower.stl"),
                 makeBox(Vec3(-0.005, 0, -0.005), Vec3(0.005, 0.004, 0.005), {4, 2, 4}),
                 units::kMillimetre);
  }
  std::string text(const std::string& contact_extra = "",
                   const std::string& lower_mesh = "lower.stl") const {
    return "name: boxes\n"
           "parts:\n"
           "  - {name: top, jaw: upper, region: R, mesh: upper.stl, unit: mm}\n"
           "  - {name: block, jaw: lower, region: R, mesh: " +
           lower_mesh +
           ", unit: mm}\n"
           "contact:\n"
           "  stiffness_N_per_m: 60000\n" +
           contact_extra +
           "nodes:\n"
           "  C: {point_mm: [0, 2, 0]}\n"
           "loads:\n"
           "  - node: C\n"
           "    Fy: {law: constant, value_N: -10}\n"
           "time: {duration_s: 0.002, dt_s: 1.0e-6, mass_damping_per_s: 1000}\n";
  }
  std::string write(const std::string& yaml) const { return dir_.write("case.yaml", yaml); }
  const testing::TempDir& dir_;
};

void expectOneClearError(const Result& r, const std::string& file, const std::string& key,
                         int line) {
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("quern: error: "));
  EXPECT_THAT(r.err, HasSubstr(file));
  if (!key.empty()) {
    EXPECT_THAT(r.err, HasSubstr("'" + key + "'"));
  }
  if (line > 0) {
    EXPECT_THAT(r.err, HasSubstr(file + ":" + std::to_string(line)));
  }
}

TEST(QuernCli, RunWritesEveryOutputAndTheyReadBack) {
  testing::TempDir dir;
  const std::string out = dir.file("run");
  const Result r =
      run("run " + sourcePath("tests/scenarios/data/goat_small.yaml") + " --out " + out, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // The progress bar and the closing table of shares per phase.
  EXPECT_THAT(r.err, HasSubstr("100.0%"));
  EXPECT_THAT(r.out, HasSubstr("static_clench"));
  EXPECT_THAT(r.out, HasSubstr("stroke"));

  const auto rows = testing::readCsv(out + "/resultants.csv");
  ASSERT_FALSE(rows.empty());
  for (const char* column : {"time_s",
                             "t_dimless",
                             "region",
                             "Fx_N",
                             "Fy_N",
                             "Fz_N",
                             "Mx_Nm",
                             "My_Nm",
                             "Mz_Nm",
                             "ax_mm",
                             "ay_mm",
                             "az_mm",
                             "cx_mm",
                             "cy_mm",
                             "cz_mm",
                             "contact_nodes",
                             "area_mm2",
                             "max_pen_mm",
                             "vertical_share_pct",
                             "F_over_clench"})
    EXPECT_TRUE(rows.front().count(column)) << column;
  EXPECT_EQ(rows.size() % 4, 0u);  // one row per output time and region

  const nlohmann::json summary = nlohmann::json::parse(testing::readFile(out + "/summary.json"));
  EXPECT_EQ(summary["scenario"]["name"], "goat_small");
  EXPECT_NEAR(summary["clench"]["total_N"].get<double>(), 650.0, 0.1);
  EXPECT_GT(summary["run"]["sim_per_wall"].get<double>(), 0.0);
  ASSERT_EQ(summary["phases"].size(), 2u);
  for (const char* r4 : {"LDA", "RDA", "LJ", "RJ"})
    EXPECT_TRUE(summary["phases"][0]["regions"].contains(r4)) << r4;
  EXPECT_TRUE(summary["time_step"].contains("initial_critical_dt_s"));

  const std::string pose = testing::readFile(out + "/pose.csv");
  for (const char* column :
       {"NCx_mm", "qw", "rx_deg", "spring_NC_Fy_N", "load_NC_Fz_N", "contact_Fy_N"})
    EXPECT_THAT(pose, HasSubstr(column));

  // VTK's own reader takes the frames.
  const std::string readback =
      std::string(QUERN_PYTHON) + " " + sourcePath("tests/tools/plot/vtk_readback.py") + " " + out;
  EXPECT_EQ(std::system(readback.c_str()), 0) << readback;

  // The seed's Figs 4-6 as PNG.
  const Result plot = run("plot " + out, dir);
  EXPECT_EQ(plot.exit_code, 0) << plot.out;
  for (const char* png :
       {"fig4_action_points.png", "fig5_vertical_shares.png", "fig6_forces_and_points.png"})
    EXPECT_GT(std::filesystem::file_size(out + "/" + png), 20000u) << png;
}

TEST(QuernCli, InfoDescribesTheModel) {
  testing::TempDir dir;
  // goat_small takes goat_grinding's quasi-static integrator: info names it and its load steps
  // (the explicit critical step is the integrator tests' business).
  const Result r = run("info " + sourcePath("tests/scenarios/data/goat_small.yaml"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* text :
       {"lower_LDA", "upper_RJ", "Contact pairs", "Reported regions", "Initial penetration", "mass",
        "NC", "total clench force 650.0 N", "Integrator: quasi_static", "load steps per phase",
        "Sphere fits", "occlusal (LDA+RDA lower)", "articular (LJ+RJ lower)"})
    EXPECT_THAT(r.out, HasSubstr(text));
}

TEST(QuernCli, InfoPrintsTheEffectiveScenarioAfterAllChanges) {
  // A derived case: the base plus a moved arch, a removed part and a changed friction. info
  // lists the changes and prints the resolved scenario they give (the same JSON as summary.json).
  testing::TempDir dir;
  const std::string derived =
      dir.write("derived.yaml", "base: " + sourcePath("tests/scenarios/data/goat_small.yaml") +
                                    "\nname: derived\n"
                                    "contact: {friction: {mu: 0.05}}\n"
                                    "edits:\n"
                                    "  - move: {region: RDA, translate_mm: [0, -4, 0]}\n");
  const Result r = run("info " + derived, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("derived from"));
  EXPECT_THAT(r.out, HasSubstr("settings changed against"));
  EXPECT_THAT(r.out, HasSubstr("mu: 0.02 -> 0.05"));  // the base's friction and the derived one
  EXPECT_THAT(r.out, HasSubstr("changes, in order:"));
  EXPECT_THAT(r.out, HasSubstr("\"translate_mm\":[0.0,-4.0,0.0]"));
  // The compact table points to --json rather than printing the whole scenario.
  EXPECT_THAT(r.out, HasSubstr("quern info --json"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("\"name\": \"derived\"")));
  // --json: the effective scenario alone, as JSON (stdout parses whole).
  const testing::CliResult j = testing::runQuern("info --json " + derived, dir);
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json effective = nlohmann::json::parse(j.out);
  EXPECT_EQ(effective["name"], "derived");
  EXPECT_EQ(effective["contact"]["friction"]["mu"].get<double>(), 0.05);
}

TEST(QuernCli, EveryUsageErrorExitsWithTwoAndOneLineSaysWhy) {
  // One case per kind of usage error CLI11 raises (its own codes were 105-114) and per check of
  // ours; each exits 2 with the reason on stderr.
  testing::TempDir dir;
  const std::string goat = sourcePath("tests/scenarios/data/goat_small.yaml");
  const std::string run_dir = dir.path().string();
  std::ofstream(dir.file("summary.json")) << "{}";  // looks like a run folder
  const struct {
    std::string args, says;
  } cases[] = {
      {"rn " + goat, "unknown subcommand 'rn'; did you mean 'run'?"},
      {"compar a b", "did you mean 'compare'?"},
      {"frobnicate", "unknown subcommand 'frobnicate'"},
      {"", "A subcommand is required"},
      {"run --out x", "scenario is required"},
      {"run " + goat, "--out is required"},
      {"run " + goat + " --out x --threads many", "--threads"},
      {"run " + goat + " --out x --threads -1", "--threads"},
      {"run " + goat + " --out x --frobnicate", "frobnicate"},
      {"plot " + run_dir + " --point middle", "--point: middle not in"},
      {"compare " + goat, "inputs"},
      {"compare " + goat + " " + goat + " --threads x", "--threads"},
      {"info " + run_dir, "a run folder: quern info wants a scenario file"},
      {"report /nonexistent/folder", "not a folder"},
      {"report " + run_dir + "/contacts", run_dir +
                                              "/contacts: no summary.json (a run folder), "
                                              "compare.json (a compare folder) or sweep.json"},
      {"run " + goat + " --out x --threads abc", "expected a whole number of threads"},
      {"run " + goat + " --out x --threads 100000", "at most 1024 threads"},
      {"sweep s.yaml --threads 5000", "at most 1024 threads"},
      {"run " + dir.file("no_scenario_here") + " --out x", "is a folder: expected a scenario"},
  };
  std::filesystem::create_directories(dir.path() / "contacts");
  std::filesystem::create_directories(dir.file("no_scenario_here"));
  for (const auto& c : cases) {
    const Result r = run(c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << "quern " << c.args << "\n" << r.out;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << "quern " << c.args;
    // One short reason, not a range of 300 digits (CLI11's check of a number printed one).
    EXPECT_LT(r.err.size(), 400u) << "quern " << c.args << "\n" << r.err;
  }
}

TEST(QuernCli, VersionAndHelpExitZero) {
  testing::TempDir dir;
  const Result v = run("--version", dir);
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_THAT(v.out, HasSubstr("quern " QUERN_VERSION));
  EXPECT_EQ(run("--help", dir).exit_code, 0);
  EXPECT_EQ(run("run --help", dir).exit_code, 0);
}

TEST(QuernCli, QuernPythonIsLookedUpOnPathAndAMissingNumpyNamesThePackages) {
  testing::TempDir dir;
  const std::string goat_dir = dir.path().string();
  // Not on PATH: named, exit 2.
  const testing::CliResult none =
      testing::runQuern("plot " + goat_dir, dir, "QUERN_PYTHON=no_such_python3");
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_THAT(none.err, HasSubstr("no_such_python3: 'QUERN_PYTHON': not found on PATH"));
  // A bare name on PATH runs: a Python that lacks numpy (a wrapper hiding it) is told the
  // Debian packages, without a traceback.
  const std::string bin = dir.file("bin");
  std::filesystem::create_directories(bin);
  const std::string wrapper = dir.write(
      "bin/python_without_numpy",
      "#!/bin/sh\nshift 2\nexec " QUERN_PYTHON
      " -c 'import sys, runpy; sys.modules[\"numpy\"] = None; "
      "runpy.run_module(\"quern_plot\", run_name=\"__main__\", alter_sys=True)' \"$@\"\n");
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  const testing::CliResult r = testing::runQuern(
      "plot " + goat_dir, dir, "PATH=" + bin + ":$PATH QUERN_PYTHON=python_without_numpy");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("has no numpy: install the Debian packages python3-numpy"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("Traceback")));
}

TEST(QuernCli, GenerateWritesEveryRegisteredJawAsMeshes) {
  testing::TempDir dir;
  const Result r =
      run("generate human_jaw --edge-mm 1.0 --format stl --out " + dir.file("human"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* part : {"T11", "T48", "lower_LJ", "upper_RJ"})
    EXPECT_THAT(r.out, HasSubstr(part));
  EXPECT_THAT(r.out, HasSubstr("landmark mandible_centre"));
  const Result unknown = run("generate horse_jaw --out " + dir.file("x"), dir);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("goat_jaw"));
  EXPECT_THAT(unknown.err, HasSubstr("human_jaw"));
}

TEST(QuernCli, AnUnknownKeyNamesFileKeyAndLine) {
  testing::TempDir dir;
  BoxScenario s(dir);
  const std::string file = s.write(s.text("  friction: {mu: 0.1, muu: 0.2}\n"));
  expectOneClearError(run("run " + file + " --out " + dir.file("o"), dir), file,
                      "contact.friction.muu", 7);
}

TEST(QuernCli, AQuantityWithoutItsUnitIsRejected) {
  testing::TempDir dir;
  BoxScenario s(dir);
  const std::string file = s.write(s.text("  skin: 0.1\n"));
  const Result r = run("run " + file + " --out " + dir.file("o"), dir);
  expectOneClearError(r, file, "contact.skin", 7);
  EXPECT_THAT(r.err, HasSubstr("skin_mm"));
}

TEST(QuernCli, AValueOutOfRangeIsRejected) {
  testing::TempDir dir;
  BoxScenario s(dir);
  const std::string file = s.write(s.text("  friction: {mu: -0.5}\n"));
  const Result r = run("run " + file + " --out " + dir.file("o"), dir);
  expectOneClearError(r, file, "contact.friction.mu", 7);
  EXPECT_THAT(r.err, HasSubstr("out of range"));
}

TEST(QuernCli, NamesThatMatchNoPartAreNamedAtTheirLine) {
  testing::TempDir dir;
  BoxScenario s(dir);
  std::string file = s.write(s.text("  pairs: [R, Q]\n"));
  Result r = run("run " + file + " --out " + dir.file("o"), dir);
  expectOneClearError(r, file, "contact.pairs", 7);
  EXPECT_THAT(r.err, HasSubstr("pair 'Q' has no part"));
  // The base text has 12 lines; the mistakes follow it.
  file = s.write(s.text() + "regions:\n  Q: {offset_mm: 0.1}\n");
  r = run("run " + file + " --out " + dir.file("o"), dir);
  expectOneClearError(r, file, "regions.Q", 14);
  file = s.write(s.text() + "report_regions:\n  both: [X*]\n");
  r = run("run " + file + " --out " + dir.file("o"), dir);
  expectOneClearError(r, file, "report_regions.both", 14);
}

TEST(QuernCli, AMissingMeshNamesTheMeshAndThePartThatReadsIt) {
  testing::TempDir dir;
  BoxScenario s(dir);
  const std::string file = s.write(s.text("", "nowhere.stl"));
  const Result r = run("run " + file + " --out " + dir.file("o"), dir);
  expectOneClearError(r, file, "parts.block.mesh", 4);
  EXPECT_THAT(r.err, HasSubstr(dir.file("nowhere.stl")));
  EXPECT_THAT(r.err, HasSubstr("not found"));
}

TEST(QuernCli, AnOpenOrInsideOutMeshIsRejectedWhereASolidIsNeeded) {
  testing::TempDir dir;
  BoxScenario s(dir);
  TriMesh open = makeBox(Vec3(-0.005, 0, -0.005), Vec3(0.005, 0.004, 0.005), {4, 2, 4});
  open.triangles.pop_back();
  io::saveMesh(dir.file("open.stl"), open, units::kMillimetre);
  TriMesh flipped = makeBox(Vec3(-0.005, 0, -0.005), Vec3(0.005, 0.004, 0.005), {4, 2, 4});
  flipOrientation(flipped);
  io::saveMesh(dir.file("flipped.stl"), flipped, units::kMillimetre);
  const std::string file = s.write(s.text("", "open.stl"));
  Result r = run("run " + file + " --out " + dir.file("o"), dir);
  expectOneClearError(r, file, "parts.block.mesh", 4);
  EXPECT_THAT(r.err, HasSubstr("open.stl"));
  EXPECT_THAT(r.err, HasSubstr("open surface"));
  r = run("run " + s.write(s.text("", "flipped.stl")) + " --out " + dir.file("o"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("flipped.stl"));
  EXPECT_THAT(r.err, HasSubstr("inside out"));
}

TEST(QuernCli, AYamlSyntaxErrorNamesTheLine) {
  testing::TempDir dir;
  BoxScenario s(dir);
  const std::string file = s.write(s.text() + "phases: [{name: a, end_s: 0.001}\n");
  const Result r = run("run " + file + " --out " + dir.file("o"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(file + ":"));
  EXPECT_THAT(r.err, HasSubstr("YAML syntax error"));
}

TEST(QuernCli, AnUnsetVariableWithoutDefaultIsNamed) {
  testing::TempDir dir;
  BoxScenario s(dir);
  std::string text = s.text();
  text.replace(text.find("mesh: upper.stl"), 15, "mesh: \"${QUERN_TEST_SURELY_UNSET}/upper.stl\"");
  const std::string file = s.write(text);
  const Result r = run("run " + file + " --out " + dir.file("o"), dir);
  expectOneClearError(r, file, "parts[0].mesh", 3);
  EXPECT_THAT(r.err, HasSubstr("QUERN_TEST_SURELY_UNSET"));
}

TEST(QuernCli, VariablesExpandWithDefaults) {
  testing::TempDir dir;
  BoxScenario s(dir);
  std::string text = s.text();
  text.replace(text.find("mesh: upper.stl"), 15,
               "mesh: \"${QUERN_TEST_SURELY_UNSET:-.}/upper.stl\"");
  const Result r = run("run " + s.write(text) + " --out " + dir.file("o") + " -q", dir);
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(QuernCli, AnUnstableRunStopsWithAnErrorAndKeepsWhatItWrote) {
  testing::TempDir dir;
  BoxScenario s(dir);
  std::string text = s.text();
  // A step 25 times the critical one, undamped: the contact blows up within a few bounces.
  const std::string damped = "dt_s: 1.0e-6, mass_damping_per_s: 1000";
  text.replace(text.find(damped), damped.size(), "dt_s: 1.0e-3, output_interval_s: 1.0e-3");
  text.replace(text.find("duration_s: 0.002"), 17, "duration_s: 0.5");
  const std::string out = dir.file("o");
  const Result r = run("run " + s.write(text) + " --out " + out + " -q", dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("critical"));
  EXPECT_THAT(r.err, HasSubstr("unstable"));
  // The rows written before the failure are on disk, and the summary says why the run stopped.
  EXPECT_GE(testing::readCsv(out + "/resultants.csv").size(), 1u);
  const nlohmann::json summary = nlohmann::json::parse(testing::readFile(out + "/summary.json"));
  EXPECT_FALSE(summary["completed"].get<bool>());
  EXPECT_THAT(summary["failure"].get<std::string>(), HasSubstr("unstable"));
}

}  // namespace
}  // namespace quern
