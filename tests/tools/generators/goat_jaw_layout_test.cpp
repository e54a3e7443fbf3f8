// The goat's cheek-tooth rows of tools/generators/goat_jaw_layout.h against the header: six teeth
// mesial first (P2 ... M3), premolars one lobe, molars two, the lower M3 three; crowns that follow
// one another along the row with lobes that tile each crown; and the row frame's offset
// delta(x) = (x_ref - x) tan(row_divergence), the same for both jaws.
#include "tools/generators/goat_jaw_layout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tools/generators/goat_jaw_recipe.h"

namespace quern::generators {
namespace {

TEST(GoatJawLayout, SixCheekTeethWithTheirLobesMesialFirst) {
  const GoatJawRecipe r;
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    const CheekRow row = goatCheekRow(r, jaw);
    ASSERT_EQ(row.teeth.size(), 6u);
    const char* names[] = {"P2", "P3", "P4", "M1", "M2", "M3"};
    for (int k = 0; k < 6; ++k) {
      const CheekTooth& t = row.teeth[k];
      EXPECT_EQ(t.name, names[k]);
      const int lobes = k < 3 ? 1 : (k == 5 && jaw == Jaw::kLower ? 3 : 2);
      EXPECT_EQ(t.lobes(), lobes) << t.name;
      EXPECT_LT(t.distal_x_m, t.mesial_x_m) << t.name;
      // The lobes run from the crown's distal end to its mesial end, in order.
      EXPECT_DOUBLE_EQ(t.lobe_bounds_x_m.front(), t.distal_x_m) << t.name;
      EXPECT_DOUBLE_EQ(t.lobe_bounds_x_m.back(), t.mesial_x_m) << t.name;
      for (std::size_t b = 1; b < t.lobe_bounds_x_m.size(); ++b)
        EXPECT_LT(t.lobe_bounds_x_m[b - 1], t.lobe_bounds_x_m[b]) << t.name;
      if (k > 0) {
        EXPECT_LE(t.mesial_x_m, row.teeth[k - 1].distal_x_m + 1e-12) << t.name;
      }
    }
    EXPECT_DOUBLE_EQ(row.mesial_x_m, row.teeth.front().mesial_x_m);
    EXPECT_DOUBLE_EQ(row.distal_x_m, row.teeth.back().distal_x_m);
    EXPECT_NEAR(row.buccalV() - row.lingualV(), row.width_m, 1e-15);
  }
}

TEST(GoatJawLayout, RowOffsetIsLinearAndZeroAtTheLowerRowsMiddle) {
  const GoatJawRecipe r;
  const CheekRow lower = goatCheekRow(r, Jaw::kLower);
  const double x_ref = 0.5 * (lower.distal_x_m + lower.mesial_x_m);
  EXPECT_NEAR(goatRowOffsetZ(r, x_ref), 0.0, 1e-15);
  const double dx = 0.01;  // 10 mm
  EXPECT_NEAR(goatRowOffsetZ(r, x_ref - dx), dx * std::tan(r.row_divergence_rad), 1e-15);
  EXPECT_NEAR(goatRowOffsetZ(r, x_ref + dx), -dx * std::tan(r.row_divergence_rad), 1e-15);
}

}  // namespace
}  // namespace quern::generators
