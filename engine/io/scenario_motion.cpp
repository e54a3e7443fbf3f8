// Reader of `motion` (engine/io/scenario_readers.h, engine/io/motion_settings.h). A derived case
// changes what it gives: the rest is the base's; a curve given replaces a base's recording and
// the reverse.
#include <cmath>

#include "engine/core/units.h"
#include "engine/io/scenario_readers.h"

namespace quern::io {

namespace {

// name_mm: {point: [x, y, z], ...} (any length unit in the key), in the file's order.
std::optional<std::vector<MotionLandmark>> readNamedPoints(YamlMap& r, const std::string& what) {
  for (const auto& [unit, factor] : unitsOf(Dimension::kLength)) {
    const std::string key = what + "_" + unit;
    const auto node = r.node(key);
    if (!node) continue;
    if (!node->IsMap()) throw r.error(key, "expected a map of landmark names to points [x, y, z]");
    const YamlMap l(*node, r.file(), r.path().empty() ? key : r.path() + "." + key);
    std::vector<MotionLandmark> out;
    for (const auto& kv : *node) {
      const std::string name = kv.first.as<std::string>();
      const YAML::Node& p = kv.second;
      if (!p.IsSequence() || p.size() != 3)
        throw l.error(name, "expected a list of three numbers [x, y, z]");
      try {
        out.push_back(
            {name, Vec3(p[0].as<double>(), p[1].as<double>(), p[2].as<double>()) * factor});
      } catch (const YAML::Exception&) {
        throw l.error(name, "expected a list of three numbers [x, y, z]");
      }
    }
    return out;
  }
  if (r.has("landmarks"))
    throw r.error("landmarks",
                  "a quantity needs its unit in the key: landmarks_mm, landmarks_m, ...");
  return std::nullopt;
}

// One DOF's limits: rest, min, max and the comfortable range [lo, hi], each optional.
void readDofLimits(YamlMap& m, Dimension d, DofLimits& l) {
  l.rest = m.quantity("rest", d, l.rest);
  l.min = m.quantity("min", d, l.min);
  l.max = m.quantity("max", d, l.max);
  if (const auto comfort = m.quantityList("comfort", d)) {
    if (comfort->size() != 2) throw m.error(m.givenKey("comfort", d), "expected [low, high]");
    l.comfort_min = (*comfort)[0];
    l.comfort_max = (*comfort)[1];
  }
  if (const auto problem = limitsProblem(l)) throw m.error("", *problem);
  m.rejectUnknown();
}

void readJoint(YamlMap& j, MotionSettings& ms) {
  if (auto c = readNamedPoints(j, "condyles")) {
    for (const MotionLandmark& p : *c) {
      if (p.name == "left")
        ms.condyle_left_W = p.p_W;
      else if (p.name == "right")
        ms.condyle_right_W = p.p_W;
      else
        throw j.error(j.givenKey("condyles", Dimension::kLength),
                      "the condyles are 'left' and 'right'");
    }
    if (!ms.condyle_left_W || !ms.condyle_right_W)
      throw j.error(j.givenKey("condyles", Dimension::kLength),
                    "give both condyles: {left: [x, y, z], right: [x, y, z]}");
  }
  ms.joint.condylar_inclination_rad =
      j.quantity("condylar_inclination", Dimension::kAngle, ms.joint.condylar_inclination_rad,
                 Range::closed(-units::kPi / 2, units::kPi / 2));
  if (auto dofs = j.map("dofs")) {
    if (auto m = dofs->map("Rx")) readDofLimits(*m, Dimension::kAngle, ms.joint.rx);
    if (auto m = dofs->map("Ry")) readDofLimits(*m, Dimension::kAngle, ms.joint.ry);
    if (auto m = dofs->map("Tz")) readDofLimits(*m, Dimension::kLength, ms.joint.tz);
    dofs->rejectUnknown();
  }
  j.rejectUnknown();
}

void readCurve(YamlMap& c, MotionSettings& ms) {
  MasticationCurveSettings curve = ms.curve.value_or(MasticationCurveSettings{});
  curve.cx_rad = c.quantity("cx", Dimension::kAngle, curve.cx_rad);
  curve.cy_rad = c.quantity("cy", Dimension::kAngle, curve.cy_rad);
  curve.cz_m = c.quantity("cz", Dimension::kLength, curve.cz_m);
  curve.cy2_rad = c.quantity("cy2", Dimension::kAngle, curve.cy2_rad);
  curve.cy4_rad = c.quantity("cy4", Dimension::kAngle, curve.cy4_rad);
  curve.scale = c.number("scale", curve.scale, Range::positive());
  curve.height = c.number("height", curve.height, Range::nonNegative());
  curve.width = c.number("width", curve.width, Range::nonNegative());
  curve.cycle_time_s =
      c.quantity("cycle_time", Dimension::kTime, curve.cycle_time_s, Range::positive());
  curve.cycles = static_cast<int>(c.integer("cycles", curve.cycles, Range::closed(1, 1e6)));
  const std::string side = c.choice("chewing_side", {"right", "left"},
                                    ms.chewing_side == ChewingSide::kLeft ? "left" : "right");
  ms.chewing_side = side == "left" ? ChewingSide::kLeft : ChewingSide::kRight;
  if (auto name = c.string("stroke")) {
    const auto type = strokeTypeFromName(*name);
    if (!type || *type == StrokeType::kIrregular)
      throw c.error(
          "stroke",
          "unknown stroke preset '" + *name +
              "' (one of normal, chopping, grinding, inverted, contralateral, crossover)");
    if (c.hasQuantity("cy2", Dimension::kAngle) || c.hasQuantity("cy4", Dimension::kAngle))
      throw c.error("stroke", "a stroke preset sets cy2 and cy4: give the preset or them");
    curve = strokePreset(*type, ms.chewing_side, curve);
    ms.stroke = type;
  }
  if (auto e = c.map("end_points")) {
    EndPointSettings& ep = ms.end_point_settings;
    ep.steps_per_cycle =
        static_cast<int>(e->integer("steps_per_cycle", ep.steps_per_cycle, Range::closed(8, 1e7)));
    ep.skin_m = e->quantity("skin", Dimension::kLength, ep.skin_m, Range::positive());
    ms.end_points = e->boolean("adapt_limits", ms.end_points);
    e->rejectUnknown();
  }
  c.rejectUnknown();
  ms.curve = curve;
  ms.recorded.reset();
  ms.poses.reset();
}

void readRecorded(YamlMap& r, MotionSettings& ms, const std::string& dir) {
  RecordedMotionInput rec = ms.recorded.value_or(RecordedMotionInput{});
  if (r.has("file") || rec.file.empty()) rec.file = readPath(r, "file", dir);
  if (auto l = readNamedPoints(r, "landmarks")) rec.landmarks = *l;
  if (rec.landmarks.size() < 3)
    throw r.error("landmarks", "name the recording's landmarks on the jaw (three or more)");
  if (auto g = r.map("registration")) {
    const Vec3 origin = g->vector("fork_origin", Dimension::kLength, Vec3::Zero());
    const Vec3 x = g->vector("fork_x", Dimension::kDimensionless, Vec3::UnitX());
    const Vec3 y = g->vector("fork_y", Dimension::kDimensionless, Vec3::UnitY());
    if (x.norm() == 0 || y.norm() == 0 || std::abs(x.normalized().dot(y.normalized())) > 1e-6)
      throw g->error("fork_y", "fork_x and fork_y must be perpendicular directions");
    rec.fork.X_WF = Iso3::Identity();
    rec.fork.X_WF.linear() << x.normalized(), y.normalized(), x.normalized().cross(y.normalized());
    rec.fork.X_WF.translation() = origin;
    rec.fork.superior_m = g->quantity("superior", Dimension::kLength, rec.fork.superior_m);
    rec.fork.posterior_m = g->quantity("posterior", Dimension::kLength, rec.fork.posterior_m);
    g->rejectUnknown();
  }
  rec.fit.max_residual_m =
      r.quantity("max_residual", Dimension::kLength, rec.fit.max_residual_m, Range::positive());
  rec.fit.max_rotation_rad = r.quantity("max_rotation", Dimension::kAngle, rec.fit.max_rotation_rad,
                                        Range::closed(0, units::kPi));
  r.rejectUnknown();
  ms.recorded = rec;
  ms.curve.reset();
  ms.poses.reset();
}

void readPoses(YamlMap& p, MotionSettings& ms, const std::string& dir) {
  PoseFileInput poses = ms.poses.value_or(PoseFileInput{});
  if (p.has("file") || poses.file.empty()) poses.file = readPath(p, "file", dir);
  p.rejectUnknown();
  ms.poses = poses;
  ms.curve.reset();
  ms.recorded.reset();
}

void readGuide(YamlMap& g, GuideSettings& guide) {
  guide.stiffness_N_per_m = g.vector("stiffness", Dimension::kStiffness, guide.stiffness_N_per_m);
  guide.damping_N_s_per_m = g.vector("damping", Dimension::kDamping, guide.damping_N_s_per_m);
  guide.stiffness_N_m_per_rad = g.vector("rotational_stiffness", Dimension::kRotationalStiffness,
                                         guide.stiffness_N_m_per_rad);
  guide.damping_N_m_s_per_rad =
      g.vector("rotational_damping", Dimension::kRotationalDamping, guide.damping_N_m_s_per_rad);
  for (const Vec3* v : {&guide.stiffness_N_per_m, &guide.damping_N_s_per_m,
                        &guide.stiffness_N_m_per_rad, &guide.damping_N_m_s_per_rad})
    if (v->minCoeff() < 0) throw g.error("", "stiffness and damping must not be negative");
  g.rejectUnknown();
}

}  // namespace

void readMotion(YamlMap& root, Scenario& s, const std::string& dir) {
  auto m = root.map("motion");
  if (!m) return;
  MotionSettings ms = s.motion.value_or(MotionSettings{});
  ms.file = m->file();
  ms.line = m->line();
  const std::string mode = m->choice("mode", {"kinematic", "guided"},
                                     MotionSettings::kModeNames[static_cast<int>(ms.mode)]);
  ms.mode = mode == "guided" ? MotionSettings::Mode::kGuided : MotionSettings::Mode::kKinematic;
  const char* second = nullptr;  // the second input given, named at its line
  int given = 0;
  for (const char* key : {"curve", "recorded", "poses"})
    if (m->has(key) && ++given == 2) second = key;
  if (second)
    throw m->error(second,
                   "a motion has one input: a curve, a recording or a run's poses, not two");
  if (auto j = m->map("joint")) readJoint(*j, ms);
  if (auto c = m->map("curve")) readCurve(*c, ms);
  if (auto r = m->map("recorded")) readRecorded(*r, ms, dir);
  if (auto p = m->map("poses")) readPoses(*p, ms, dir);
  if (auto g = m->map("guide")) {
    if (ms.mode != MotionSettings::Mode::kGuided)
      throw m->error("guide", "a guide acts in the guided mode only (mode: guided)");
    readGuide(*g, ms.guide);
  }
  if (auto r = m->map("report")) {
    if (auto p = r->vector("incisor_point", Dimension::kLength)) ms.incisor_point_W = p;
    if (auto p = r->vector("molar_point", Dimension::kLength)) ms.molar_point_W = p;
    ms.interference_threshold_m = r->quantity("interference_threshold", Dimension::kLength,
                                              ms.interference_threshold_m, Range::nonNegative());
    r->rejectUnknown();
  }
  m->rejectUnknown();
  if (!ms.curve && !ms.recorded && !ms.poses)
    throw m->error("",
                   "a motion needs its input: a curve (curve:), a recording (recorded:) or a "
                   "run's poses (poses:)");
  s.motion = ms;
}

}  // namespace quern::io
