// Checks of a run's length once its time step is chosen (io/model_builder): the step and output
// counts in range, every phase end an output time, and VTK frames no more than outputs.
#pragma once

#include "engine/io/model_builder.h"
#include "engine/io/scenario.h"

namespace quern::io {

// More steps than this is no mastication study but a mistyped time step: at the engine's fastest
// (about 10 us a step for the goat) 10^9 steps are three hours, and at a human jaw's pace days.
inline constexpr double kMaxSteps = 1e9;
// More outputs than this writes gigabytes of CSV rows (100 bytes a row per file).
inline constexpr double kMaxOutputs = 1e7;

// Throws InputError at the key that sets the count; adds a warning where a value is clamped.
void checkRunLength(const Scenario& s, BuiltModel& out);

}  // namespace quern::io
