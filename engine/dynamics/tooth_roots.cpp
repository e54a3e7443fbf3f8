#include "engine/dynamics/tooth_roots.h"

namespace quern {

PdlSettings lowerToothPdl(int fdi, const PdlSettings& base) {
  static constexpr double kArea_mm2[] = {154, 168, 268, 180, 207, 431, 426, 426};
  static constexpr double kLength_mm[] = {12.5, 14.0, 16.0, 14.0, 14.5, 14.4, 13.0, 11.0};
  const int quadrant = fdi / 10, position = fdi % 10;
  PdlSettings s = base;
  if ((quadrant != 3 && quadrant != 4) || position < 1 || position > 8) return s;
  s.root_area_m2 = kArea_mm2[position - 1] * 1e-6;
  s.root_length_m = kLength_mm[position - 1] * 1e-3;
  return s;
}

}  // namespace quern
