// What a scenario says about its muscles and a food bolus (the `muscles` and `bolus` keys; groups
// and excitations are in scenario.h, read by scenario_muscles.cpp and scenario_bolus.cpp;
// docs/scenarios.md). The model builder compiles them (model_muscles.cpp, model_bolus.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/dynamics/activation.h"
#include "engine/dynamics/muscle_law.h"
#include "engine/dynamics/muscle_tag.h"
#include "engine/io/muscle_table.h"
#include "engine/model/contact_law.h"

namespace quern::io {

struct MusclesSettings {
  bool present = false;
  std::string table_path;                   // a table such as muscles_mm.csv (resolved), or none
  std::vector<MuscleTableRow> inline_rows;  // muscles written in the scenario (world frame)
  BodyRoles bodies = defaultBodyRoles();    // cranium, maxilla fixed; jaw the mandible; rest absent
  std::vector<std::string> only;            // muscle or group expressions kept (empty: all)
  MuscleLaw::Kind law = MuscleLaw::Kind::kPeck;
  // Given law: the force at full activation is the muscle's cross-section (its max_force_N over
  // 40 N/cm^2, the table's rule) times this pressure; 0 takes max_force_N itself.
  double given_pressure_Pa = 0.0;  // (unit: Pa; the bite-plate seed's 0.37 MPa)
  ActivationSettings activation;
  std::optional<BodySide> working_side;
  // The table's points move with a generated jaw's scaling (PartSet::template_to_W): F1's table on
  // a scaled subject of the generated human jaw, as the human FE seed scaled its whole model.
  bool follow_geometry_scaling = false;
  std::string file;  // where it was written, for messages
  int line = -1;
};

struct MuscleGroupSettings {
  std::string name;
  std::vector<std::string> members;  // expressions (muscle_groups.h)
};

struct BolusSettings {
  bool present = false;
  int upper_tooth = 16, lower_tooth = 46;  // FDI numbers (the seed's)
  ElasticFoundationSettings layer;         // E, nu, thickness, crushing
  double friction_mu = 0.0;                // (unit: 1)
  std::string file;
  int line = -1;
};

}  // namespace quern::io
