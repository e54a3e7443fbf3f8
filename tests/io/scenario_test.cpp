// Unit tests of engine/io/scenario: path expansion, base inheritance, error locations and
// dimensionless times. Every scenario is a small YAML file written into a fresh temp folder.
#include "engine/io/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/support/expect_error.h"
#include "tests/support/matchers.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using ::testing::HasSubstr;
using quern::testing::expectInputError;
using quern::testing::IsNearVec;
using quern::testing::IsRelNear;
using quern::testing::TempDir;

namespace fs = std::filesystem;

// Unit conversions are one multiplication: half an ulp.
constexpr double kRelUnit = 1e-15;

// Sets an environment variable for the scope of a test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    const char* old = std::getenv(name);
    if (old) old_ = old;
    had_ = old != nullptr;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (had_)
      ::setenv(name_.c_str(), old_.c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

TEST(Scenario, ResolvePathExpandsVariablesWithAndWithoutThemSet) {
  {
    ScopedEnv env("QUERN_TEST_MESHES", nullptr);
    EXPECT_EQ(resolvePath("${QUERN_TEST_MESHES:-meshes}/jaw.stl", "/data/study"), "/data/study/meshes/jaw.stl");
    EXPECT_EQ(resolvePath("${QUERN_TEST_MESHES:-/abs/meshes}/jaw.stl", "/data/study"), "/abs/meshes/jaw.stl");
  }
  {
    ScopedEnv env("QUERN_TEST_MESHES", "/scans/goat7");
    EXPECT_EQ(resolvePath("${QUERN_TEST_MESHES:-meshes}/jaw.stl", "/data/study"), "/scans/goat7/jaw.stl");
    EXPECT_EQ(resolvePath("${QUERN_TEST_MESHES}/jaw.stl", "/data/study"), "/scans/goat7/jaw.stl");
  }
  {
    ScopedEnv env("QUERN_TEST_MESHES", "");  // set but empty counts as unset
    EXPECT_EQ(resolvePath("${QUERN_TEST_MESHES:-meshes}/a.stl", "/d"), "/d/meshes/a.stl");
  }
  // Relative paths are joined to the folder and normalised; absolute ones are kept.
  EXPECT_EQ(resolvePath("../shared/a.yaml", "/data/study/sub"), "/data/study/shared/a.yaml");
  EXPECT_EQ(resolvePath("/etc/x.stl", "/data"), "/etc/x.stl");
  EXPECT_EQ(resolvePath("a/./b.stl", "/d"), "/d/a/b.stl");
}

TEST(Scenario, MinimalFileTakesItsNameFromTheFile) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write("clench.yaml", "description: just defaults\n"));
  EXPECT_EQ(s.name, "clench");
  EXPECT_EQ(s.description, "just defaults");
  EXPECT_TRUE(fs::path(s.file).is_absolute());
  EXPECT_TRUE(s.bases.empty());
  EXPECT_EQ(s.time.duration_s, 0.4);  // the documented defaults
  EXPECT_EQ(s.skin_m, 1e-4);
}

TEST(Scenario, RelativePathsResolveAgainstTheFileThatNamesThem) {
  TempDir dir;
  dir.write("common/base.yaml",
            "parts:\n  - {name: upper_LDA, jaw: upper, region: LDA, mesh: meshes/u.stl}\n"
            "  - {name: lower_LDA, jaw: lower, region: LDA, mesh: ../scans/l.stl, unit: um}\n");
  const Scenario s = loadScenario(dir.write("studies/child.yaml", "base: ../common/base.yaml\n"));
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_EQ(s.parts[0].mesh_path, (dir.path() / "common/meshes/u.stl").lexically_normal().string());
  EXPECT_EQ(s.parts[1].mesh_path, (dir.path() / "scans/l.stl").lexically_normal().string());
  EXPECT_EQ(s.parts[0].jaw, Jaw::kUpper);
  EXPECT_EQ(s.parts[0].unit_m, 1e-3);  // mm by default
  EXPECT_EQ(s.parts[1].unit_m, 1e-6);
  ASSERT_EQ(s.bases.size(), 1u);
  EXPECT_EQ(s.bases[0], (dir.path() / "common/base.yaml").lexically_normal().string());
}

TEST(Scenario, MeshPathsExpandEnvironmentVariables) {
  TempDir dir;
  ScopedEnv env("QUERN_TEST_SCANS", (dir.path() / "scans").string().c_str());
  const Scenario s = loadScenario(dir.write("a/s.yaml", "parts:\n  - {name: p, region: R, mesh: \"${QUERN_TEST_SCANS:-x}/p.stl\"}\n"));
  EXPECT_EQ(s.parts[0].mesh_path, (dir.path() / "scans/p.stl").string());
}

TEST(Scenario, ChildOverridesFieldsAndReplacesLists) {
  TempDir dir;
  dir.write("base.yaml",
            "name: base study\n"
            "time: {duration_s: 0.4, output_interval_ms: 2}\n"
            "regions: {LDA: {offset_mm: 0.1}, LJ: {offset_upper_mm: 0.7, offset_lower_mm: 0.6}}\n"
            "parts:\n  - {name: a, region: LDA, mesh: a.stl}\n  - {name: b, region: LJ, mesh: b.stl}\n"
            "clench:\n  springs:\n    - {node: NC, stiffness_N_per_m: 50000}\n    - {node: NR}\n");
  const Scenario s = loadScenario(dir.write("child.yaml",
                                            "base: base.yaml\n"
                                            "time: {duration_s: 0.8}\n"
                                            "regions: {LDA: {offset_upper_mm: 0.2}}\n"
                                            "parts:\n  - {name: c, region: RDA, mesh: c.stl}\n"
                                            "clench:\n  springs:\n    - {node: NL, prestrain_mm: 10}\n"));
  EXPECT_EQ(s.name, "child");  // a derived scenario without a name is named after its file
  EXPECT_THAT(s.time.duration_s, IsRelNear(0.8, kRelUnit));
  EXPECT_THAT(s.time.output_interval_s, IsRelNear(2e-3, kRelUnit));  // kept from the base
  ASSERT_EQ(s.parts.size(), 1u);                                     // the list replaces
  EXPECT_EQ(s.parts[0].name, "c");
  ASSERT_EQ(s.springs.size(), 1u);
  EXPECT_EQ(s.springs[0].node, "NL");
  EXPECT_THAT(s.springs[0].prestrain_m, IsRelNear(0.01, kRelUnit));
  // Region maps merge by name, field by field.
  ASSERT_EQ(s.regions.size(), 2u);
  EXPECT_EQ(s.regions[0].name, "LDA");
  EXPECT_THAT(s.regions[0].offset_upper_m, IsRelNear(2e-4, kRelUnit));
  EXPECT_THAT(s.regions[0].offset_lower_m, IsRelNear(1e-4, kRelUnit));
  EXPECT_THAT(s.regions[1].offset_upper_m, IsRelNear(7e-4, kRelUnit));
}

TEST(Scenario, EditsAppendToTheBaseEdits) {
  TempDir dir;
  dir.write("base.yaml", "edits:\n  - move: {region: LDA, translate_mm: [0, 0.1, 0]}\n");
  const Scenario s = loadScenario(dir.write("child.yaml",
                                            "base: base.yaml\n"
                                            "edits:\n  - move: {jaw: upper, region: RDA, rotate_deg: 2, axis: [0, 0, 2], about_mm: [10, 0, 0]}\n"));
  ASSERT_EQ(s.edits.size(), 2u);
  EXPECT_EQ(s.edits[0].region, "LDA");
  EXPECT_THAT(s.edits[0].translation_m, IsNearVec(Vec3(0, 1e-4, 0), 1e-19));
  EXPECT_EQ(s.edits[1].region, "RDA");
  EXPECT_EQ(s.edits[1].jaw, Jaw::kUpper);
  EXPECT_THAT(s.edits[1].rotation_axis, IsNearVec(Vec3::UnitZ(), 0.0));
  EXPECT_THAT(s.edits[1].rotation_rad, IsRelNear(2 * 3.14159265358979323846 / 180, kRelUnit));
  EXPECT_THAT(s.edits[1].rotation_centre_m, IsNearVec(Vec3(0.01, 0, 0), 1e-18));
  EXPECT_EQ(s.edits[0].file, (dir.path() / "base.yaml").string());
  EXPECT_EQ(s.edits[1].file, (dir.path() / "child.yaml").string());
}

TEST(Scenario, PairLawInheritsAChangedContactDefault) {
  // Base: pairs with their own friction; child: only a new default stiffness. The pair keeps its
  // friction and takes the child's stiffness, because laws resolve after the whole chain.
  TempDir dir;
  dir.write("base.yaml",
            "contact:\n  stiffness_N_per_m: 60000\n  pairs:\n    - {region: LDA, friction: {mu: 0.2}}\n    - RDA\n");
  const Scenario s = loadScenario(dir.write("child.yaml", "base: base.yaml\ncontact: {stiffness_N_per_mm: 30, damping_ms: 0.5}\n"));
  ASSERT_EQ(s.pairs.size(), 2u);
  EXPECT_EQ(s.pairs[0].name, "LDA");
  EXPECT_THAT(s.pairs[0].law.penalty.stiffness_N_per_m, IsRelNear(30000.0, kRelUnit));
  EXPECT_THAT(s.pairs[0].law.penalty.damping_s, IsRelNear(5e-4, kRelUnit));
  EXPECT_EQ(s.pairs[0].law.friction.mu, 0.2);
  EXPECT_EQ(s.pairs[1].name, "RDA");
  EXPECT_THAT(s.pairs[1].law.penalty.stiffness_N_per_m, IsRelNear(30000.0, kRelUnit));
  EXPECT_EQ(s.pairs[1].law.friction.mu, 0.0);
  // And a pair's own override wins over the default.
  const Scenario o = loadScenario(dir.write("own.yaml",
                                            "base: base.yaml\ncontact:\n  stiffness_N_per_m: 1000\n"
                                            "  pairs:\n    - {region: LJ, stiffness_N_per_m: 5, mode: lower_nodes}\n"));
  ASSERT_EQ(o.pairs.size(), 1u);
  EXPECT_EQ(o.pairs[0].law.penalty.stiffness_N_per_m, 5.0);
  EXPECT_EQ(o.pairs[0].mode, ContactMode::kLowerNodes);
}

TEST(Scenario, BaseLoopIsAnError) {
  TempDir dir;
  dir.write("a.yaml", "base: b.yaml\n");
  dir.write("b.yaml", "base: a.yaml\n");
  const InputError e = expectInputError([&] { loadScenario(dir.file("a.yaml")); });
  EXPECT_THAT(e.what(), HasSubstr("loops"));
  EXPECT_EQ(e.file(), (dir.path() / "a.yaml").string());
  dir.write("self.yaml", "base: ./self.yaml\n");
  EXPECT_THAT(expectInputError([&] { loadScenario(dir.file("self.yaml")); }).what(), HasSubstr("loops"));
}

TEST(Scenario, MissingBaseNamesTheFile) {
  TempDir dir;
  const InputError e = expectInputError([&] { loadScenario(dir.write("a.yaml", "base: nowhere.yaml\n")); });
  EXPECT_THAT(e.what(), HasSubstr("nowhere.yaml"));
  EXPECT_THAT(e.what(), HasSubstr("not found"));
}

TEST(Scenario, YamlSyntaxErrorNamesTheLine) {
  TempDir dir;
  const std::string path = dir.write("broken.yaml", "name: x\ntime:\n  duration_s: [0.4\n  dt_s: 1e-4\n");
  const InputError e = expectInputError([&] { loadScenario(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_THAT(e.what(), HasSubstr("YAML syntax error"));
  // The unclosed flow sequence opens on line 3; yaml-cpp reports where it notices, line 3 or 4.
  EXPECT_GE(e.line(), 3);
  EXPECT_LE(e.line(), 5);
}

TEST(Scenario, UnknownKeysAnywhereNameFileKeyAndLine) {
  TempDir dir;
  {
    const std::string path = dir.write("f.yaml", "name: x\ncontact:\n  stiffness_N_per_m: 1\n  friction:\n    muu: 0.3\n");
    const InputError e = expectInputError([&] { loadScenario(path); });
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "contact.friction.muu");
    EXPECT_EQ(e.line(), 5);
    EXPECT_THAT(e.what(), HasSubstr(path + ":5: 'contact.friction.muu': unknown key"));
  }
  {
    const std::string path = dir.write("top.yaml", "name: x\ndurration_s: 3\n");
    const InputError e = expectInputError([&] { loadScenario(path); });
    EXPECT_EQ(e.key(), "durration_s");
    EXPECT_EQ(e.line(), 2);
  }
  {
    const std::string path = dir.write("pair.yaml", "contact:\n  pairs:\n    - LDA\n    - {region: RDA, stifness_N_per_m: 4}\n");
    const InputError e = expectInputError([&] { loadScenario(path); });
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "contact.pairs[1].stifness_N_per_m");
    EXPECT_EQ(e.line(), 4);
  }
  {
    // In a base file: the base is named, not the child.
    dir.write("badbase.yaml", "time:\n  duration_s: 1\n  dtt_s: 2\n");
    const InputError e = expectInputError([&] { loadScenario(dir.write("c.yaml", "base: badbase.yaml\n")); });
    EXPECT_EQ(e.file(), (dir.path() / "badbase.yaml").string());
    EXPECT_EQ(e.key(), "time.dtt_s");
    EXPECT_EQ(e.line(), 3);
  }
  {
    const std::string path = dir.write("load.yaml", "loads:\n  - node: NC\n    Fx: {law: constant, value_N: 1, strat_s: 0.1}\n");
    const InputError e = expectInputError([&] { loadScenario(path); });
    EXPECT_EQ(e.key(), "loads[0].Fx.strat_s");
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(Scenario, DimensionlessTimesResolveAgainstTheDuration) {
  TempDir dir;
  dir.write("base.yaml",
            "time: {duration_s: 0.4}\n"
            "loads:\n  - node: NC\n"
            "    Fx: {law: constant, value_N: 5, start_t_dimless: 0.5}\n"
            "    Fy: {law: ramp, to_N: -10, t0_t_dimless: 0.25, t1_s: 0.3}\n"
            "    Fz: {law: table, t_dimless: [0, 0.5, 1], F_N: [0, 2, 0]}\n"
            "phases:\n  - {name: clench, end_t_dimless: 0.25}\n  - {name: slide, end_s: 0.4}\n");
  const Scenario s = loadScenario(dir.file("base.yaml"));
  ASSERT_EQ(s.loads.size(), 1u);
  const LoadLaw fx = s.loads[0].force[0].resolve(s.time.duration_s);
  EXPECT_THAT(fx.start_s, IsRelNear(0.2, kRelUnit));
  EXPECT_EQ(fx.at(0.19), 0.0);
  EXPECT_EQ(fx.at(0.21), 5.0);
  const LoadLaw fy = s.loads[0].force[1].resolve(s.time.duration_s);
  EXPECT_THAT(fy.t0_s, IsRelNear(0.1, kRelUnit));
  EXPECT_EQ(fy.t1_s, 0.3);  // seconds stay seconds
  const LoadLaw fz = s.loads[0].force[2].resolve(s.time.duration_s);
  EXPECT_THAT(fz.table_t_s, ::testing::ElementsAre(0.0, 0.2, 0.4));
  ASSERT_EQ(s.phases.size(), 2u);
  EXPECT_THAT(s.phases[0].end.seconds(s.time.duration_s), IsRelNear(0.1, kRelUnit));
  EXPECT_EQ(s.phases[1].end.seconds(s.time.duration_s), 0.4);
  // A derived scenario with twice the duration keeps the dimensionless times in proportion.
  const Scenario c = loadScenario(dir.write("long.yaml", "base: base.yaml\ntime: {duration_s: 0.8}\n"));
  EXPECT_THAT(c.loads[0].force[0].resolve(c.time.duration_s).start_s, IsRelNear(0.4, kRelUnit));
  EXPECT_THAT(c.loads[0].force[2].resolve(c.time.duration_s).table_t_s, ::testing::ElementsAre(0.0, 0.4, 0.8));
  EXPECT_EQ(c.loads[0].force[1].resolve(c.time.duration_s).t1_s, 0.3);
}

TEST(Scenario, TimeGivenBothWaysIsAnError) {
  TempDir dir;
  const InputError e = expectInputError([&] {
    loadScenario(dir.write("s.yaml", "loads:\n  - node: NC\n    Fx: {law: constant, value_N: 1, start_s: 0.1, start_t_dimless: 0.2}\n"));
  });
  EXPECT_THAT(e.what(), HasSubstr("not both"));
  EXPECT_EQ(e.line(), 3);
}

TEST(Scenario, TableChecksItsShape) {
  TempDir dir;
  EXPECT_THAT(expectInputError([&] { loadScenario(dir.write("a.yaml", "loads:\n  - node: N\n    Fx: {law: table, t_s: [0, 1], F_N: [1]}\n")); }).what(),
              HasSubstr("as many forces as times"));
  EXPECT_THAT(expectInputError([&] { loadScenario(dir.write("b.yaml", "loads:\n  - node: N\n    Fx: {law: table, t_s: [0, 0], F_N: [1, 2]}\n")); }).what(),
              HasSubstr("increase"));
}

TEST(Scenario, DtAutoRestoresTheAutomaticStep) {
  // TimeSettings::dt_s: "empty: automatic"; the reader handles `dt: auto`, so that a derived
  // scenario can return to the automatic step after a base fixed one.
  TempDir dir;
  dir.write("base.yaml", "time: {dt_s: 1e-5}\n");
  EXPECT_THAT(*loadScenario(dir.file("base.yaml")).time.dt_s, IsRelNear(1e-5, kRelUnit));
  const Scenario s = loadScenario(dir.write("auto.yaml", "base: base.yaml\ntime: {dt: auto}\n"));
  EXPECT_FALSE(s.time.dt_s.has_value());
  const Scenario plain = loadScenario(dir.write("plain.yaml", "time: {dt: auto, duration_s: 1}\n"));
  EXPECT_FALSE(plain.time.dt_s.has_value());
}

TEST(Scenario, BareDtMustBeAuto) {
  // A number needs its unit (dt_s, dt_ms, dt_us); the bare key only takes the word auto.
  TempDir dir;
  const InputError e = expectInputError([&] { loadScenario(dir.write("s.yaml", "name: x\ntime:\n  dt: 1e-5\n")); });
  EXPECT_EQ(e.key(), "time.dt");
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.what(), HasSubstr("dt_s"));
}

TEST(Scenario, StepLongerThanTheDurationIsAnError) {
  TempDir dir;
  EXPECT_THAT(expectInputError([&] { loadScenario(dir.write("s.yaml", "time: {duration_s: 0.01, dt_s: 0.02}\n")); }).what(),
              HasSubstr("longer than the duration"));
}

TEST(Scenario, ContactSettingsAndModes) {
  TempDir dir;
  const Scenario s = loadScenario(dir.write("s.yaml",
                                            "contact:\n  mode: upper_nodes\n  law: pressure\n  pressure_MPa_per_mm: 3\n"
                                            "  skin_mm: 0.2\n  friction: {mu: 0.1, stick_stiffness_ratio: 0.5}\n  pairs: [LDA]\n"));
  EXPECT_EQ(s.default_mode, ContactMode::kUpperNodes);
  EXPECT_EQ(s.default_law.penalty.law, StiffnessLaw::kPressure);
  EXPECT_THAT(s.default_law.penalty.pressure_N_per_m3, IsRelNear(3e9, kRelUnit));
  EXPECT_THAT(s.skin_m, IsRelNear(2e-4, kRelUnit));
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.pairs[0].mode, ContactMode::kUpperNodes);
  EXPECT_EQ(s.pairs[0].law.friction.stick_stiffness_ratio, 0.5);
  // A pressure law without its modulus is an error naming the key.
  EXPECT_THAT(expectInputError([&] { loadScenario(dir.write("p.yaml", "contact: {law: pressure}\n")); }).key(),
              "contact.pressure_N_per_m3");
}

}  // namespace
}  // namespace quern::io
