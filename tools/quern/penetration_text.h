// The initial-penetration report as `quern info` and `quern run` print it.
#pragma once

#include "engine/io/model_builder.h"

namespace quern::cli {

// "Initial penetration": the overlap as given, the opening and the seated layers, and what is left
// at the start (overlaps within tolerance_m count as touching); per contact pass if `per_pass`.
void printInitialPenetration(const io::BuiltModel& built, double tolerance_m, bool per_pass);

}  // namespace quern::cli
