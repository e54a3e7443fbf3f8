// What the project's geometry generators produce: parts (closed meshes in the world frame of the
// scenario, metres, on a jaw, in a named region) and landmarks.
#pragma once

#include "engine/geometry/part.h"

namespace quern::generators {

using GeneratedPart = Part;          // name, jaw, region, mesh_W (closed, outward, metres)
using GeneratedLandmark = Landmark;  // name, p_W
using GeneratedJaw = PartSet;        // parts, landmarks

}  // namespace quern::generators
