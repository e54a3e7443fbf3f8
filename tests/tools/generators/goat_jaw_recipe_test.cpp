// The goat jaw's recipe file: the asset's values are the documented defaults, mistakes name the
// key and the line, inline overrides, and the resolved recipe in summary.json.
#include "tools/generators/goat_jaw_recipe.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/core/tolerances.h"
#include "engine/core/units.h"
#include "tests/support/expect_error.h"
#include "tests/support/recipe_json.h"
#include "tests/support/temp_dir.h"

namespace quern::generators {
namespace {

using quern::testing::expectInputError;
using quern::testing::expectJsonMatchesRecipeFile;
using quern::testing::kRecipeRoundTrip;
using units::kMillimetre;

const std::string kAsset = std::string(QUERN_SOURCE_DIR) + "/assets/goat/goat_jaw.yaml";

// A recipe file in this test's own folder (removed when the test ends).
std::string writeTemp(const std::string& name, const std::string& text) {
  static quern::testing::TempDir dir;
  return dir.write(name + ".yaml", text);
}

TEST(GoatJawRecipe, AssetLoadsAndMatchesTheDocumentedDefaults) {
  const GoatJawRecipe a = readGoatJawRecipe(kAsset);
  const GoatJawRecipe d;
  // The header says the defaults are the asset's values (up to the mm -> m round-off).
  const double tol = tol::kLength_m;
  EXPECT_NEAR(a.edge_m, 0.5 * kMillimetre, tol);
  EXPECT_NEAR(a.joint_gap_m, 1.4 * kMillimetre, tol);
#define QUERN_SAME(field) EXPECT_NEAR(a.field, d.field, tol) << #field
  QUERN_SAME(edge_m);
  QUERN_SAME(back_edge_factor);
  QUERN_SAME(bicondylar_width_m);
  QUERN_SAME(row_distal_x_m);
  QUERN_SAME(row_divergence_rad);
  QUERN_SAME(m3_third_lobe_fraction);
  QUERN_SAME(lower_row_z_m);
  QUERN_SAME(upper_row_z_m);
  QUERN_SAME(lower_tooth_width_m);
  QUERN_SAME(upper_tooth_width_m);
  QUERN_SAME(occlusal_sphere_radius_m);
  QUERN_SAME(occlusal_sphere_x_m);
  QUERN_SAME(occlusal_depth_m);
  QUERN_SAME(enamel_ridge_height_m);
  QUERN_SAME(enamel_ridge_width_m);
  QUERN_SAME(crescent_inset_m);
  QUERN_SAME(interdental_groove_depth_m);
  QUERN_SAME(interdental_groove_width_m);
  QUERN_SAME(crown_margin_width_m);
  QUERN_SAME(crown_margin_drop_m);
  QUERN_SAME(arch_block_depth_m);
  QUERN_SAME(joint_sphere_radius_m);
  QUERN_SAME(joint_sphere_x_m);
  QUERN_SAME(condyle_length_m);
  QUERN_SAME(condyle_width_m);
  QUERN_SAME(glenoid_length_m);
  QUERN_SAME(glenoid_width_m);
  QUERN_SAME(glenoid_offset_x_m);
  QUERN_SAME(joint_block_depth_m);
  QUERN_SAME(joint_gap_m);
  for (std::size_t k = 0; k < 6; ++k) {
    QUERN_SAME(lower_tooth_lengths_m[k]);
    QUERN_SAME(upper_tooth_lengths_m[k]);
  }
#undef QUERN_SAME
}

TEST(GoatJawRecipe, UnknownKeyNamesKeyAndLine) {
  const std::string path =
      writeTemp("typo", "edge_mm: 0.5\njoint_gap_mm: 1.4\nrow_lenght_mm: 75\n");
  const InputError e = expectInputError([&] { readGoatJawRecipe(path); });
  EXPECT_EQ(e.key(), "row_lenght_mm");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
}

TEST(GoatJawRecipe, QuantityWithoutUnitAndBadToothListAreErrors) {
  EXPECT_THROW(readGoatJawRecipe(writeTemp("nounit", "edge: 0.5\n")), InputError);
  const InputError five = expectInputError([] {
    readGoatJawRecipe(
        writeTemp("teeth", "edge_mm: 0.5\nlower_tooth_lengths_mm: [8, 9, 10, 13, 15]\n"));
  });
  EXPECT_EQ(five.key(), "lower_tooth_lengths_mm");
  EXPECT_EQ(five.line(), 2);
  // Rows that do not overlap cannot occlude.
  EXPECT_THROW(readGoatJawRecipe(writeTemp("rows", "upper_row_z_mm: 40\n")), InputError);
  EXPECT_THROW(readGoatJawRecipe("/nonexistent/goat_jaw.yaml"), InputError);
}

TEST(GoatJawRecipe, InlineOverridesLeaveOtherKeysToTheCaller) {
  const YAML::Node node = YAML::Load("generator: goat_jaw\njoint_gap_um: 1500\nedge_m: 0.001\n");
  io::YamlMap map(node, "scenario.yaml");
  GoatJawRecipe r = readGoatJawRecipe(kAsset);
  const GoatJawRecipe before = r;
  applyGoatJawRecipe(map, r);
  EXPECT_NEAR(r.joint_gap_m, 1.5 * kMillimetre, tol::kLength_m);
  EXPECT_NEAR(r.edge_m, 1.0 * kMillimetre, tol::kLength_m);
  EXPECT_EQ(r.occlusal_sphere_radius_m, before.occlusal_sphere_radius_m);
  // `generator` belongs to the scenario: the caller's rejectUnknown names it.
  const InputError e = expectInputError([&] { map.rejectUnknown(); });
  EXPECT_EQ(e.key(), "generator");
  EXPECT_EQ(e.line(), 1);
}

TEST(GoatJawRecipe, JsonGivesEveryParameterWithTheFilesUnitsAndValues) {
  // The asset gives every parameter: summary.json's resolved recipe shows each, no more.
  expectJsonMatchesRecipeFile(goatJawRecipeJson(readGoatJawRecipe(kAsset)), kAsset);
}

TEST(GoatJawRecipe, JsonShowsOverridesOverTheFilesValues) {
  io::YamlMap map(YAML::Load("edge_mm: 0.8\njoint_gap_um: 1500\n"), "scenario.yaml");
  GoatJawRecipe r = readGoatJawRecipe(kAsset);
  applyGoatJawRecipe(map, r);
  const nlohmann::json j = goatJawRecipeJson(r);
  EXPECT_NEAR(j["edge_mm"].get<double>(), 0.8, kRecipeRoundTrip);
  // Given in um, shown in the file's unit: one key per parameter.
  EXPECT_NEAR(j["joint_gap_mm"].get<double>(), 1.5, kRecipeRoundTrip);
  EXPECT_FALSE(j.contains("joint_gap_um"));
  // The rest as the file gives it.
  EXPECT_NEAR(j["occlusal_sphere_radius_mm"].get<double>(), 80.0, kRecipeRoundTrip);
  EXPECT_NEAR(j["row_divergence_deg"].get<double>(), 4.0, kRecipeRoundTrip);
  EXPECT_EQ(j["lower_tooth_lengths_mm"].size(), 6u);
}

}  // namespace
}  // namespace quern::generators
