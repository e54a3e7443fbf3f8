// The effective scenario (every default resolved) as JSON, with units in the keys.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/units.h"
#include "engine/io/scenario.h"

namespace quern::io {

// A vector as [x, y, z]; a length in metres as [x, y, z] in mm (keys say `_mm`).
inline nlohmann::json jsonVec(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
inline nlohmann::json jsonMm(const Vec3& v_m) {
  return jsonVec(v_m * units::kMmPerM);
}

// A generator's recipe resolved for `settings` (its file with the inline overrides applied), every
// parameter under its key with its unit. Generators live outside the engine
// (tools/generators/registry.cpp) and register this beside their generate function.
using RecipeJsonFunction = std::function<nlohmann::json(const GeneratorSettings&)>;
void registerRecipeJson(const std::string& generator, RecipeJsonFunction resolve);

// A load or excitation law as the scenario writes it: its values' keys carry `unit` (a load's
// "_N"; an excitation, a fraction, none) and a table's values stand under `table_values` (as
// readLoadLaw reads them: a load's F_N, an excitation's u).
nlohmann::json loadLawJson(const LawSettings& law, const std::string& unit = "_N",
                           const std::string& table_values = "F_N");

// The muscles, groups, excitations and bolus (scenario_json_muscles.cpp), when the scenario has
// them, added to `out`.
void addMuscleJson(const Scenario& scenario, nlohmann::json& out);

// The motion and the bite plate (scenario_json_motion.cpp), when the scenario has them, added to
// `out`.
void addMotionJson(const Scenario& scenario, nlohmann::json& out);
void addBitePlateJson(const Scenario& scenario, nlohmann::json& out);

// geometry.recipe_resolved holds the registered generator's resolved recipe (an error in the
// recipe or its overrides is the InputError the generator would throw).
nlohmann::json toJson(const Scenario& scenario);

}  // namespace quern::io
