// A tooth's long axis: the direction of largest spread of its vertices (the first principal axis
// of their covariance). An incisor is about twice as tall as it is wide and three times as tall as
// it is thick, so its long axis is the first principal axis; the bite-plate seed takes "the long
// axis of the tooth" without saying how it found it.
#pragma once

#include <vector>

#include "engine/core/types.h"

namespace quern {

// The unit first principal axis of `points`, signed so that it points along `toward` (the
// occlusal direction of a lower tooth). Needs at least two distinct points.
Vec3 longAxis(const std::vector<Vec3>& points, const Vec3& toward);

// The principal axis of `points` nearest in direction to `toward`, signed along it. A molar crown
// is wider mesiodistally than it is tall, so its first principal axis lies along the arch; the
// principal axis nearest the occlusal direction is then its root's.
Vec3 principalAxisNearest(const std::vector<Vec3>& points, const Vec3& toward);

// The normalised mean of unit axes, each signed along `toward` first.
Vec3 meanAxis(const std::vector<Vec3>& axes, const Vec3& toward);

}  // namespace quern
