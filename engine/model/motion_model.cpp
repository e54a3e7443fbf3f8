#include "engine/model/motion_model.h"

#include <algorithm>

#include "engine/motion/path_metrics.h"
#include "engine/motion/stroke_split.h"

namespace quern {

Iso3 MotionModel::pose(double t_s) const {
  if (source == Source::kRecorded) return recorded.X_WL(t_s);
  return joint.X_WL(curveDofValues(joint, curve, curvePhase(curve, t_s)));
}

MotionState MotionModel::target(double t_s) const {
  MotionState s;
  s.X_WL = pose(t_s);
  const double h = kVelocityStep_s;
  const double t0 = std::max(0.0, t_s - h), t1 = t_s + h;
  const Iso3 X0 = pose(t0), X1 = pose(t1);
  s.v_W = (X1.translation() - X0.translation()) / (t1 - t0);
  s.w_W = rotationError(X1.linear(), X0.linear()) / (t1 - t0);
  return s;
}

std::vector<double> MotionModel::cycleBounds(double duration_s) const {
  if (source == Source::kCurve) {
    const int cycles = std::max(
        1, std::min(curve.cycles, static_cast<int>(duration_s / curve.cycle_time_s + 1e-9)));
    return periodicCycleBounds(0.0, curve.cycle_time_s, cycles);
  }
  const double end =
      recorded.samples.empty() ? duration_s : std::min(duration_s, recorded.samples.back().t_s);
  if (!has_points) return {0.0, end};
  std::vector<double> t_s;
  std::vector<Vec3> p_incisor_W;
  for (const RecordedPose& sample : recorded.samples)
    if (sample.accepted && sample.t_s <= end)
      t_s.push_back(sample.t_s), p_incisor_W.push_back(sample.X_WL * p_incisor_L);
  std::vector<double> bounds = strokeBounds(t_s, p_incisor_W);
  if (bounds.size() < 2) return {0.0, end};
  bounds.front() = 0.0, bounds.back() = end;
  return bounds;
}

}  // namespace quern
