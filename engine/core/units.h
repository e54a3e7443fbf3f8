// Unit conversion factors into SI. A value read as `offset_mm` is stored as offset * kMillimetre.
#pragma once

namespace quern::units {

inline constexpr double kMetre = 1.0;
inline constexpr double kMillimetre = 1e-3;
inline constexpr double kMicrometre = 1e-6;
inline constexpr double kSquareMillimetre = 1e-6;
inline constexpr double kDegree = 3.14159265358979323846 / 180.0;
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace quern::units
