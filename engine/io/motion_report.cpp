#include "engine/io/motion_report.h"

#include <filesystem>

#include "engine/core/units.h"
#include "engine/geometry/tooth_numbering.h"
#include "engine/io/scenario_json.h"
#include "engine/motion/path_metrics.h"

namespace quern::io {

namespace fs = std::filesystem;

namespace {

using units::kMmPerM;

nlohmann::json dofValuesJson(const TmjJoint& joint, const std::vector<double>& q) {
  nlohmann::json j;
  for (std::size_t i = 0; i < joint.dofs.size() && i < q.size(); ++i) {
    const bool rotation = joint.dofs[i].kind == DofKind::kRotation;
    j[joint.dofs[i].name + (rotation ? "_deg" : "_mm")] =
        q[i] * (rotation ? units::degrees(1.0) : kMmPerM);
  }
  return j;
}

nlohmann::json limitsJson(const TmjJoint& joint) {
  nlohmann::json j;
  for (const Dof& d : joint.dofs) {
    const bool rotation = d.kind == DofKind::kRotation;
    const double f = rotation ? units::degrees(1.0) : kMmPerM;
    const std::string u = rotation ? "_deg" : "_mm";
    const DofLimits& l = d.limits;
    j[d.name] = {{"rest" + u, l.rest * f},
                 {"min" + u, l.min * f},
                 {"max" + u, l.max * f},
                 {"comfort" + u, {l.comfort_min * f, l.comfort_max * f}}};
  }
  return j;
}

nlohmann::json endPointJson(const TmjJoint& joint, const OcclusalEndPoint& e) {
  return {{"phase", e.phase},
          {"phase_free", e.phase_free},
          {"clearance_um", e.clearance_m / units::kMicrometre},
          {"clearance_free_um", e.clearance_free_m / units::kMicrometre},
          {"within_skin", e.within_skin},
          {"dofs", dofValuesJson(joint, e.q)}};
}

nlohmann::json pathJson(const PointPath& p) {
  return {{"width_mm", p.width_m * kMmPerM},
          {"height_mm", p.height_m * kMmPerM},
          {"depth_mm", p.depth_m * kMmPerM},
          {"length_mm", p.length_m * kMmPerM}};
}

}  // namespace

std::vector<double> verticalInterference(std::span<const std::span<const NodeContact>> passes,
                                         const std::vector<int>& tooth_of_atom,
                                         const Vec3& vertical_W) {
  std::vector<double> out(tooth_of_atom.size(), 0.0);
  const double min_cos = std::cos(kSteepestWall_rad);
  for (const std::span<const NodeContact> records : passes)
    for (const NodeContact& c : records) {
      const double cos = std::abs(c.n_W.dot(vertical_W));
      if (!c.active || cos < min_cos) continue;
      const double v = c.penetration_m / cos;
      for (int atom : {c.slave_atom, c.master_atom})
        if (atom >= 0 && tooth_of_atom[atom] >= 0) out[atom] = std::max(out[atom], v);
    }
  return out;
}

nlohmann::json motionModelJson(const MotionModel& m) {
  nlohmann::json j;
  j["mode"] = m.mode == MotionModel::Mode::kGuided ? "guided" : "kinematic";
  j["source"] = m.source == MotionModel::Source::kCurve ? "curve" : "recorded";
  if (m.source == MotionModel::Source::kCurve) {
    j["curve"] = {{"cycle_time_s", m.curve.cycle_time_s}, {"cycles", m.curve.cycles}};
    j["limits_as_given"] = limitsJson(m.joint_as_given);
    j["limits"] = limitsJson(m.joint);
    const OcclusalEndPoints& e = m.end_points;
    j["end_points"] = {
        {"found", e.found}, {"contact_runs", e.contact_runs}, {"evaluations", e.evaluations}};
    if (e.found) {
      j["end_points"]["closing"] = endPointJson(m.joint_as_given, e.closing);
      j["end_points"]["opening"] = endPointJson(m.joint_as_given, e.opening);
    }
  } else {
    j["recorded"] = {{"samples", m.recorded.samples.size()}, {"rejected", m.recorded.rejected}};
    double worst = 0;
    for (const RecordedPose& p : m.recorded.samples)
      if (p.accepted) worst = std::max(worst, p.max_residual_m);
    j["recorded"]["max_residual_mm"] = worst * kMmPerM;
  }
  return j;
}

MotionReport::MotionReport(const Model& model, const std::string& out_dir) {
  const MotionModel& m = model.motion;
  active_ = m.active();
  if (!active_) return;
  const int atoms = 2 * static_cast<int>(model.labels.size());
  tooth_of_atom_.assign(atoms, -1);
  for (int a = 0; a < atoms; ++a)
    if (toothNumber(model.labels[labelOfAtom(a)])) tooth_of_atom_[a] = a;
  if (m.mode == MotionModel::Mode::kKinematic) {
    interference_ = std::make_unique<CsvWriter>(
        out_dir.empty() ? std::string() : (fs::path(out_dir) / "interference.csv").string(),
        std::vector<std::string>{"time_s", "tooth_fdi", "jaw", "depth_mm", "vertical_mm",
                                 "area_mm2", "nodes"});
    history_ = std::make_unique<InterferenceHistory>(atoms, m.interference_threshold_m);
  } else {
    guide_ = std::make_unique<CsvWriter>(
        out_dir.empty() ? std::string() : (fs::path(out_dir) / "guide.csv").string(),
        std::vector<std::string>{"time_s", "Fx_N", "Fy_N", "Fz_N", "Tx_Nm", "Ty_Nm", "Tz_Nm",
                                 "lag_mm", "lag_deg"});
  }
}

void MotionReport::observe(const Simulation& sim) {
  if (!active_) return;
  bool contact = false;
  for (const auto& pair : sim.passStates())
    for (const ContactPassState& pass : pair)
      for (const NodeContact& c : pass.results)
        contact |= c.active && c.slave_atom >= 0 && c.master_atom >= 0 &&
                   tooth_of_atom_[c.slave_atom] >= 0 && tooth_of_atom_[c.master_atom] >= 0;
  t_s_.push_back(sim.time_s());
  X_WL_.push_back(sim.X_WL());
  in_contact_.push_back(contact);
  if (interference_) observeInterference(sim);
  if (guide_) writeGuide(sim);
}

void MotionReport::observeInterference(const Simulation& sim) {
  std::vector<std::span<const NodeContact>> passes;
  for (const auto& pair : sim.passStates())
    for (const ContactPassState& pass : pair) passes.emplace_back(pass.results);
  const int atoms = static_cast<int>(tooth_of_atom_.size());
  const std::vector<ToothInterference> teeth = measureInterference(passes, tooth_of_atom_, atoms);
  const std::vector<double> vertical =
      verticalInterference(passes, tooth_of_atom_, sim.model().vertical_W);
  history_->add(sim.time_s(), teeth);
  const double threshold = sim.model().motion.interference_threshold_m;
  for (int a = 0; a < atoms; ++a) {
    if (!(teeth[a].depth_m > threshold)) continue;
    interference_->add(sim.time_s())
        .add(static_cast<long>(*toothNumber(sim.model().labels[labelOfAtom(a)])))
        .add(std::string(jawName(jawOfAtom(a))))
        .add(teeth[a].depth_m * kMmPerM)
        .add(vertical[a] * kMmPerM)
        .add(teeth[a].area_m2 * units::kMm2PerM2)
        .add(teeth[a].nodes);
    interference_->endRow();
  }
  interference_->flush();
}

void MotionReport::writeGuide(const Simulation& sim) {
  const MotionState target = sim.model().motion.target(sim.time_s());
  const Iso3 X_WL = sim.X_WL();
  const AppliedForces& f = sim.forces();
  guide_->add(sim.time_s());
  for (int k = 0; k < 3; ++k) guide_->add(f.guide_F_W[k]);
  for (int k = 0; k < 3; ++k) guide_->add(f.guide_T_W[k]);
  guide_->add((target.X_WL.translation() - X_WL.translation()).norm() * kMmPerM)
      .add(rotationError(target.X_WL.linear(), X_WL.linear()).norm() * units::degrees(1.0));
  guide_->endRow();
  guide_->flush();
}

nlohmann::json MotionReport::json(const Model& model, const Vec3& left_W) const {
  if (!active_) return nullptr;
  const MotionModel& m = model.motion;
  nlohmann::json j = motionModelJson(m);
  if (m.has_points && !t_s_.empty()) {
    PathMetricsSettings ps{m.p_incisor_L, m.p_molar_L, left_W, model.vertical_W};
    const std::vector<double> bounds = m.cycleBounds(t_s_.back());
    const std::vector<CycleMetrics> cycles = cycleMetrics(t_s_, X_WL_, in_contact_, bounds, ps);
    for (std::size_t c = 0; c < cycles.size(); ++c) {
      const CycleMetrics& cm = cycles[c];
      std::vector<Vec3> incisor;
      for (std::size_t k = 0; k < t_s_.size(); ++k)
        if (t_s_[k] >= cm.begin_s && t_s_[k] <= cm.end_s)
          incisor.push_back(X_WL_[k] * m.p_incisor_L);
      nlohmann::json cj = {{"begin_s", cm.begin_s},
                           {"end_s", cm.end_s},
                           {"incisor", pathJson(cm.incisor)},
                           {"molar", pathJson(cm.molar)},
                           {"contact_s", cm.contact_s},
                           {"longest_contact_s", cm.longest_contact_s},
                           {"samples", cm.samples}};
      if (incisor.size() >= 3) {
        const StrokeClassification sc = classifyStroke(
            incisor, left_W, model.vertical_W,
            m.has_chewing_side ? std::optional<ChewingSide>(m.chewing_side) : std::nullopt);
        cj["stroke"] = {{"type", strokeTypeName(sc.type)},
                        {"width_mm", sc.width_m * kMmPerM},
                        {"height_mm", sc.height_m * kMmPerM},
                        {"mean_closing_offset_mm", sc.mean_closing_offset_m * kMmPerM}};
        if (!sc.reason.empty()) cj["stroke"]["reason"] = sc.reason;
      }
      j["cycles"].push_back(cj);
    }
  }
  if (history_) {
    nlohmann::json& ij = j["interference"];
    ij["threshold_um"] = m.interference_threshold_m / units::kMicrometre;
    ij["teeth"] = nlohmann::json::object();
    for (std::size_t a = 0; a < tooth_of_atom_.size(); ++a) {
      const auto& intervals = history_->intervals(static_cast<int>(a));
      if (intervals.empty()) continue;
      nlohmann::json tj = {{"jaw", jawName(jawOfAtom(static_cast<int>(a)))},
                           {"duration_s", history_->duration_s(static_cast<int>(a))},
                           {"max_depth_mm", history_->max_depth_m(static_cast<int>(a)) * kMmPerM}};
      for (const InterferenceInterval& i : intervals)
        tj["intervals"].push_back({{"begin_s", i.begin_s},
                                   {"end_s", i.end_s},
                                   {"max_depth_mm", i.max_depth_m * kMmPerM},
                                   {"max_area_mm2", i.max_area_m2 * units::kMm2PerM2},
                                   {"t_max_depth_s", i.t_max_depth_s}});
      const std::string& label = model.labels[labelOfAtom(static_cast<int>(a))];
      ij["teeth"][label] = tj;
    }
  }
  return j;
}

}  // namespace quern::io
