#include "engine/motion/stroke_type.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/core/error.h"

namespace quern {

namespace {

constexpr std::array<const char*, 7> kNames = {"normal",        "chopping",  "grinding", "inverted",
                                               "contralateral", "crossover", "irregular"};
constexpr int kLevels = 9;               // depths 10 %, 20 %, ..., 90 % of the height
constexpr double kReturn = 0.10;         // a cycle ends within this part of H of its start
constexpr double kReversal = 0.20;       // a branch reversing by more is a second stroke
constexpr double kCrossing = 0.10;       // of W, on both sides: the paths cross
constexpr double kRetrace = 0.05;        // of W: opening and closing retrace one path
constexpr double kChoppingWidth = 0.15;  // of H
constexpr double kGrindingWidth = 0.55;  // of H
constexpr double kNoOpening_m = 1e-4;    // 0.1 mm: below the axiograph's accuracy

struct Frontal {
  std::vector<double> x, y;  // toward the subject's left, superior; relative to the first point
};

// The lateral position where a branch first reaches depth y_level, walking from k0 by step.
std::optional<double> lateralAt(const Frontal& f, int k0, int k1, int step, double y_level) {
  for (int k = k0 + step; step > 0 ? k <= k1 : k >= k1; k += step) {
    const double ya = f.y[k - step], yb = f.y[k];
    if (!(ya >= y_level && yb <= y_level) || ya == yb) continue;
    const double a = (y_level - ya) / (yb - ya);
    return f.x[k - step] + a * (f.x[k] - f.x[k - step]);
  }
  return std::nullopt;
}

StrokeClassification typed(StrokeClassification c, StrokeType type) {
  c.type = type;
  return c;
}

StrokeClassification irregular(StrokeClassification c, const std::string& why) {
  c.reason = why;
  return typed(c, StrokeType::kIrregular);
}

// Whether the path from k0 to k1 keeps going one way (down when descending) within kReversal H.
bool monotonic(const Frontal& f, int k0, int k1, bool descending, double H) {
  double extreme = f.y[k0];
  for (int k = k0; k <= k1; ++k) {
    extreme = descending ? std::min(extreme, f.y[k]) : std::max(extreme, f.y[k]);
    if (std::abs(f.y[k] - extreme) > kReversal * H) return false;
  }
  return true;
}

}  // namespace

const char* strokeTypeName(StrokeType type) {
  return kNames[static_cast<int>(type)];
}

std::optional<StrokeType> strokeTypeFromName(const std::string& name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<StrokeType>(i);
  return std::nullopt;
}

MasticationCurveSettings strokePreset(StrokeType type, ChewingSide side,
                                      const MasticationCurveSettings& base) {
  // Lateral(s) = a sin(2 pi s) + b sin(4 pi s) + d sin(8 pi s). Over the opening half the closing
  // branch minus the opening branch at one depth is -2 b sin(4 pi s_o) - 2 d sin(8 pi s_o):
  // b < 0 (relative to a) puts the closing path toward the working side, d crosses them.
  const double w = std::abs(base.cy_rad);
  const double sigma = side == ChewingSide::kLeft ? 1.0 : -1.0;
  MasticationCurveSettings c = base;
  auto set = [&](double a, double b, double d) {
    c.cy_rad = sigma * a * w, c.cy2_rad = sigma * b * w, c.cy4_rad = sigma * d * w;
  };
  switch (type) {
    case StrokeType::kNormal:
      set(1.0, -0.5, 0.0);
      break;
    case StrokeType::kChopping:
      set(0.2, -0.1, 0.0);
      break;
    case StrokeType::kGrinding:
      set(2.5, -1.25, 0.0);
      break;
    case StrokeType::kInverted:
      set(1.0, 0.5, 0.0);
      break;
    case StrokeType::kContralateral:
      set(-1.0, 0.5, 0.0);
      break;
    case StrokeType::kCrossover:
      set(1.0, 0.0, 0.5);
      break;
    case StrokeType::kIrregular:
      throw InputError("the irregular stroke type has no preset of the curve");
  }
  return c;
}

StrokeClassification classifyStroke(const std::vector<Vec3>& p_W, const Vec3& left_W,
                                    const Vec3& superior_W,
                                    std::optional<ChewingSide> chewing_side) {
  StrokeClassification c;
  if (p_W.size() < 3) return irregular(c, "fewer than three points");
  Frontal f;
  for (const Vec3& p : p_W) {
    f.x.push_back(left_W.dot(p - p_W.front()));
    f.y.push_back(superior_W.dot(p - p_W.front()));
  }
  const int n = static_cast<int>(p_W.size());
  const int low = static_cast<int>(std::min_element(f.y.begin(), f.y.end()) - f.y.begin());
  const double H = -f.y[low];
  c.height_m = H;
  if (H < kNoOpening_m) return irregular(c, "no opening");
  int end = n - 1;
  for (int k = low + 1; k < n; ++k)
    if (f.y[k] >= -kReturn * H) {
      end = k;
      break;
    }
  if (f.y[end] < -kReturn * H) return irregular(c, "does not return to occlusion");
  const double after = *std::min_element(f.y.begin() + end, f.y.end());
  if (!monotonic(f, 0, low, true, H) || !monotonic(f, low, end, false, H) ||
      after < -(kReturn + kReversal) * H)
    return irregular(c, "a second stroke inside the cycle");
  const auto [lo, hi] = std::minmax_element(f.x.begin(), f.x.begin() + end + 1);
  c.width_m = *hi - *lo;
  const double widest = std::abs(*hi) >= std::abs(*lo) ? *hi : *lo;
  const ChewingSide excursion = widest >= 0 ? ChewingSide::kLeft : ChewingSide::kRight;
  c.working_side = chewing_side.value_or(excursion);
  const double sigma = c.working_side == ChewingSide::kLeft ? 1.0 : -1.0;
  double sum = 0, most = -std::numeric_limits<double>::infinity(), least = -most;
  for (int j = 1; j <= kLevels; ++j) {
    const double level = -H * j / (kLevels + 1.0);
    const auto xo = lateralAt(f, 0, low, 1, level);
    const auto xc = lateralAt(f, end, low, -1, level);
    if (!xo || !xc) return irregular(c, "a branch misses a depth");
    const double D = sigma * (*xc - *xo);
    sum += D, most = std::max(most, D), least = std::min(least, D);
  }
  c.mean_closing_offset_m = sum / kLevels;
  const double W = c.width_m;
  if (W < kChoppingWidth * H) return typed(c, StrokeType::kChopping);
  if (most > kCrossing * W && least < -kCrossing * W) return typed(c, StrokeType::kCrossover);
  if (chewing_side && excursion != *chewing_side) return typed(c, StrokeType::kContralateral);
  if (std::abs(c.mean_closing_offset_m) < kRetrace * W)
    return irregular(c, "opening and closing retrace one path");
  if (c.mean_closing_offset_m < 0) return typed(c, StrokeType::kInverted);
  return typed(c, W >= kGrindingWidth * H ? StrokeType::kGrinding : StrokeType::kNormal);
}

}  // namespace quern
