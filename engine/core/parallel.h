// Threading policy. Per-node work runs in OpenMP loops whose iterations are independent and
// write only their own slots; every sum over nodes is then taken serially in node order, so
// results are bitwise the same for any thread count.
#pragma once

namespace quern {

// Below this many nodes a loop runs on one thread: waking threads costs more than the work.
inline constexpr int kParallelMinimum = 2048;
// Iterations are dealt to threads in chunks of this many, on demand: contacts cluster in node
// order, so halves would leave one thread with most of the work.
inline constexpr int kParallelChunk = 256;

}  // namespace quern
