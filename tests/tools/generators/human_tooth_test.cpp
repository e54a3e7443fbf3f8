// Crown reliefs of tools/generators/human_tooth.h: the tooth kinds by FDI number, the cusp counts
// the header gives (premolars 2; upper molars 4; the lower first molar 5, the other lower molars
// 4; none on incisors and canines), and cusp tips standing above the fossa between them.
#include "tools/generators/human_tooth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.h"
#include "tools/generators/human_jaw_recipe.h"

namespace quern::generators {
namespace {

using units::kMillimetre;
constexpr double mm = kMillimetre;

TEST(HumanTooth, KindFollowsTheFdiNumberWithinTheQuadrant) {
  EXPECT_EQ(toothKind(1), ToothKind::kIncisor);
  EXPECT_EQ(toothKind(2), ToothKind::kIncisor);
  EXPECT_EQ(toothKind(3), ToothKind::kCanine);
  EXPECT_EQ(toothKind(4), ToothKind::kPremolar);
  EXPECT_EQ(toothKind(5), ToothKind::kPremolar);
  for (int n : {6, 7, 8}) EXPECT_EQ(toothKind(n), ToothKind::kMolar) << n;
}

TEST(HumanTooth, CuspCountsPerCrown) {
  const HumanJawRecipe r;
  auto cusps = [&r](Jaw jaw, int number) {
    return CrownRelief(r, jaw, number, 10 * mm, 10 * mm).cusps().size();
  };
  EXPECT_EQ(cusps(Jaw::kLower, 6), 5u);
  EXPECT_EQ(cusps(Jaw::kLower, 7), 4u);
  EXPECT_EQ(cusps(Jaw::kUpper, 6), 4u);
  EXPECT_EQ(cusps(Jaw::kUpper, 7), 4u);
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    EXPECT_EQ(cusps(jaw, 4), 2u);
    EXPECT_EQ(cusps(jaw, 5), 2u);
    for (int n : {1, 2, 3}) EXPECT_EQ(cusps(jaw, n), 0u) << n;
  }
}

TEST(HumanTooth, CuspTipsStandAboveTheCentralFossa) {
  const HumanJawRecipe r;
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower})
    for (int n : {4, 6, 7}) {
      const CrownRelief relief(r, jaw, n, 10 * mm, 10 * mm);
      for (const Cusp& c : relief.cusps()) {
        EXPECT_GT(c.height, 0.0);
        EXPECT_GT(relief(c.m, c.d), relief(0.0, 0.0)) << n << " cusp at " << c.m << ", " << c.d;
        // Inside the crown: |m| < md / 2, |d| < bl / 2.
        EXPECT_LT(std::abs(c.m), 5 * mm);
        EXPECT_LT(std::abs(c.d), 5 * mm);
      }
    }
}

}  // namespace
}  // namespace quern::generators
