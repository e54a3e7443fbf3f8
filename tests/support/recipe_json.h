// Checks a generator's resolved-recipe JSON (summary.json, quern info) against a recipe file.
#pragma once

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace quern::testing {

// Only the round trip mm -> m -> mm (deg -> rad -> deg) separates a recipe file's value from the
// resolved recipe's: two roundings of ~1e-16 relative on values up to a few hundred, far below
// 1e-12.
constexpr double kRecipeRoundTrip = 1e-12;

// The resolved recipe's JSON against a recipe file that gives every parameter: the same keys,
// and each value the file's (numbers and lists of numbers).
inline void expectJsonMatchesRecipeFile(const nlohmann::json& j, const std::string& path) {
  const YAML::Node file = YAML::LoadFile(path);
  EXPECT_EQ(j.size(), file.size()) << j.dump();
  for (const auto& kv : file) {
    const std::string key = kv.first.as<std::string>();
    ASSERT_TRUE(j.contains(key)) << key << " missing from " << j.dump();
    std::vector<double> given, shown;
    if (kv.second.IsSequence()) {
      given = kv.second.as<std::vector<double>>();
      shown = j[key].get<std::vector<double>>();
    } else {
      given = {kv.second.as<double>()};
      shown = {j[key].get<double>()};
    }
    ASSERT_EQ(shown.size(), given.size()) << key;
    for (std::size_t i = 0; i < given.size(); ++i)
      EXPECT_NEAR(shown[i], given[i], kRecipeRoundTrip * std::max(1.0, std::abs(given[i]))) << key;
  }
}

}  // namespace quern::testing
