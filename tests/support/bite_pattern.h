// The static-clench bite pattern of the individualized seed's T-Scan, checked on a phase of a
// human jaw run: premolars and molars carry the bite, incisors about none, left and right
// balanced, both joints loaded.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/run_scenario.h"

namespace quern::testing {

// left_right_fraction: how far apart the arches' shares may be, as a fraction of their mean.
inline void expectPosteriorClench(const io::PhaseSnapshot& p, double left_right_fraction) {
  const double teeth =
      share(p, "incisors") + share(p, "canines") + share(p, "premolars") + share(p, "molars");
  ASSERT_GT(teeth, 5.0);
  EXPECT_GE((share(p, "premolars") + share(p, "molars")) / teeth, 0.85);
  EXPECT_LE(share(p, "incisors") / teeth, 0.01);
  const double left = share(p, "LDA"), right = share(p, "RDA");
  EXPECT_LE(std::abs(left - right), left_right_fraction * 0.5 * (left + right))
      << left << " vs " << right;
  EXPECT_GT(share(p, "LJ"), 10.0);
  EXPECT_GT(share(p, "RJ"), 10.0);
}

}  // namespace quern::testing
