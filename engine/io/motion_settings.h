// The scenario's `motion:` key (issue 12, docs/motion.md): the jaw driven by a motion rather than
// by forces, read by engine/io/scenario_motion.cpp and compiled into engine/model/motion_model.h.
// Defaults are the engine pieces' own (engine/motion/*.h); units are SI.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/motion/mastication_curve.h"
#include "engine/motion/motion_guide.h"
#include "engine/motion/occlusal_end_points.h"
#include "engine/motion/recorded_motion.h"
#include "engine/motion/stroke_type.h"
#include "engine/motion/tmj_joint.h"

namespace quern::io {

// A landmark on the mandible, where the imported scan has it (world frame, unit: m).
struct MotionLandmark {
  std::string name;
  Vec3 p_W = Vec3::Zero();
};

struct RecordedMotionInput {
  std::string file;  // resolved
  std::vector<MotionLandmark> landmarks;
  BiteForkRegistration fork;  // X_WF from fork_origin, fork_x, fork_y
  RecordedMotionSettings fit;
};

// A run's pose.csv (io/pose_file.h): the motion another run computed.
struct PoseFileInput {
  std::string file;  // resolved
};

struct MotionSettings {
  enum class Mode { kKinematic, kGuided };
  static constexpr const char* kModeNames[] = {"kinematic", "guided"};  // as the scenario writes
  Mode mode = Mode::kKinematic;
  // The TMJ: condylar reference points in the world at the imported pose (unit: m); without
  // them the nodes named NL and NR (the scenarios' TMJ reference nodes) are taken at build.
  std::optional<Vec3> condyle_left_W, condyle_right_W;
  TmjSettings joint;
  std::optional<MasticationCurveSettings> curve;  // the TMJ seed's curve ...
  ChewingSide chewing_side = ChewingSide::kRight;
  std::optional<StrokeType> stroke;  // the preset the lateral coefficients came from
  bool end_points = true;            // run the pre-processing pass and adapt the limits
  EndPointSettings end_point_settings;
  std::optional<RecordedMotionInput> recorded;  // ... or a recording ...
  std::optional<PoseFileInput> poses;           // ... or a run's poses (exactly one of the three)
  GuideSettings guide;                          // guided mode only
  std::optional<Vec3> incisor_point_W, molar_point_W;  // for the per-cycle paths (unit: m)
  double interference_threshold_m = 0.0;  // a tooth interferes deeper than this (unit: m)
  std::string file;                       // where `motion` was written, for messages
  int line = -1;
};

}  // namespace quern::io
