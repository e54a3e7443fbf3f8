// The default thread count of a run: the cores not already busy.
//
// Results are bitwise the same for any thread count, so only speed is at stake. Measured on
// this 2-core machine under a load average of 18 (goat_small for 0.2 s, `quern run -j N`):
// 3.75 and 3.54 s with one thread, 3.74 and 5.47 s with two (OpenMP's barriers wait for a thread
// that another process holds; the issue saw 15.9 s against 6.8 s on the goat study). So the
// default takes the cores minus the 1-minute load average (rounded), at least one; --threads N
// overrides it.
#pragma once

#include <string>

namespace quern::cli {

int freeCores();

// More threads than this is a typo, not a machine (the largest servers have a few hundred cores).
inline constexpr int kMaxThreads = 1024;

// The check of a --threads value: "" when it is a whole number in [0, kMaxThreads], else a short
// reason (CLI11's own check of a number prints its range with 300 digits).
std::string checkThreadCount(const std::string& text);

}  // namespace quern::cli
