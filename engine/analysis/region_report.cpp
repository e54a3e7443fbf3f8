#include "engine/analysis/region_report.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quern {

std::vector<RegionResult> reduceRegions(const Simulation& sim) {
  const Model& model = sim.model();
  const double clench = model.initialClenchForce_N();
  std::vector<RegionResult> out(model.pairs.size());
  double vertical_total = 0;
  for (std::size_t i = 0; i < model.pairs.size(); ++i) {
    const ContactPairModel& pair = model.pairs[i];
    RegionResult& r = out[i];
    r.region = pair.region;
    Vec3 F = Vec3::Zero(), M = Vec3::Zero(), weighted = Vec3::Zero();
    double weight = 0, area_sum = 0;
    for (std::size_t k = 0; k < pair.passes.size(); ++k) {
      const ContactPassModel& pass = pair.passes[k];
      const ContactPassState& state = sim.passStates()[i][k];
      // Force on the upper jaw: the reaction when the slave node is on the lower jaw.
      const double sign = pass.slave_jaw == Jaw::kUpper ? 1.0 : -1.0;
      for (std::size_t e = 0; e < state.results.size(); ++e) {
        const NodeContact& c = state.results[e];
        if (!c.active) continue;
        const Vec3 f = sign * c.f_W;
        F += f;
        M += c.p_W.cross(f);
        weighted += c.normal_force_N * c.p_W;
        weight += c.normal_force_N;
        area_sum += c.area_m2;
        r.max_penetration_m = std::max(r.max_penetration_m, c.penetration_m);
        ++r.contact_nodes;
      }
    }
    r.area_m2 = pair.passes.empty() ? 0.0 : area_sum / static_cast<double>(pair.passes.size());
    r.axis = reduceToCentralAxis(F, M, std::max(1.0, clench));
    if (weight > 0) {
      r.centroid_W = weighted / weight;
      r.has_centroid = true;
    }
    if (r.axis.kind == ResultantKind::kForce && r.has_centroid) {
      const AabbTree& tree = model.surfaces[pair.upper_surface].surface.tree();
      double best = std::numeric_limits<double>::infinity();
      const Vec3 dir = r.axis.F.normalized();
      for (const AabbTree::LineHit& h : tree.intersectLine(r.axis.r, dir)) {
        const Vec3 p = r.axis.r + h.s * dir;
        const double d = (p - r.centroid_W).squaredNorm();
        if (d < best) {
          best = d;
          r.pierce_W = p;
          r.has_pierce = true;
        }
      }
    }
    vertical_total += F.dot(model.vertical_W);
    r.F_over_clench = clench > 0 ? F.norm() / clench : 0.0;
  }
  for (RegionResult& r : out)
    r.vertical_share_pct = vertical_total != 0 ? 100.0 * r.axis.F.dot(model.vertical_W) / vertical_total : 0.0;
  return out;
}

}  // namespace quern
