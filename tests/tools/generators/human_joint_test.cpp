// The articular eminence profile of tools/generators/human_joint.h against its closed form: the
// fossa a circle through the seat, the posterior slope a straight line at the given angle,
// tangent to the fossa circle and to the crest circle whose lowest point is the crest.
#include "tools/generators/human_joint.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.h"

namespace quern::generators {
namespace {

using units::kDegree;
using units::kMillimetre;
constexpr double mm = kMillimetre;

// The recipe's defaults (assets/human/human_jaw.yaml): fossa 9 mm, slope 30 deg, eminence 7 mm
// high, crest radius 5 mm; a 60 deg postglenoid slope.
constexpr double kFossa = 9 * mm, kHeight = 7 * mm, kCrest = 5 * mm;
const double kSlope = 30 * kDegree;

EminenceProfile defaultProfile() {
  return EminenceProfile(kFossa, kSlope, kHeight, kCrest, 60 * kDegree);
}

TEST(HumanJoint, FossaIsTheCircleThroughTheSeat) {
  const EminenceProfile h = defaultProfile();
  ASSERT_TRUE(h.valid());
  EXPECT_EQ(h(0.0), 0.0);                      // the seat
  for (double t : {0.5 * mm, 2 * mm, 4 * mm})  // below t_a = R_f sin(slope) = 4.5 mm
    EXPECT_NEAR(h(t), std::sqrt(kFossa * kFossa - t * t) - kFossa, 1e-15) << t;
}

TEST(HumanJoint, PosteriorSlopeIsStraightAtItsAngleAndMeetsTheCrestTangentially) {
  const EminenceProfile h = defaultProfile();
  // Tangent points: on the fossa circle where its slope is -tan(slope); on the crest circle
  // (lowest point the crest, -height, at crestT) where its slope is the same.
  const double t_a = kFossa * std::sin(kSlope);
  const double h_a = kFossa * std::cos(kSlope) - kFossa;
  const double t_b = h.crestT() - kCrest * std::sin(kSlope);
  const double h_b = -kHeight + kCrest - kCrest * std::cos(kSlope);
  EXPECT_NEAR(h_b, h_a - std::tan(kSlope) * (t_b - t_a), 1e-12);  // one line through both
  for (double f : {0.1, 0.5, 0.9}) {
    const double t = t_a + f * (t_b - t_a);
    EXPECT_NEAR(h(t), h_a - std::tan(kSlope) * (t - t_a), 1e-12) << f;
  }
  EXPECT_NEAR(h(h.crestT()), -kHeight, 1e-12);  // the crest
  const double d = 1e-6 * mm;                   // and flat there
  EXPECT_NEAR((h(h.crestT() + d) - h(h.crestT() - d)) / (2 * d), 0.0, 1e-6);
}

TEST(HumanJoint, TooLowAnEminenceLeavesNoStraightSlope) {
  // 0.5 mm high: the fossa and crest circles alone descend further than that at 30 deg.
  EXPECT_FALSE(EminenceProfile(kFossa, kSlope, 0.5 * mm, kCrest, 60 * kDegree).valid());
}

}  // namespace
}  // namespace quern::generators
