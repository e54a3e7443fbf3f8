#include "tools/generators/registry.h"

#include "engine/io/model_builder.h"
#include "tools/generators/goat_jaw.h"
#include "tools/generators/goat_jaw_recipe.h"
#include "tools/generators/human_jaw.h"
#include "tools/generators/human_jaw_recipe.h"

namespace quern::generators {

void registerProjectGenerators() {
  io::registerGenerator("goat_jaw", [](const io::GeneratorSettings& g) {
    GoatJawRecipe recipe = readGoatJawRecipe(g.recipe_path);
    if (g.overrides) {
      io::YamlMap overrides(g.overrides, g.overrides_file, "geometry.recipe_overrides");
      applyGoatJawRecipe(overrides, recipe);
      overrides.rejectUnknown();
    }
    return generateGoatJaw(recipe);
  });
  io::registerGenerator("human_jaw", [](const io::GeneratorSettings& g) {
    HumanJawRecipe recipe = readHumanJawRecipe(g.recipe_path);
    if (g.overrides) {
      io::YamlMap overrides(g.overrides, g.overrides_file, "geometry.recipe_overrides");
      applyHumanJawRecipe(overrides, recipe);
      overrides.rejectUnknown();
    }
    return generateHumanJaw(recipe);
  });
}

}  // namespace quern::generators
