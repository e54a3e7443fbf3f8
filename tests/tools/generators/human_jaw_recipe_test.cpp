// The human jaw's recipe file: the asset's values are the documented defaults, mistakes name the
// key and the line, inline overrides, the resolved recipe in summary.json, and the asset's
// documented overrides for the seed's Table 5 subjects.
#include "tools/generators/human_jaw_recipe.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/core/tolerances.h"
#include "engine/core/units.h"
#include "tests/support/expect_error.h"
#include "tests/support/human_jaw_subjects.h"
#include "tests/support/recipe_json.h"
#include "tests/support/temp_dir.h"

namespace quern::generators {
namespace {

using quern::testing::expectInputError;
using quern::testing::expectJsonMatchesRecipeFile;
using quern::testing::kRecipeRoundTrip;
using quern::testing::kTable5;
using quern::testing::subjectRecipe;
using Subject = quern::testing::Table5Subject;
using units::kMillimetre;
constexpr double mm = kMillimetre;

const std::string& kAsset = quern::testing::kHumanJawAsset;

// A recipe file in this test's own folder (removed when the test ends).
std::string writeTemp(const std::string& name, const std::string& text) {
  static quern::testing::TempDir dir;
  return dir.write(name + ".yaml", text);
}

TEST(HumanJawRecipe, AssetLoadsAndMatchesTheDocumentedDefaults) {
  const HumanJawRecipe a = readHumanJawRecipe(kAsset);
  const HumanJawRecipe d;
  // The header says the defaults are the asset's values (up to the mm -> m round-off).
  const double tol = tol::kLength_m;
  EXPECT_NEAR(a.edge_m, 0.5 * mm, tol);
  EXPECT_NEAR(a.joint_gap_m, 1.0 * mm, tol);
  EXPECT_EQ(a.teeth_per_jaw, d.teeth_per_jaw);
#define QUERN_SAME(field) EXPECT_NEAR(a.field, d.field, tol) << #field
  QUERN_SAME(edge_m);
  QUERN_SAME(back_edge_factor);
  QUERN_SAME(length_m);
  QUERN_SAME(width_m);
  QUERN_SAME(height_m);
  QUERN_SAME(menton_y_m);
  QUERN_SAME(menton_z_m);
  QUERN_SAME(arch_front_y_m);
  QUERN_SAME(arch_divergence_rad);
  QUERN_SAME(arch_corner_arc_m);
  QUERN_SAME(arch_corner_length_m);
  QUERN_SAME(upper_arch_offset_m);
  QUERN_SAME(crown_depth_m);
  QUERN_SAME(monson_radius_m);
  QUERN_SAME(monson_centre_y_m);
  QUERN_SAME(incisal_z_m);
  QUERN_SAME(cusp_height_m);
  QUERN_SAME(molar_cusp_width_m);
  QUERN_SAME(premolar_cusp_width_m);
  QUERN_SAME(crown_margin_width_m);
  QUERN_SAME(crown_margin_drop_m);
  QUERN_SAME(incisal_guidance_rad);
  QUERN_SAME(canine_guidance_rad);
  QUERN_SAME(upper_edge_inset_m);
  QUERN_SAME(lower_canine_tip_inset_m);
  QUERN_SAME(lingual_fossa_depth_m);
  QUERN_SAME(lingual_fossa_width_m);
  QUERN_SAME(edge_rounding_m);
  QUERN_SAME(anterior_clearance_m);
  QUERN_SAME(condyle_centre_x_m);
  QUERN_SAME(condyle_centre_y_m);
  QUERN_SAME(condyle_top_z_m);
  QUERN_SAME(condyle_mediolateral_m);
  QUERN_SAME(condyle_anteroposterior_m);
  QUERN_SAME(condyle_vertical_m);
  QUERN_SAME(condyle_axis_angle_rad);
  QUERN_SAME(condyle_frontal_tilt_rad);
  QUERN_SAME(joint_gap_m);
  QUERN_SAME(eminence_slope_rad);
  QUERN_SAME(eminence_height_m);
  QUERN_SAME(fossa_anteroposterior_radius_m);
  QUERN_SAME(fossa_mediolateral_radius_m);
  QUERN_SAME(eminence_crest_radius_m);
  QUERN_SAME(postglenoid_slope_rad);
  QUERN_SAME(fossa_margin_m);
  QUERN_SAME(joint_block_depth_m);
  for (std::size_t k = 0; k < 8; ++k) {
    QUERN_SAME(lower_mesiodistal_m[k]);
    QUERN_SAME(lower_buccolingual_m[k]);
    QUERN_SAME(upper_mesiodistal_m[k]);
    QUERN_SAME(upper_buccolingual_m[k]);
  }
#undef QUERN_SAME
}

TEST(HumanJawRecipe, UnknownKeyNamesKeyAndLine) {
  const std::string path =
      writeTemp("typo", "edge_mm: 0.5\njoint_gap_mm: 1.0\nmonson_raduis_mm: 100\n");
  const InputError e = expectInputError([&] { readHumanJawRecipe(path); });
  EXPECT_EQ(e.key(), "monson_raduis_mm");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
}

TEST(HumanJawRecipe, BadValuesAreErrorsNamingTheKey) {
  EXPECT_THROW(readHumanJawRecipe(writeTemp("nounit", "edge: 0.5\n")), InputError);
  auto expectKeyError = [](const std::string& name, const std::string& text, const std::string& key,
                           int line) {
    const InputError e = expectInputError([&] { readHumanJawRecipe(writeTemp(name, text)); });
    EXPECT_EQ(e.key(), key) << name;
    EXPECT_EQ(e.line(), line) << name;
  };
  expectKeyError("teeth", "edge_mm: 0.5\nlower_mesiodistal_mm: [5, 5.5, 7, 7, 7, 11, 10.5]\n",
                 "lower_mesiodistal_mm", 2);
  expectKeyError("count", "teeth_per_jaw: 15\n", "teeth_per_jaw", 1);
  expectKeyError("monson", "edge_mm: 0.5\nmonson_radius_mm: 130\n", "monson_radius_mm", 2);
  expectKeyError("slope", "eminence_slope_deg: 50\n", "eminence_slope_deg", 1);
  // A combination no jaw can have: a roof tighter than the condyle it must cover. The message
  // names the file.
  const std::string roof = writeTemp("roof", "fossa_anteroposterior_radius_mm: 4\n");
  const InputError e = expectInputError([&] { readHumanJawRecipe(roof); });
  EXPECT_EQ(e.file(), roof);
  EXPECT_NE(std::string(e.what()).find("fossa"), std::string::npos) << e.what();
  EXPECT_THROW(readHumanJawRecipe("/nonexistent/human_jaw.yaml"), InputError);
}

TEST(HumanJawRecipe, InlineOverridesLeaveOtherKeysToTheCaller) {
  const YAML::Node node =
      YAML::Load("generator: human_jaw\njoint_gap_um: 800\nteeth_per_jaw: 14\nedge_m: 0.001\n");
  io::YamlMap map(node, "scenario.yaml");
  HumanJawRecipe r = readHumanJawRecipe(kAsset);
  const HumanJawRecipe before = r;
  applyHumanJawRecipe(map, r);
  EXPECT_NEAR(r.joint_gap_m, 0.8 * mm, tol::kLength_m);
  EXPECT_NEAR(r.edge_m, 1.0 * mm, tol::kLength_m);
  EXPECT_EQ(r.teeth_per_jaw, 14);
  EXPECT_EQ(r.monson_radius_m, before.monson_radius_m);
  // `generator` belongs to the scenario: the caller's rejectUnknown names it.
  const InputError e = expectInputError([&] { map.rejectUnknown(); });
  EXPECT_EQ(e.key(), "generator");
  EXPECT_EQ(e.line(), 1);
}

TEST(HumanJawRecipe, JsonGivesEveryParameterWithTheFilesUnitsAndValues) {
  // The asset gives every parameter: summary.json's resolved recipe shows each, no more.
  expectJsonMatchesRecipeFile(humanJawRecipeJson(readHumanJawRecipe(kAsset)), kAsset);
}

TEST(HumanJawRecipe, JsonShowsOverridesOverTheFilesValues) {
  io::YamlMap map(YAML::Load("edge_mm: 0.8\njoint_gap_um: 800\nteeth_per_jaw: 14\n"),
                  "scenario.yaml");
  HumanJawRecipe r = readHumanJawRecipe(kAsset);
  applyHumanJawRecipe(map, r);
  const nlohmann::json j = humanJawRecipeJson(r);
  EXPECT_NEAR(j["edge_mm"].get<double>(), 0.8, kRecipeRoundTrip);
  // Given in um, shown in the file's unit: one key per parameter.
  EXPECT_NEAR(j["joint_gap_mm"].get<double>(), 0.8, kRecipeRoundTrip);
  EXPECT_FALSE(j.contains("joint_gap_um"));
  EXPECT_EQ(j["teeth_per_jaw"], 14);
  // The rest as the file gives it.
  EXPECT_NEAR(j["monson_radius_mm"].get<double>(), 100.0, kRecipeRoundTrip);
  EXPECT_NEAR(j["eminence_slope_deg"].get<double>(), 30.0, kRecipeRoundTrip);
  EXPECT_EQ(j["lower_mesiodistal_mm"].size(), 8u);
}

TEST(HumanJawRecipe, DocumentedSubjectOverridesAreTable5) {
  for (const Subject& s : kTable5) {
    const HumanJawRecipe r = subjectRecipe(s.number);
    EXPECT_NEAR(r.length_m, s.length_mm * mm, tol::kLength_m) << s.number;
    EXPECT_NEAR(r.width_m, s.width_mm * mm, tol::kLength_m) << s.number;
    EXPECT_NEAR(r.height_m, s.height_mm * mm, tol::kLength_m) << s.number;
  }
}

}  // namespace
}  // namespace quern::generators
