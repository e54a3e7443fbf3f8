// Unit tests of engine/io/scenario_json: the effective scenario as JSON "with every default
// resolved (SI values, with units in keys)" (docs/outputs.md, summary.json).
#include "engine/io/scenario_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"
#include "tools/generators/registry.h"

namespace quern::io {
namespace {

using quern::testing::TempDir;

// Keys of dimensionless numbers (ratios, counts, unit vectors, flags).
const std::set<std::string> kDimensionless = {
    "mu", "stick_stiffness_ratio", "dt_safety", "vtk_frames", "axis", "t_dimless", "closed",
    "seat_upper_fraction", "load_steps", "max_iterations", "max_bisections", "relative_tolerance",
    "stall_tolerance",
    // muscles, excitations (fractions of full activation), bolus, motion
    "tendon_ratio", "from", "to", "value", "amplitude", "offset", "u", "between", "nu",
    "crush_strain", "softening_strain", "crushed_residual", "friction_mu", "scale", "height",
    "width", "cycles", "steps_per_cycle", "fork_x", "fork_y",
    // generator recipes (geometry.recipe_resolved)
    "back_edge_factor", "m3_third_lobe_fraction", "teeth_per_jaw"};
const std::vector<std::string> kUnitSuffixes = {
    "_m",        "_mm",    "_um",        "_s",  "_N",         "_N_per_m",     "_N_per_m3",
    "_kg",       "_kg_m2", "_kg_per_m3", "_Hz", "_rad",       "_deg",         "_per_s",
    "_m_per_s2", "_m2",    "_MPa",       "_ms", "_N_s_per_m", "_N_m_per_rad", "_N_m_s_per_rad"};

bool hasUnit(const std::string& key) {
  if (kDimensionless.count(key) || key == "s") return true;  // {"s": 0.1} inside a time value
  for (const std::string& u : kUnitSuffixes)
    if (key.size() > u.size() && key.compare(key.size() - u.size(), u.size(), u) == 0) return true;
  return false;
}

// Every number (or list of numbers) in the tree sits under a key that carries its unit.
void collectUnitless(const nlohmann::json& j, const std::string& key, const std::string& path,
                     std::vector<std::string>& out) {
  if (j.is_object()) {
    // A map of named points under a key with its unit (condyles_mm: {left: [...]}) keeps it.
    const bool unit_for_all = !key.empty() && hasUnit(key) && !kDimensionless.count(key);
    for (auto it = j.begin(); it != j.end(); ++it)
      collectUnitless(it.value(), unit_for_all ? key : it.key(), path + "." + it.key(), out);
  } else if (j.is_array()) {
    for (const auto& item : j) collectUnitless(item, item.is_object() ? "" : key, path + "[]", out);
  } else if (j.is_number() && !hasUnit(key)) {
    out.push_back(path);
  }
}

Scenario fullScenario(const TempDir& dir, const std::string& time_yaml) {
  return loadScenario(dir.write(
      "s.yaml",
      "name: full\n"
      "parts:\n  - {name: a, jaw: upper, region: LDA, mesh: a.stl, unit: mm}\n"
      "lower_jaw: {mass_from: given, mass_g: 200, centre_of_mass_mm: [1, 2, 3],\n"
      "            inertia_kg_mm2: [200, 300, 400, 10, 0, -5]}\n"
      "regions: {LJ: {offset_mm: 0.7}}\n"
      "contact:\n  stiffness_N_per_m: 60000\n  friction: {mu: 0.2}\n  pairs: [LDA, {region: LJ, "
      "damping_ms: 1}]\n"
      "nodes: {NC: {point_mm: [0, 10, 0]}}\n"
      "clench: {springs: [{node: NC}]}\n"
      "loads:\n  - node: NC\n    Fx: {law: sinusoid, amplitude_N: 2, frequency_Hz: 3, "
      "start_t_dimless: 0.5}\n"
      "    Fz: {law: table, t_s: [0, 0.2], F_N: [0, 1]}\n"
      "edits:\n  - move: {region: LDA, translate_mm: [0, 0.1, 0], rotate_deg: 1}\n"
      "  - remove: {region: T47}\n"
      "  - add_part: {name: c, region: T46, mesh: c.stl, unit: mm}\n"
      "  - crown: {tooth: T47, height_offset_mm: -0.2, height_from: touch, shape: mirror}\n" +
          time_yaml + "phases:\n  - {name: clench, end_t_dimless: 0.5}\n"));
}

TEST(ScenarioJson, EveryNumberCarriesItsUnitInTheKey) {
  TempDir dir;
  for (const std::string& time : {std::string("time: {duration_s: 0.4, dt_s: 5e-5}\n"),
                                  std::string("time: {duration_s: 0.4, dt: auto}\n")}) {
    const nlohmann::json j = toJson(fullScenario(dir, time));
    std::vector<std::string> unitless;
    collectUnitless(j, "", "", unitless);
    EXPECT_TRUE(unitless.empty()) << time << "numbers without a unit in their key: "
                                  << ::testing::PrintToString(unitless);
  }
}

// The human scenarios' muscles, excitations, bolus, motion and bite plate are part of the
// effective scenario (quern info --json, summary.json), each number with its unit.
TEST(ScenarioJson, MusclesBolusMotionAndBitePlateAreInTheEffectiveScenario) {
  generators::registerProjectGenerators();
  const std::string dir = std::string(QUERN_SOURCE_DIR) + "/scenarios/";
  const nlohmann::json bite = toJson(loadScenario(dir + "human_f1_molar_bite.yaml"));
  EXPECT_EQ(bite.at("muscles").at("law"), "given");
  EXPECT_EQ(bite.at("muscles").at("working_side"), "right");
  ASSERT_EQ(bite.at("excitation").size(), 10u);  // the file's ten ramps, in order
  EXPECT_EQ(bite.at("excitation")[0].at("muscles"), "rsm");
  EXPECT_DOUBLE_EQ(bite.at("excitation")[0].at("to").get<double>(), 0.1313);
  EXPECT_DOUBLE_EQ(bite.at("bolus").at("thickness_mm").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(bite.at("bolus").at("E_MPa").get<double>(), 20.0);
  const nlohmann::json curve = toJson(loadScenario(dir + "human_f1_mastication_curve.yaml"));
  EXPECT_EQ(curve.at("motion").at("mode"), "kinematic");
  EXPECT_EQ(curve.at("motion").at("curve").at("cycles"), 3);
  const nlohmann::json recorded = toJson(loadScenario(dir + "human_f1_recorded_motion.yaml"));
  EXPECT_GE(recorded.at("motion").at("recorded").at("landmarks_mm").size(), 3u);
  const nlohmann::json plate = toJson(loadScenario(dir + "human_f1_bite_plate.yaml"));
  EXPECT_GT(plate.at("bite_plate").at("thickness_mm").get<double>(), 0.0);
  for (const nlohmann::json* j : {&bite, &curve, &recorded, &plate}) {
    std::vector<std::string> unitless;
    collectUnitless(*j, "", "", unitless);
    EXPECT_TRUE(unitless.empty()) << j->at("name") << ": numbers without a unit in their key: "
                                  << ::testing::PrintToString(unitless);
  }
}

TEST(ScenarioJson, ValuesAreResolvedAndInSI) {
  TempDir dir;
  const nlohmann::json j = toJson(fullScenario(dir, "time: {duration_s: 0.4, dt_s: 5e-5}\n"));
  EXPECT_EQ(j["name"], "full");
  EXPECT_EQ(j["contact"]["pairs"].size(), 2u);
  EXPECT_EQ(j["contact"]["pairs"][1]["name"], "LJ");
  EXPECT_DOUBLE_EQ(j["contact"]["pairs"][1]["damping_s"].get<double>(), 1e-3);
  EXPECT_DOUBLE_EQ(j["contact"]["pairs"][1]["friction"]["mu"].get<double>(),
                   0.2);  // inherited default
  EXPECT_DOUBLE_EQ(j["contact"]["skin_mm"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["regions"]["LJ"]["offset_upper_mm"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(j["lower_jaw"]["mass_kg"].get<double>(), 0.2);
  EXPECT_EQ(j["loads"][0]["Fx"]["start"]["t_dimless"], 0.5);
  EXPECT_EQ(j["loads"][0]["Fz"]["t_s"].size(), 2u);
  EXPECT_EQ(j["phases"][0]["end"]["t_dimless"], 0.5);
  EXPECT_NEAR(j["edits"][0]["move"]["rotate_deg"].get<double>(), 1.0, 1e-12);
  // Every kind of edit is part of the effective scenario, with its defaults resolved.
  ASSERT_EQ(j["edits"].size(), 4u);
  EXPECT_EQ(j["edits"][1]["remove"]["region"], "T47");
  EXPECT_EQ(j["edits"][2]["add_part"]["region"], "T46");
  EXPECT_DOUBLE_EQ(j["edits"][2]["add_part"]["unit_m"].get<double>(), 1e-3);
  EXPECT_NEAR(j["edits"][3]["crown"]["height_offset_mm"].get<double>(), -0.2, 1e-12);
  EXPECT_EQ(j["edits"][3]["crown"]["height_from"], "touch");
  EXPECT_EQ(j["edits"][3]["crown"]["shape"], "mirror");
  EXPECT_NEAR(j["edits"][3]["crown"]["fossa_depth_mm"].get<double>(), 1.5, 1e-12);
}

TEST(ScenarioJson, GivenInertiaIsPartOfTheEffectiveScenario) {
  // mass_from: given takes mass, centre of mass and inertia from the scenario: all three are
  // settings of the run, and the summary is "the effective scenario with every default resolved".
  TempDir dir;
  const nlohmann::json j = toJson(fullScenario(dir, "time: {duration_s: 0.4}\n"));
  ASSERT_EQ(j["lower_jaw"]["mass_from"], "given");
  EXPECT_TRUE(j["lower_jaw"].contains("centre_of_mass_mm"));
  bool has_inertia = false;
  for (const auto& [key, value] : j["lower_jaw"].items())
    has_inertia |= key.rfind("inertia", 0) == 0;
  EXPECT_TRUE(has_inertia) << j["lower_jaw"].dump();
}

// A generated jaw's scenario: the shipped one, with inline recipe overrides.
Scenario generatedScenario(const TempDir& dir, const std::string& base,
                           const std::string& generator, const std::string& recipe,
                           const std::string& overrides) {
  const std::string src = QUERN_SOURCE_DIR;
  return loadScenario(dir.write(
      generator + ".yaml", "base: " + src + "/scenarios/" + base +
                               "\ngeometry:\n  generator: " + generator + "\n  recipe: " + src +
                               "/assets/" + recipe + "\n  recipe_overrides: " + overrides + "\n"));
}

TEST(ScenarioJson, GeneratedGeometryCarriesTheResolvedRecipe) {
  generators::registerProjectGenerators();
  TempDir dir;
  const nlohmann::json goat = toJson(generatedScenario(dir, "goat_grinding.yaml", "goat_jaw",
                                                       "goat/goat_jaw.yaml", "{edge_mm: 0.8}"));
  const nlohmann::json& g = goat["geometry"];
  EXPECT_EQ(g["generator"], "goat_jaw");
  EXPECT_EQ(g["recipe_overrides"], nlohmann::json({{"edge_mm", 0.8}}));
  ASSERT_TRUE(g.contains("recipe_resolved")) << g.dump();
  EXPECT_NEAR(g["recipe_resolved"]["edge_mm"].get<double>(), 0.8, 1e-12);       // the override
  EXPECT_NEAR(g["recipe_resolved"]["joint_gap_mm"].get<double>(), 1.4, 1e-12);  // the file's
  EXPECT_NEAR(g["recipe_resolved"]["row_divergence_deg"].get<double>(), 4.0, 1e-12);

  const nlohmann::json human = toJson(generatedScenario(
      dir, "human_grinding.yaml", "human_jaw", "human/human_jaw.yaml", "{teeth_per_jaw: 14}"));
  const nlohmann::json& h = human["geometry"]["recipe_resolved"];
  EXPECT_EQ(h["teeth_per_jaw"], 14);
  EXPECT_NEAR(h["edge_mm"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(h["eminence_slope_deg"].get<double>(), 30.0, 1e-12);

  for (const nlohmann::json* j : {&goat, &human}) {
    std::vector<std::string> unitless;
    collectUnitless(*j, "", "", unitless);
    EXPECT_TRUE(unitless.empty()) << "numbers without a unit in their key: "
                                  << ::testing::PrintToString(unitless);
  }
}

TEST(ScenarioJson, BadRecipeOverrideIsTheGeneratorsError) {
  generators::registerProjectGenerators();
  TempDir dir;
  const Scenario s = generatedScenario(dir, "goat_grinding.yaml", "goat_jaw", "goat/goat_jaw.yaml",
                                       "{edge_mm: 0.8, edge_mn: 1}");
  const InputError e = quern::testing::expectInputError([&] { toJson(s); });
  EXPECT_EQ(e.key(), "geometry.recipe_overrides.edge_mn");
}

}  // namespace
}  // namespace quern::io
