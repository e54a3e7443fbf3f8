// The dental arch of tools/generators/human_arch.h against its definition: an arc-length curve
// from (0, arch_front_y) whose tangent turns from +x to the divergence angle, its unit outward
// normal, the upper line's arc length and its inverse, and crown footprints that tile each
// quadrant along the arch without overlapping.
#include "tools/generators/human_arch.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.h"
#include "tools/generators/human_jaw_recipe.h"

namespace quern::generators {
namespace {

using units::kMillimetre;
constexpr double mm = kMillimetre;

TEST(HumanArch, CentreLineStartsAtTheMidlineAndIsParametrisedByArcLength) {
  const HumanJawRecipe r;
  const HumanArch arch(r);
  EXPECT_EQ(arch.theta(0), 0.0);
  EXPECT_NEAR(arch.point(0).x(), 0.0, 1e-15);
  EXPECT_NEAR(arch.point(0).y(), r.arch_front_y_m, 1e-15);
  // |dL/ds| = 1 and dL/ds = (cos theta, sin theta): central differences over 1 um, to the
  // difference's own error (h^2 L''' ~ 1e-12 m over the arch's mm-scale curvature).
  const double h = 1e-6;
  for (double s : {2 * mm, 15 * mm, 30 * mm, 50 * mm}) {
    const Eigen::Vector2d d = (arch.point(s + h) - arch.point(s - h)) / (2 * h);
    EXPECT_NEAR(d.norm(), 1.0, 1e-6) << s;
    EXPECT_NEAR(d.x(), std::cos(arch.theta(s)), 1e-6) << s;
    EXPECT_NEAR(d.y(), std::sin(arch.theta(s)), 1e-6) << s;
    const Eigen::Vector2d n = arch.normal(s);
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_NEAR(n.dot(d), 0.0, 1e-6);
    EXPECT_NEAR(n.x(), std::sin(arch.theta(s)), 1e-15);  // outward: labial, then buccal
    EXPECT_NEAR(n.y(), -std::cos(arch.theta(s)), 1e-15);
  }
  // Far along, the posterior segments diverge at arch_divergence from the midsagittal plane.
  EXPECT_NEAR(arch.theta(200 * mm), 0.5 * units::kPi - r.arch_divergence_rad, 1e-3);
}

TEST(HumanArch, UpperArcLengthInvertsToTheLowerParameter) {
  const HumanJawRecipe r;
  const HumanArch arch(r);
  for (double s : {0.0, 5 * mm, 20 * mm, 45 * mm}) {
    EXPECT_NEAR(arch.upperArc(s), s + r.upper_arch_offset_m * arch.theta(s), 1e-15);
    EXPECT_NEAR(arch.lowerParameterOfUpperArc(arch.upperArc(s)), s, 1e-9) << s;
  }
}

TEST(HumanArch, CrownsTileEachQuadrantFromTheMidlineWithoutOverlap) {
  const HumanJawRecipe r;
  const HumanArch arch(r);
  const std::vector<ToothPlan> crowns = humanLeftCrowns(r, arch);
  ASSERT_EQ(crowns.size(), 16u);  // 8 a quadrant, upper and lower (teeth_per_jaw 16)
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    const ToothPlan* previous = nullptr;
    for (const ToothPlan& t : crowns) {
      if (t.jaw != jaw) continue;
      const CrownFootprint& f = t.footprint;
      EXPECT_LT(f.jacobianDeterminant(0.5, 0.5), 0.0) << t.number;  // left side: negative
      if (!previous) {
        EXPECT_EQ(t.number, 1);
        EXPECT_NEAR(f.mesial_buccal.x(), 0.0, 1e-12);  // the central incisors meet at x = 0
        EXPECT_NEAR(f.mesial_lingual.x(), 0.0, 1e-12);
      } else {
        EXPECT_EQ(t.number, previous->number + 1);
        // Neighbours share the normal between them: this crown's mesial corners lie on the line
        // of the previous one's distal corners (their widths across the arch may differ).
        const Eigen::Vector2d a = previous->footprint.distal_lingual;
        const Eigen::Vector2d u = (previous->footprint.distal_buccal - a).normalized();
        for (const Eigen::Vector2d& p : {f.mesial_lingual, f.mesial_buccal}) {
          const Eigen::Vector2d d = p - a;
          EXPECT_NEAR(u.x() * d.y() - u.y() * d.x(), 0.0, 1e-12) << t.number;
        }
      }
      previous = &t;
    }
  }
}

}  // namespace
}  // namespace quern::generators
