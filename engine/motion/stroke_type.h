// Frontal-plane chewing stroke types after Ahlgren's classification of masticatory movements,
// which the TMJ seed names as its next study (section 5, Fig. 10). Sources and the criteria are in
// docs/motion.md: Ahlgren (1966) as reported by later frontal-plane kinesiography studies, which
// group his types into 'normal' cycles ('chopping' and 'grinding' among them) and the inverted,
// contralateral and irregular ones, and Proeschel & Hofmann (1988) for self-crossing cycles.
//
// The classifier reads one cycle of the incisor point's frontal path (starting in occlusion),
// with x toward the subject's left and y superior, relative to the first point:
//   H = the cycle's height (deepest opening), W = its width;
//   irregular   no opening, no return to within 10 % of H of the start, a second stroke (a
//               reversal of more than 20 % of H inside a branch), or opening and closing
//               retracing one path (|mean D| < 5 % of W);
//   D(d)        sigma (x_closing(d) - x_opening(d)) at the depths d = 10, 20, ..., 90 % of H,
//               sigma = +1 when the working side is the subject's left, -1 the right;
//   chopping    W < 0.15 H: a narrow, vertical cycle, however its branches cross (within so
//               narrow a path a crossing is noise: a recorded opening's 0.2 mm);
//   crossover   D takes both signs, each beyond 10 % of W: the closing path crosses the opening;
//   contralateral  the widest excursion lies away from the given chewing side;
//   normal      mean D > 0 (opening medial, closing from the working side: the seed's Fig. 1a
//               drop) and W < 0.55 H; grinding the same with W >= 0.55 H;
//   inverted    mean D < 0: opening on the working side, closing medially.
// Without a given chewing side the working side is the side of the widest excursion, and
// contralateral cannot be told from the other types. The 10/20/5 % and 0.15/0.55 thresholds are
// the project's: they separate the presets' own paths by wide margins.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/motion/mastication_curve.h"

namespace quern {

enum class StrokeType {
  kNormal,
  kChopping,
  kGrinding,
  kInverted,
  kContralateral,
  kCrossover,
  kIrregular
};
enum class ChewingSide { kLeft, kRight };

const char* strokeTypeName(StrokeType type);  // "normal", "chopping", ...
std::optional<StrokeType> strokeTypeFromName(const std::string& name);

// The curve's lateral coefficients (cy, cy2, cy4) for a stroke type on a chewing side, scaled
// from base.cy_rad; the other settings are kept. Irregular has no preset (throws InputError).
MasticationCurveSettings strokePreset(StrokeType type, ChewingSide side,
                                      const MasticationCurveSettings& base = {});

struct StrokeClassification {
  StrokeType type = StrokeType::kIrregular;
  double width_m = 0, height_m = 0;
  double mean_closing_offset_m = 0;  // mean of D over the depths
  ChewingSide working_side = ChewingSide::kRight;
  std::string reason;  // why irregular
};

// p_W: the incisor point through one cycle; left_W toward the subject's left, superior_W up.
StrokeClassification classifyStroke(const std::vector<Vec3>& p_W, const Vec3& left_W,
                                    const Vec3& superior_W,
                                    std::optional<ChewingSide> chewing_side = std::nullopt);

}  // namespace quern
