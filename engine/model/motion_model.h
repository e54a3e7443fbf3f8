// The motion that drives the lower jaw, compiled from a scenario's `motion:` key (issue 12,
// docs/motion.md): the TMJ joint with the mastication curve, or a recorded motion, and how it
// drives the jaw.
//   kinematic  the pose follows the input exactly; one contact evaluation per output step reports
//              where the teeth would interpenetrate (analysis/interference.h);
//   guided     a 6-DOF spring-damper (motion/motion_guide.h) pulls the jaw toward the input pose
//              beside the springs and loads; teeth and joints stop it where they meet.
#pragma once

#include <vector>

#include "engine/motion/mastication_curve.h"
#include "engine/motion/motion_guide.h"
#include "engine/motion/occlusal_end_points.h"
#include "engine/motion/recorded_motion.h"
#include "engine/motion/stroke_type.h"

namespace quern {

struct MotionModel {
  enum class Mode { kNone, kKinematic, kGuided };
  enum class Source { kCurve, kRecorded };
  Mode mode = Mode::kNone;
  Source source = Source::kCurve;
  TmjJoint joint;           // as run: its limits adapted to the end points when they were found
  TmjJoint joint_as_given;  // before the adaptation
  MasticationCurveSettings curve;
  OcclusalEndPoints end_points;  // of the pre-processing pass (found = false: none, or not run)
  RecordedMotion recorded;
  GuideSettings guide;
  ChewingSide chewing_side = ChewingSide::kRight;
  bool has_chewing_side = false;  // the curve's; a recording's is not known
  // Points whose paths the per-cycle metrics follow (body frame L); has_points: both were given.
  Vec3 p_incisor_L = Vec3::Zero(), p_molar_L = Vec3::Zero();
  bool has_points = false;
  double interference_threshold_m = 0;

  bool active() const { return mode != Mode::kNone; }
  // The input's pose at t, and its velocity by a central difference over
  // kVelocityStep_s (the curve is smooth; a recording is piecewise linear between its samples).
  MotionState target(double t_s) const;
  Iso3 pose(double t_s) const;
  // The cycles' boundaries (curve: its periods; recording: its strokes, motion/stroke_split.h,
  // found from the incisor point when has_points, else the whole recording as one).
  std::vector<double> cycleBounds(double duration_s) const;
  static constexpr double kVelocityStep_s = 1e-4;
};

}  // namespace quern
