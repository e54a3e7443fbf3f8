#include <cmath>
#include <string>

#include "engine/core/units.h"
#include "engine/io/scenario_json.h"

namespace quern::io {

using namespace units;

namespace {

// An angle (rad) in degrees, a length (m) in mm: the keys say which.
double deg(double rad) {
  return rad / kDegree;
}
double mm(double m) {
  return m * kMmPerM;
}

// As the scenario writes a DOF ({rest_deg, min_deg, max_deg, comfort_deg}); an open limit is null.
nlohmann::json dofJson(const DofLimits& l, double (*unit)(double), const std::string& u) {
  auto value = [unit](double v) {
    return std::isfinite(v) ? nlohmann::json(unit(v)) : nlohmann::json(nullptr);
  };
  return {{"rest_" + u, value(l.rest)},
          {"min_" + u, value(l.min)},
          {"max_" + u, value(l.max)},
          {"comfort_" + u, {value(l.comfort_min), value(l.comfort_max)}}};
}

nlohmann::json jointJson(const MotionSettings& ms) {
  nlohmann::json j = {{"condylar_inclination_deg", deg(ms.joint.condylar_inclination_rad)},
                      {"dofs",
                       {{"Rx", dofJson(ms.joint.rx, deg, "deg")},
                        {"Ry", dofJson(ms.joint.ry, deg, "deg")},
                        {"Tz", dofJson(ms.joint.tz, mm, "mm")}}}};
  if (ms.condyle_left_W && ms.condyle_right_W)
    j["condyles_mm"] = {{"left", jsonMm(*ms.condyle_left_W)},
                        {"right", jsonMm(*ms.condyle_right_W)}};
  return j;
}

nlohmann::json curveJson(const MotionSettings& ms) {
  const MasticationCurveSettings& c = *ms.curve;
  nlohmann::json j = {{"cx_deg", deg(c.cx_rad)},
                      {"cy_deg", deg(c.cy_rad)},
                      {"cz_mm", mm(c.cz_m)},
                      {"cy2_deg", deg(c.cy2_rad)},
                      {"cy4_deg", deg(c.cy4_rad)},
                      {"scale", c.scale},
                      {"height", c.height},
                      {"width", c.width},
                      {"cycle_time_s", c.cycle_time_s},
                      {"cycles", c.cycles},
                      {"chewing_side", ms.chewing_side == ChewingSide::kLeft ? "left" : "right"},
                      {"end_points",
                       {{"steps_per_cycle", ms.end_point_settings.steps_per_cycle},
                        {"skin_mm", mm(ms.end_point_settings.skin_m)},
                        {"adapt_limits", ms.end_points}}}};
  if (ms.stroke) j["stroke"] = strokeTypeName(*ms.stroke);
  return j;
}

nlohmann::json recordedJson(const RecordedMotionInput& r) {
  nlohmann::json j = {{"file", r.file},
                      {"max_residual_mm", mm(r.fit.max_residual_m)},
                      {"max_rotation_deg", deg(r.fit.max_rotation_rad)}};
  for (const MotionLandmark& l : r.landmarks) j["landmarks_mm"][l.name] = jsonMm(l.p_W);
  const Eigen::Matrix3d& R = r.fork.X_WF.linear();
  j["registration"] = {{"fork_origin_mm", jsonMm(r.fork.X_WF.translation())},
                       {"fork_x", jsonVec(R.col(0))},
                       {"fork_y", jsonVec(R.col(1))},
                       {"superior_mm", mm(r.fork.superior_m)},
                       {"posterior_mm", mm(r.fork.posterior_m)}};
  return j;
}

}  // namespace

void addMotionJson(const Scenario& s, nlohmann::json& out) {
  if (!s.motion) return;
  const MotionSettings& ms = *s.motion;
  nlohmann::json& j = out["motion"];
  j["mode"] = MotionSettings::kModeNames[static_cast<int>(ms.mode)];
  j["joint"] = jointJson(ms);
  if (ms.curve) j["curve"] = curveJson(ms);
  if (ms.recorded) j["recorded"] = recordedJson(*ms.recorded);
  if (ms.poses) j["poses"] = {{"file", ms.poses->file}};
  if (ms.mode == MotionSettings::Mode::kGuided)
    j["guide"] = {{"stiffness_N_per_m", jsonVec(ms.guide.stiffness_N_per_m)},
                  {"damping_N_s_per_m", jsonVec(ms.guide.damping_N_s_per_m)},
                  {"rotational_stiffness_N_m_per_rad", jsonVec(ms.guide.stiffness_N_m_per_rad)},
                  {"rotational_damping_N_m_s_per_rad", jsonVec(ms.guide.damping_N_m_s_per_rad)}};
  nlohmann::json& report = j["report"];
  report["interference_threshold_mm"] = mm(ms.interference_threshold_m);
  if (ms.incisor_point_W) report["incisor_point_mm"] = jsonMm(*ms.incisor_point_W);
  if (ms.molar_point_W) report["molar_point_mm"] = jsonMm(*ms.molar_point_W);
}

void addBitePlateJson(const Scenario& s, nlohmann::json& out) {
  const BitePlateSettings& b = s.bite_plate;
  if (!b.present) return;
  out["bite_plate"] = {
      {"thickness_mm", mm(b.thickness_m)},
      {"orientation",
       b.orientation == BitePlateSettings::Orientation::kVertical ? "vertical" : "incisor_axis"},
      {"teeth", b.teeth},
      {"left_condyle_mm", jsonMm(b.p_left_condyle_W)},
      {"right_condyle_mm", jsonMm(b.p_right_condyle_W)},
      {"incisor_point_mm", jsonMm(b.p_incisor_W)},
      {"margin_mm", mm(b.margin_m)}};
}

}  // namespace quern::io
