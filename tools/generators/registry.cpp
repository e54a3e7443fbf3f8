#include "tools/generators/registry.h"

#include "engine/io/model_builder.h"
#include "engine/io/scenario_json.h"
#include "tools/generators/goat_jaw.h"
#include "tools/generators/goat_jaw_recipe.h"
#include "tools/generators/human_jaw.h"
#include "tools/generators/human_jaw_recipe.h"

namespace quern::generators {

namespace {

// A generator read from its recipe file, with a scenario's inline overrides applied over it; the
// effective scenario's JSON shows the same resolved recipe the generator builds from.
template <class Recipe, class Generated>
void registerRecipeGenerator(const std::string& name, Recipe (*read)(const std::string&),
                             void (*apply)(io::YamlMap&, Recipe&),
                             Generated (*generate)(const Recipe&),
                             nlohmann::json (*json)(const Recipe&)) {
  auto resolve = [read, apply](const io::GeneratorSettings& g) {
    Recipe recipe = read(g.recipe_path);
    if (g.overrides) {
      io::YamlMap overrides(g.overrides, g.overrides_file, "geometry.recipe_overrides");
      apply(overrides, recipe);
      overrides.rejectUnknown();
    }
    return recipe;
  };
  io::registerGenerator(name, [resolve, generate](const io::GeneratorSettings& g) {
    return PartSet(generate(resolve(g)));
  });
  io::registerRecipeJson(
      name, [resolve, json](const io::GeneratorSettings& g) { return json(resolve(g)); });
}

}  // namespace

void registerProjectGenerators() {
  registerRecipeGenerator<GoatJawRecipe, GeneratedJaw>(
      "goat_jaw", readGoatJawRecipe, applyGoatJawRecipe, generateGoatJaw, goatJawRecipeJson);
  registerRecipeGenerator<HumanJawRecipe, PartSet>(
      "human_jaw", readHumanJawRecipe, applyHumanJawRecipe, generateHumanJaw, humanJawRecipeJson);
}

}  // namespace quern::generators
