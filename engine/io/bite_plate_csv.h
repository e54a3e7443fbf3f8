// bite_plate.csv (docs/outputs.md): where a run's bite plate and its teeth were at the start, one
// row per tooth on the plate: the tooth's long axis (a unit vector in W, occlusal), its gap below
// the plate, and the plate's normal, thickness and the hinge opening (the same on every row).
#pragma once

#include <string>

#include "engine/io/model_builder.h"

namespace quern::io {

void writeBitePlateCsv(const BuiltModel& built, const BitePlateSettings& plate,
                       const std::string& path);

}  // namespace quern::io
