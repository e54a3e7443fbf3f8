#include <cmath>

#include "engine/core/units.h"
#include "engine/io/scenario_json.h"

namespace quern::io {

using namespace units;

namespace {

const char* bodyRoleName(BodyRole r) {
  return r == BodyRole::kFixed ? "fixed" : r == BodyRole::kMandible ? "mandible" : "drop";
}

nlohmann::json inlineMuscleJson(const MuscleTableRow& m) {
  return {{"name", m.tag.name},
          {"side", bodySideName(m.tag.side)},
          {"role", muscleRoleName(m.tag.role)},
          {"origin_body", m.origin_body},
          {"insertion_body", m.insertion_body},
          {"origin_mm", jsonMm(m.p_origin_m)},
          {"insertion_mm", jsonMm(m.p_insertion_m)},
          {"max_force_N", m.max_force_N},
          {"optimal_length_mm", m.optimal_length_m * kMmPerM},
          {"max_length_mm", m.max_length_m * kMmPerM},
          {"tendon_ratio", m.tendon_ratio}};
}

nlohmann::json musclesJson(const MusclesSettings& ms) {
  nlohmann::json j = {
      {"law", muscleLawName(ms.law)},
      {"given_pressure_MPa", ms.given_pressure_Pa * kMPaPerPa},
      {"activation",
       {{"activation_time_ms", ms.activation.activation_time_s / kMillisecond},
        {"deactivation_time_ms", ms.activation.deactivation_time_s / kMillisecond}}},
      {"follow_geometry_scaling", ms.follow_geometry_scaling},
      {"only", ms.only}};
  if (!ms.table_path.empty()) j["table"] = ms.table_path;
  for (const auto& [body, role] : ms.bodies) j["bodies"][body] = bodyRoleName(role);
  if (ms.working_side) j["working_side"] = bodySideName(*ms.working_side);
  for (const MuscleTableRow& m : ms.inline_rows) j["list"].push_back(inlineMuscleJson(m));
  return j;
}

nlohmann::json bolusJson(const BolusSettings& b) {
  const ElasticFoundationSettings& l = b.layer;
  return {{"between", {b.upper_tooth, b.lower_tooth}},
          {"thickness_mm", l.thickness_m * kMmPerM},
          {"E_MPa", l.youngs_modulus_Pa * kMPaPerPa},
          {"nu", l.poisson_ratio},
          {"crush_strain", std::isfinite(l.crush_strain) ? nlohmann::json(l.crush_strain)
                                                         : nlohmann::json(nullptr)},
          {"softening_strain", l.softening_strain},
          {"crushed_residual", l.crushed_residual},
          {"form", l.form == ElasticFoundationSettings::Form::kLinear ? "linear" : "logarithmic"},
          {"friction_mu", b.friction_mu}};
}

}  // namespace

void addMuscleJson(const Scenario& s, nlohmann::json& out) {
  if (s.muscles.present) out["muscles"] = musclesJson(s.muscles);
  for (const MuscleGroupSettings& g : s.groups) out["groups"][g.name] = g.members;
  for (const ExcitationSettings& e : s.excitations) {
    nlohmann::json ej;
    if (e.table_path.empty()) {
      ej = loadLawJson(e.law, "", "u");  // an excitation is a fraction (unit: 1)
      ej["muscles"] = e.target;
    } else {
      ej["table"] = e.table_path;
    }
    out["excitation"].push_back(std::move(ej));
  }
  if (s.bolus.present) out["bolus"] = bolusJson(s.bolus);
}

}  // namespace quern::io
