#include "tools/generators/registry.h"

#include "engine/io/model_builder.h"
#include "tools/generators/goat_jaw.h"
#include "tools/generators/goat_jaw_recipe.h"
#include "tools/generators/human_jaw.h"
#include "tools/generators/human_jaw_recipe.h"

namespace quern::generators {

namespace {

// A generator read from its recipe file, with a scenario's inline overrides applied over it.
template <class Recipe, class Generated>
void registerRecipeGenerator(const std::string& name, Recipe (*read)(const std::string&),
                             void (*apply)(io::YamlMap&, Recipe&),
                             Generated (*generate)(const Recipe&)) {
  io::registerGenerator(name, [read, apply, generate](const io::GeneratorSettings& g) {
    Recipe recipe = read(g.recipe_path);
    if (g.overrides) {
      io::YamlMap overrides(g.overrides, g.overrides_file, "geometry.recipe_overrides");
      apply(overrides, recipe);
      overrides.rejectUnknown();
    }
    return PartSet(generate(recipe));
  });
}

}  // namespace

void registerProjectGenerators() {
  registerRecipeGenerator<GoatJawRecipe, GeneratedJaw>("goat_jaw", readGoatJawRecipe,
                                                       applyGoatJawRecipe, generateGoatJaw);
  registerRecipeGenerator<HumanJawRecipe, PartSet>("human_jaw", readHumanJawRecipe,
                                                   applyHumanJawRecipe, generateHumanJaw);
}

}  // namespace quern::generators
