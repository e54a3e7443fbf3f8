#include "engine/collision/candidate_list.h"

#include "engine/core/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quern {

void CandidateList::rebuild(const ContactSurface& slave, const ContactSurface& master,
                            const Iso3& X_MS, double skin_m) {
  const int n = static_cast<int>(slave.nodeCount());
  if (built_) advance(slave, X_MS);
  if (clear_until_m_.size() != slave.nodeCount()) clear_until_m_.assign(n, 0.0);
  const double master_offset = master.maxOffset();
  const Aabb& master_box = master.tree().bounds();
  const double now = lifetime_travel_m_;
  // The nodes whose clearance ran out, then their searches (in parallel when they are many: a
  // rebuild at every step, as in the kinematic mode, would otherwise wake the threads for a few
  // searches), then a serial compaction in node order.
  due_.clear();
  for (int i = 0; i < n; ++i)
    if (now >= clear_until_m_[i]) due_.push_back(i);
  const int m = static_cast<int>(due_.size());
  std::vector<int> triangle(n, -1);
  int searched = 0;
#pragma omp parallel for schedule(dynamic, kParallelChunk) reduction(+ : searched) if (m > kParallelMinimum)
  for (int k = 0; k < m; ++k) {
    const int i = due_[k];
    const double reach = slave.nodeOffset(i) + master_offset + skin_m;
    const Vec3 p_M = X_MS * slave.node(i);
    const double box_d2 = master_box.squaredDistance(p_M);
    if (box_d2 >= reach * reach) {
      clear_until_m_[i] = now + std::sqrt(box_d2) - reach;
      continue;
    }
    ++searched;
    SurfacePoint sp = master.closestByTree(p_M, reach);
    // A node deeper inside the master than `reach` has no triangle within reach, yet its gap is
    // far below the skin: inside the master's box, search on without the cut-off.
    if (!sp.found() && box_d2 == 0.0)
      sp = master.closestByTree(p_M, std::numeric_limits<double>::infinity());
    if (!sp.found()) {
      clear_until_m_[i] = now;  // clear, by an unknown margin: searched again at the next rebuild
      continue;
    }
    const double bound = sp.signed_distance - slave.nodeOffset(i) - master_offset;
    if (bound >= skin_m) {
      clear_until_m_[i] = now + (bound - skin_m);
      continue;
    }
    triangle[i] = sp.triangle;
  }
  // Every entry starts due (zero slack): the next evaluation examines the whole list.
  entries.clear();
  for (int i = 0; i < n; ++i)
    if (triangle[i] >= 0) entries.push_back({i, triangle[i], 0.0, 0.0, NeighbourhoodBound{}});
  odometer_m_ = 0;
  travelled_since_build_m_ = 0;
  skin_m_ = skin_m;
  X_MS_previous_ = X_MS;
  X_MS_build_ = X_MS;
  built_ = true;
  ++rebuilds_;
  searched_ = searched;
}

void CandidateList::advance(const ContactSurface& slave, const Iso3& X_MS) {
  const double moved =
      motionBound(X_MS, X_MS_previous_, slave.boundCentre(), slave.boundRadius_m());
  odometer_m_ += moved;
  lifetime_travel_m_ += moved;
  travelled_since_build_m_ =
      motionBound(X_MS, X_MS_build_, slave.boundCentre(), slave.boundRadius_m());
  X_MS_previous_ = X_MS;
}

}  // namespace quern
