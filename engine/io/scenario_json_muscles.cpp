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

// An excitation is a fraction (unit: 1): the load law's keys without their force unit, a table's
// values under `u` as the scenario writes them.
nlohmann::json excitationLawJson(const LawSettings& law) {
  const nlohmann::json in = loadLawJson(law);
  nlohmann::json out;
  for (const auto& [key, value] : in.items()) {
    const bool newtons = key.size() > 2 && key.compare(key.size() - 2, 2, "_N") == 0;
    out[key == "F_N" ? "u" : newtons ? key.substr(0, key.size() - 2) : key] = value;
  }
  return out;
}

}  // namespace

void addMuscleJson(const Scenario& s, nlohmann::json& out) {
  if (s.muscles.present) out["muscles"] = musclesJson(s.muscles);
  for (const MuscleGroupSettings& g : s.groups) out["groups"][g.name] = g.members;
  for (const ExcitationSettings& e : s.excitations) {
    nlohmann::json ej = e.table_path.empty() ? excitationLawJson(e.law) : nlohmann::json::object();
    if (e.table_path.empty())
      ej["muscles"] = e.target;
    else
      ej["table"] = e.table_path;
    out["excitation"].push_back(std::move(ej));
  }
  if (s.bolus.present) out["bolus"] = bolusJson(s.bolus);
}

}  // namespace quern::io
