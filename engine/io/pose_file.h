// A run's pose.csv read back as a motion (issue 12: a crown carved along "a motion (curve,
// recorded or simulated)"): the `motion: {poses: {file}}` key drives a jaw, kinematic or guided,
// along the poses another run computed, e.g. a muscle-driven chewing cycle.
//
// pose.csv gives, per output time, the control node's position NC and its displacement dNC from
// the start, and the jaw's rotation q from its start orientation (docs/outputs.md). The node's
// start position is NC0 = NC - dNC, and the jaw's motion relative to its start is
//   X_rel(t) p = R(q) (p - NC0) + NC,
// which moves this scenario's jaw from its own start pose: X_WL(t) = X_rel(t) X_WL0. So the poses
// are meant for the jaw they were computed on, started where that run started.
// The last row is dropped when the file ends mid-line (a run cut short, io/csv_table.h).
#pragma once

#include <string>

#include "engine/motion/recorded_motion.h"

namespace quern::io {

// Every row an accepted sample, in time order; InputError (file, column, line) for a missing
// column, a non-number, a time that does not increase or a rotation that is not a unit quaternion.
RecordedMotion readPoseFile(const std::string& path, const Iso3& X_WL0);

}  // namespace quern::io
