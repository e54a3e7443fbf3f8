#include "engine/geometry/long_axis.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quern {
namespace {

// The corners of a box 2 x 4 x 9 (an incisor's proportions), turned and moved: the long axis is
// the turned 9-long edge, signed toward `toward`.
std::vector<Vec3> turnedBox(const Mat3& R, const Vec3& offset) {
  std::vector<Vec3> out;
  for (int i = 0; i < 8; ++i)
    out.push_back(R * Vec3((i & 1) ? 1.0 : -1.0, (i & 2) ? 2.0 : -2.0, (i & 4) ? 4.5 : -4.5) +
                  offset);
  return out;
}

TEST(LongAxis, IsTheLongestSpreadSignedTowardTheHint) {
  const Mat3 R = Eigen::AngleAxisd(0.4, Vec3(1, 2, 0.5).normalized()).toRotationMatrix();
  const std::vector<Vec3> box = turnedBox(R, Vec3(3, -2, 7));
  const Vec3 expected = R * Vec3::UnitZ();
  // Exact up to the eigen-solver's rounding (1e-12 of unit length).
  EXPECT_NEAR((longAxis(box, expected) - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR((longAxis(box, -expected) + expected).norm(), 0.0, 1e-12);
}

TEST(LongAxis, NeedsTwoPoints) {
  EXPECT_THROW(longAxis({Vec3::Zero()}, Vec3::UnitZ()), std::invalid_argument);
}

TEST(MeanAxis, SignsEachAxisFirst) {
  const Vec3 a = Vec3(0.1, 0, 1).normalized(), b = Vec3(-0.1, 0, 1).normalized();
  EXPECT_NEAR((meanAxis({a, -b}, Vec3::UnitZ()) - Vec3::UnitZ()).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace quern
