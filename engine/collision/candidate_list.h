// The slave nodes that may touch a master surface: a Verlet list with a skin, plus a per-node
// slack so that nodes known to be clear are not re-examined every step.
//
// Exactness. The gap g(p) = d(p) - t_slave - t_master is bounded below by
// d(p) - t_slave - max(t_master), which is 1-Lipschitz in the node position. A node left out of
// the list at build time had that bound >= skin, so it cannot touch before the relative motion
// since the build reaches the skin: the list is rebuilt then. A listed node whose bound was s at
// its last examination cannot touch before another s of motion: it is examined again only then.
// Motion is bounded for all nodes at once from the rigid transforms (motionBound); the distance
// from the build pose is bounded directly, the per-node odometer sums the per-step bounds.
// A node left out at a rebuild with bound b cannot enter the list before another b - skin of
// motion either: later rebuilds skip it until the lifetime travel reaches that, so a rebuild
// searches only the nodes near the band (the seed-size goat: a few percent of its nodes).
#pragma once

#include <vector>

#include "engine/collision/contact_surface.h"
#include "engine/collision/relative_motion.h"

namespace quern {

class CandidateList {
 public:
  struct Entry {
    int node;
    int triangle;              // closest master triangle at the last examination
    double checked_at_m;       // odometer reading at the last examination
    double slack_m;            // lower bound of the gap at the last examination, >= 0
    NeighbourhoodBound bound;  // how long `triangle` stays the best of its neighbourhood
  };

  // Builds the list at pose X_MS (after accounting for the motion since the last pose), searching
  // only the nodes whose clearance from the last rebuilds ran out. Entries stay sorted by node
  // index.
  void rebuild(const ContactSurface& slave, const ContactSurface& master, const Iso3& X_MS,
               double skin_m);
  // Accounts for the motion from the previous pose to X_MS.
  void advance(const ContactSurface& slave, const Iso3& X_MS);
  bool built() const { return built_; }
  bool stale() const { return travelled_since_build_m_ >= skin_m_; }
  bool due(const Entry& e) const { return odometer_m_ - e.checked_at_m >= e.slack_m; }
  void markChecked(Entry& e, double slack_m) const {
    e.checked_at_m = odometer_m_;
    e.slack_m = slack_m;
  }
  double odometer() const { return odometer_m_; }

  int rebuildCount() const { return rebuilds_; }
  // Slave nodes whose distance the last rebuild searched (the others were known clear).
  int searchedAtLastRebuild() const { return searched_; }

  std::vector<Entry> entries;

 private:
  Iso3 X_MS_previous_ = Iso3::Identity();
  Iso3 X_MS_build_ = Iso3::Identity();
  double skin_m_ = 0;
  double odometer_m_ = 0;
  double travelled_since_build_m_ = 0;
  double lifetime_travel_m_ = 0;       // never reset: the clock of clear_until_m_
  std::vector<double> clear_until_m_;  // per slave node: outside the list until this travel
  std::vector<int> due_;               // the nodes a rebuild searches (kept for its capacity)
  int rebuilds_ = 0;
  int searched_ = 0;
  bool built_ = false;
};

}  // namespace quern
