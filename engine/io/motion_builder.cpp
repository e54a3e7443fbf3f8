#include "engine/io/motion_builder.h"

#include <algorithm>

#include "engine/collision/relative_motion.h"
#include "engine/core/error.h"
#include "engine/geometry/tooth_numbering.h"
#include "engine/io/landmark_trajectory_file.h"
#include "engine/io/pose_file.h"

namespace quern::io {

TeethClearance::TeethClearance(const Model& model) : model_(model), kernel_(model) {
  is_tooth_atom_.assign(2 * model.labels.size(), 0);
  for (std::size_t l = 0; l < model.labels.size(); ++l)
    if (toothNumber(model.labels[l]))
      for (Jaw jaw : {Jaw::kUpper, Jaw::kLower})
        is_tooth_atom_[atomId(static_cast<int>(l), jaw)] = 1;
}

double TeethClearance::operator()(const Iso3& X_WL) {
  kernel_.gatherCandidates({X_WL, Vec3::Zero(), Vec3::Zero()});
  kernel_.computeContactForces(ContactDetail::kPerNode);
  double deepest = 0;
  auto tooth = [&](int atom) { return atom >= 0 && is_tooth_atom_[atom]; };
  for (const auto& pair : kernel_.passStates())
    for (const ContactPassState& pass : pair)
      for (const NodeContact& c : pass.results)
        if (c.active && tooth(c.slave_atom) && tooth(c.master_atom))
          deepest = std::max(deepest, c.penetration_m);
  return deepest > 0 ? -deepest : 0.0;
}

double TeethClearance::motionBound(const Iso3& X_a, const Iso3& X_b) const {
  double bound = 0;
  for (const SurfaceModel& s : model_.surfaces)
    if (s.jaw == Jaw::kLower)
      bound = std::max(
          bound, quern::motionBound(X_a, X_b, s.surface.boundCentre(), s.surface.boundRadius_m()));
  return bound;
}

namespace {

// A node's world position at the start pose, for the condyles when the scenario gives none.
Vec3 nodeAtStart(const Model& model, const MotionSettings& ms, const std::string& name) {
  const NamedNode* n = model.findNode(name);
  if (!n)
    throw InputError(ms.file, "motion.joint.condyles", ms.line,
                     "give the condyles (joint: {condyles: {left_mm: ..., right_mm: ...}}) or "
                     "define the nodes NL and NR at the TMJ reference points");
  return model.lower_body.X_WL0 * n->p_LN;
}

void buildCurve(const MotionSettings& ms, const Vec3& shift_W, Model& model) {
  MotionModel& mm = model.motion;
  const Vec3 left_W =
      ms.condyle_left_W ? Vec3(*ms.condyle_left_W + shift_W) : nodeAtStart(model, ms, "NL");
  const Vec3 right_W =
      ms.condyle_right_W ? Vec3(*ms.condyle_right_W + shift_W) : nodeAtStart(model, ms, "NR");
  mm.source = MotionModel::Source::kCurve;
  mm.curve = *ms.curve;
  mm.chewing_side = ms.chewing_side;
  mm.has_chewing_side = true;
  mm.joint = makeTmjJoint(left_W, right_W, model.vertical_W, model.lower_body.X_WL0, ms.joint);
  mm.joint_as_given = mm.joint;
  if (!ms.end_points) return;
  TeethClearance clearance(model);
  mm.end_points = findOcclusalEndPoints(
      mm.joint, mm.curve, [&](const Iso3& X) { return clearance(X); }, ms.end_point_settings,
      [&](const Iso3& a, const Iso3& b) { return clearance.motionBound(a, b); });
  mm.joint = adaptLimitsToEndPoints(mm.joint, mm.curve, mm.end_points, ms.end_point_settings);
}

// The recording's poses are where the scan's jaw went; an opening at the start (the scan's
// overlap cleared) moves them with it, as it moves the curve's rest pose.
void buildRecorded(const MotionSettings& ms, const Iso3& X_WL_scan, const Vec3& shift_W,
                   Model& model) {
  const RecordedMotionInput& in = *ms.recorded;
  const LandmarkTrajectory trajectory = readLandmarkTrajectory(in.file);
  std::vector<Vec3> p_L;
  for (const std::string& name : trajectory.names) {
    auto it = std::find_if(in.landmarks.begin(), in.landmarks.end(),
                           [&](const MotionLandmark& l) { return l.name == name; });
    if (it == in.landmarks.end())
      throw InputError(ms.file, "motion.recorded.landmarks", ms.line,
                       "the recording " + in.file + " has the landmark '" + name +
                           "', which the scenario does not place on the jaw");
    p_L.push_back(X_WL_scan.inverse() * it->p_W);
  }
  MotionModel& mm = model.motion;
  mm.source = MotionModel::Source::kRecorded;
  mm.recorded = solveRecordedMotion(trajectory, recorderFrame(in.fork), p_L, X_WL_scan, in.fit);
  for (RecordedPose& p : mm.recorded.samples) p.X_WL.translation() += shift_W;
}

// A run's poses move this jaw from its own start pose (io/pose_file.h).
void buildPoses(const MotionSettings& ms, Model& model) {
  MotionModel& mm = model.motion;
  mm.source = MotionModel::Source::kRecorded;
  mm.recorded = readPoseFile(ms.poses->file, model.lower_body.X_WL0);
}

}  // namespace

void buildMotion(const Scenario& s, double opened_m, Model& model) {
  if (!s.motion) return;
  const MotionSettings& ms = *s.motion;
  MotionModel& mm = model.motion;
  mm.mode = ms.mode == MotionSettings::Mode::kGuided ? MotionModel::Mode::kGuided
                                                     : MotionModel::Mode::kKinematic;
  mm.guide = ms.guide;
  mm.interference_threshold_m = ms.interference_threshold_m;
  // Points are given where the scan has them: the jaw before any opening at the start.
  const Vec3 shift_W = -opened_m * model.vertical_W;
  Iso3 X_WL_scan = model.lower_body.X_WL0;
  X_WL_scan.translation() -= shift_W;
  if (ms.curve) buildCurve(ms, shift_W, model);
  if (ms.recorded) buildRecorded(ms, X_WL_scan, shift_W, model);
  if (ms.poses) buildPoses(ms, model);
  if (ms.incisor_point_W && ms.molar_point_W) {
    mm.p_incisor_L = X_WL_scan.inverse() * *ms.incisor_point_W;
    mm.p_molar_L = X_WL_scan.inverse() * *ms.molar_point_W;
    mm.has_points = true;
  }
}

}  // namespace quern::io
