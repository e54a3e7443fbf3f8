// A recorded jaw motion split into its strokes, so that per-cycle paths are reported for a
// recording as they are for the mastication curve (issue 12: "for each cycle, report the incisor
// path's width and height").
//
// A recording has no period. Its strokes are the excursions of the incisor point from where it
// rests: the reference is the first sample (an axiograph recording starts at the registered
// intercuspal position, the bite fork in place). With d(t) the point's distance from there,
//   tau = max(min_excursion_m, excursion_fraction * max_t d(t)),
// an excursion is a maximal run of samples with d > tau lasting at least min_stroke_s (shorter
// runs are noise), and the boundary between two excursions is the sample of least d between them:
// where the jaw came closest to rest. The first and last boundaries are the recording's ends.
// No excursion: the whole recording is one stroke.
#pragma once

#include <vector>

#include "engine/core/types.h"
#include "engine/core/units.h"

namespace quern {

struct StrokeSplitSettings {
  // Ten times the axiograph's stated accuracy (+-0.1 mm): a smaller excursion is not a stroke
  // (unit: m).
  double min_excursion_m = 1.0 * units::kMillimetre;
  // Of the largest excursion: a rest is where the point comes within a tenth of it (unit: 1).
  double excursion_fraction = 0.1;
  // A chewing stroke lasts 0.6-1 s; an excursion shorter than this is noise (unit: s).
  double min_stroke_s = 0.1;
};

// t_s increasing, p_W the point at each time. Returns n + 1 increasing boundaries of n strokes.
std::vector<double> strokeBounds(const std::vector<double>& t_s, const std::vector<Vec3>& p_W,
                                 const StrokeSplitSettings& settings = {});

}  // namespace quern
