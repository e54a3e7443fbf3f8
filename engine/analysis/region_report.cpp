#include "engine/analysis/region_report.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quern {

namespace {

struct Accumulator {
  Vec3 F = Vec3::Zero(), M = Vec3::Zero(), weighted = Vec3::Zero();
  double weight = 0, area = 0;
  bool upper_side = false;  // the region holds the upper side of one of its contacts
};

// Where the central axis (through r along u) crosses the region's own triangles, nearest the
// centroid: on the upper jaw (the seed's reference surface) when the region holds the upper side
// of its contacts, else on the lower jaw (moved with it). A region holds the atoms of its labels
// on both jaws, so a lower tooth (T36) has upper atoms without any upper triangle: its contacts
// tell where its surface is.
bool pierce(const Model& model, const RegionModel& region, const Iso3& X_WL, const Vec3& r,
            const Vec3& u, const Vec3& centroid, Jaw jaw, Vec3& out) {
  double best = std::numeric_limits<double>::infinity();
  for (const SurfaceModel& sm : model.surfaces) {
    if (sm.jaw != jaw) continue;
    const Iso3 X_WS = sm.jaw == Jaw::kLower ? X_WL : Iso3::Identity();
    const Iso3 X_SW = X_WS.inverse();
    const Vec3 r_S = X_SW * r, u_S = X_SW.linear() * u;
    for (const AabbTree::LineHit& h : sm.surface.tree().intersectLine(r_S, u_S)) {
      if (!region.contains(sm.surface.triangleLabel(h.triangle))) continue;
      const Vec3 p = X_WS * Vec3(r_S + h.s * u_S);
      const double d = (p - centroid).squaredNorm();
      if (d < best) best = d, out = p;
    }
  }
  return std::isfinite(best);
}

}  // namespace

std::vector<RegionResult> reduceRegions(const Simulation& sim) {
  const Model& model = sim.model();
  const double clench = model.initialClenchForce_N();
  std::vector<RegionResult> out(model.regions.size());
  std::vector<Accumulator> acc(model.regions.size());
  double vertical_total = 0;
  for (std::size_t i = 0; i < model.pairs.size(); ++i) {
    const ContactPairModel& pair = model.pairs[i];
    // In two-way contact each side reports the patch: count half of each side's area.
    const double area_share =
        pair.passes.empty() ? 0.0 : 1.0 / static_cast<double>(pair.passes.size());
    for (std::size_t k = 0; k < pair.passes.size(); ++k) {
      const ContactPassModel& pass = pair.passes[k];
      const ContactPassState& state = sim.passStates()[i][k];
      // Force on the upper jaw: the reaction when the slave node is on the lower jaw.
      const double sign = pass.slave_jaw == Jaw::kUpper ? 1.0 : -1.0;
      for (const NodeContact& c : state.results) {
        if (!c.active) continue;
        const Vec3 f = sign * c.f_W;
        vertical_total += f.dot(model.vertical_W);
        for (std::size_t r = 0; r < model.regions.size(); ++r) {
          const RegionModel& region = model.regions[r];
          if (!region.contains(c.slave_atom) && !region.contains(c.master_atom)) continue;
          Accumulator& a = acc[r];
          a.upper_side |=
              region.contains(pass.slave_jaw == Jaw::kUpper ? c.slave_atom : c.master_atom);
          a.F += f;
          a.M += c.p_W.cross(f);
          a.weighted += c.normal_force_N * c.p_W;
          a.weight += c.normal_force_N;
          a.area += area_share * c.area_m2;
          out[r].max_penetration_m = std::max(out[r].max_penetration_m, c.penetration_m);
          ++out[r].contact_nodes;
        }
      }
    }
  }
  const Iso3 X_WL = sim.X_WL();
  for (std::size_t r = 0; r < model.regions.size(); ++r) {
    RegionResult& res = out[r];
    const Accumulator& a = acc[r];
    res.region = model.regions[r].name;
    res.area_m2 = a.area;
    res.axis = reduceToCentralAxis(a.F, a.M, std::max(1.0, clench));
    if (a.weight > 0) {
      res.centroid_W = a.weighted / a.weight;
      res.has_centroid = true;
    }
    if (res.axis.kind == ResultantKind::kForce && res.has_centroid)
      res.has_pierce =
          pierce(model, model.regions[r], X_WL, res.axis.r, res.axis.F.normalized(), res.centroid_W,
                 a.upper_side ? Jaw::kUpper : Jaw::kLower, res.pierce_W);
    res.F_over_clench = clench > 0 ? a.F.norm() / clench : std::numeric_limits<double>::quiet_NaN();
    res.vertical_share_pct =
        vertical_total != 0 ? 100.0 * a.F.dot(model.vertical_W) / vertical_total : 0.0;
  }
  return out;
}

}  // namespace quern
