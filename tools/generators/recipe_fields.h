// Reading a generator's recipe (assets/<animal>/<generator>.yaml): the file, its quantities, and
// per-tooth lists, shared by the goat and human jaw recipes.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/units.h"
#include "engine/io/yaml_fields.h"

namespace quern::generators {

inline void readLength(io::YamlMap& map, const std::string& name, double& field, io::Range range) {
  field = map.quantity(name, io::Dimension::kLength, field, range);
}

inline void readAngle(io::YamlMap& map, const std::string& name, double& field, io::Range range) {
  field = map.quantity(name, io::Dimension::kAngle, field, range);
}

// One length per tooth under name_<unit>: `expected` describes the list for a wrong count;
// `valid` checks each value, `invalid` says what it must be.
template <std::size_t N, class Valid>
void readToothLengths(io::YamlMap& map, const std::string& name, std::array<double, N>& teeth,
                      const std::string& expected, Valid valid, const std::string& invalid) {
  const auto list = map.quantityList(name, io::Dimension::kLength);
  if (!list) return;
  const std::string key = map.givenKey(name, io::Dimension::kLength);
  if (list->size() != N)
    throw map.error(key, "expected " + expected + ", got " + std::to_string(list->size()));
  for (std::size_t i = 0; i < N; ++i) {
    if (!valid((*list)[i])) throw map.error(key, invalid);
    teeth[i] = (*list)[i];
  }
}

// Writing a resolved recipe as JSON (summary.json, `quern info`) with the recipe file's units in
// the keys: lengths in mm, angles in degrees, so each key reads back as the recipe's own key.
inline void writeLength(nlohmann::json& j, const std::string& name, double value_m) {
  j[name + "_mm"] = value_m / units::kMillimetre;
}

inline void writeAngle(nlohmann::json& j, const std::string& name, double value_rad) {
  j[name + "_deg"] = value_rad / units::kDegree;
}

template <std::size_t N>
void writeToothLengths(nlohmann::json& j, const std::string& name,
                       const std::array<double, N>& teeth_m) {
  nlohmann::json list = nlohmann::json::array();
  for (double t : teeth_m) list.push_back(t / units::kMillimetre);
  j[name + "_mm"] = list;
}

// The recipe file read over the defaults by `apply`, every key checked.
template <class Recipe>
Recipe readRecipe(const std::string& path, const std::string& what,
                  void (*apply)(io::YamlMap&, Recipe&)) {
  io::YamlMap map(io::loadYamlFile(path, what), path);
  Recipe recipe;
  apply(map, recipe);
  map.rejectUnknown();
  return recipe;
}

}  // namespace quern::generators
