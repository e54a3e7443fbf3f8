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
#pragma once

#include <vector>

#include "engine/collision/contact_surface.h"
#include "engine/collision/relative_motion.h"

namespace quern {

class CandidateList {
 public:
  struct Entry {
    int node;
    int triangle;          // closest master triangle at the last examination
    double checked_at_m;   // odometer reading at the last examination
    double slack_m;        // lower bound of the gap at the last examination, >= 0
    NeighbourhoodBound bound;  // how long `triangle` stays the best of its neighbourhood
  };

  // Builds the list from scratch at pose X_MS. Entries stay sorted by node index.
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

  std::vector<Entry> entries;

 private:
  Iso3 X_MS_previous_ = Iso3::Identity();
  Iso3 X_MS_build_ = Iso3::Identity();
  double skin_m_ = 0;
  double odometer_m_ = 0;
  double travelled_since_build_m_ = 0;
  int rebuilds_ = 0;
  bool built_ = false;
};

}  // namespace quern
