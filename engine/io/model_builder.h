// Compiles a Scenario into a Model: gathers the parts (generated or read from mesh files), checks
// them, applies the scenario's edits, computes the lower jaw's mass properties and body frame,
// assembles one contact surface per jaw and region, places the auxiliary nodes, springs and
// loads, and chooses the time step.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/analysis/initial_penetration.h"
#include "engine/dynamics/stable_time_step.h"
#include "engine/geometry/mass_properties.h"
#include "engine/geometry/part.h"
#include "engine/io/scenario.h"
#include "engine/model/model.h"

namespace quern::io {

// A geometry generator known by name to scenarios (`geometry: {generator: goat_jaw, ...}`).
using GeneratorFunction = std::function<PartSet(const GeneratorSettings&)>;
void registerGenerator(const std::string& name, GeneratorFunction generator);
bool hasGenerator(const std::string& name);
// Runs a registered generator; an unknown name is an InputError naming `file` and
// geometry.generator.
PartSet runGenerator(const GeneratorSettings& settings, const std::string& file);

struct BuiltModel {
  Model model;
  PartSet parts;                           // world frame at the start, after edits
  MassProperties lower_mass;               // world frame
  StableStep initial_stable_step;          // from every node within the skin at the start
  PenetrationReport penetration_at_rest;   // as the geometry came
  double opened_m = 0;                     // the opening applied along the clench axis
  PenetrationReport penetration_at_start;  // after it
  std::vector<std::pair<std::string, double>> seated;  // seated regions and the layer they got
  std::vector<std::string> warnings;
  // The muscles: what was done with each that could not be attached as written (quern info).
  std::vector<std::string> muscle_notes;
  // The start pose before a bite plate's opening (the jaw's pose at start without a plate): the
  // muscles' rest lengths belong to it, so the opening stretches them (model_bite_plate.h).
  Iso3 X_WL_closed = Iso3::Identity();
  BitePlatePlacement bite_plate;  // with scenario.bite_plate
};

BuiltModel buildModel(const Scenario& scenario);

}  // namespace quern::io
