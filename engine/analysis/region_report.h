// What each reported region carries at one instant: the resultant of the contact forces exerted
// on the upper jaw by the lower jaw over the region (as the seed's Fig. 4 arrows), reduced to its
// central axis, plus the quantities that do not depend on the choice of origin. A contact counts
// for a region when either of its sides carries one of the region's atoms (model/region_model.h).
#pragma once

#include <string>
#include <vector>

#include "engine/analysis/wrench_reduction.h"
#include "engine/dynamics/simulation.h"

namespace quern {

struct RegionResult {
  std::string region;
  CentralAxis axis;                // F, M about the world origin, action point r
  Vec3 centroid_W = Vec3::Zero();  // normal-force-weighted centroid of the contact points
  bool has_centroid = false;
  Vec3 pierce_W = Vec3::Zero();  // where the central axis crosses the upper region surface
  bool has_pierce = false;
  int contact_nodes = 0;
  double area_m2 = 0;  // mean of the two sides' contact areas in two-way contact
  double max_penetration_m = 0;
  double vertical_share_pct = 0;  // F.vertical as a percentage of the total vertical contact force
  // |F| / initial clench force (seed Fig. 6); NaN without clench springs (a muscle-driven run has
  // no clench force to divide by: resultants.csv writes nan, summary.json null).
  double F_over_clench = 0;
};

std::vector<RegionResult> reduceRegions(const Simulation& sim);

}  // namespace quern
