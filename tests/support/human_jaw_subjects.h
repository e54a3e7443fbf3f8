// The human jaw's recipe asset and the seed's Table 5 subjects as recipes (the overrides the
// asset's comments document), shared by the generator's and the recipe's tests.
#pragma once

#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

#include "engine/io/yaml_fields.h"
#include "tools/generators/human_jaw_recipe.h"

namespace quern::testing {

inline const std::string kHumanJawAsset =
    std::string(QUERN_SOURCE_DIR) + "/assets/human/human_jaw.yaml";

// The seed's Table 5 (length, width, height in mm); subject 0 is the original model.
struct Table5Subject {
  int number;
  double length_mm, width_mm, height_mm;
};
inline constexpr Table5Subject kTable5[] = {
    {0, 87, 117, 71}, {1, 60, 106, 69}, {2, 86, 122, 83}, {3, 62, 113, 96}, {4, 77, 109, 93}};

// The subject overrides documented in the asset's comments ("subject N (..): {...}"), applied
// as a scenario's recipe_overrides would be.
inline generators::HumanJawRecipe subjectRecipe(int number) {
  generators::HumanJawRecipe r = generators::readHumanJawRecipe(kHumanJawAsset);
  if (number == 0) return r;
  std::ifstream in(kHumanJawAsset);
  const std::regex line("#\\s*subject\\s+(\\d)\\s.*?(\\{.*\\})\\s*$");
  std::string text;
  while (std::getline(in, text)) {
    std::smatch m;
    if (!std::regex_search(text, m, line) || std::stoi(m[1]) != number) continue;
    io::YamlMap overrides(YAML::Load(m[2].str()), kHumanJawAsset, "subject");
    generators::applyHumanJawRecipe(overrides, r);
    overrides.rejectUnknown();
    return r;
  }
  throw std::runtime_error("the asset documents no overrides for subject " +
                           std::to_string(number));
}

}  // namespace quern::testing
