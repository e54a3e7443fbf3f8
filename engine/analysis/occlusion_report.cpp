#include "engine/analysis/occlusion_report.h"

#include <algorithm>
#include <cmath>

namespace quern {

namespace {

// A tooth's guidance share: at least this part of the working side's load.
constexpr double kGuidingShare = 0.10;
// Canine guidance: the canine carries at least half of the working side's load.
constexpr double kCanineDominance = 0.5;

}  // namespace

OcclusionReport reduceOcclusion(const Model& model, const std::vector<RegionResult>& regions) {
  OcclusionReport report;
  for (const RegionResult& r : regions) {
    const auto fdi = toothNumber(r.region);
    if (!fdi) continue;
    ToothForce t;
    t.fdi = *fdi;
    t.jaw = toothJaw(*fdi);
    t.region = &r;
    t.vertical_N = r.axis.F.dot(model.vertical_W);
    report.teeth.push_back(t);
  }
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    ArchBalance& a = jaw == Jaw::kUpper ? report.upper : report.lower;
    Vec3 weighted = Vec3::Zero();
    double left = 0, front = 0, weight = 0;
    for (const ToothForce& t : report.teeth) {
      if (t.jaw != jaw) continue;
      a.total_vertical_N += t.vertical_N;
      if (toothOnLeft(t.fdi)) left += t.vertical_N;
      if (anteriorTooth(t.fdi)) front += t.vertical_N;
      if (t.region->has_centroid && t.vertical_N > 0)
        weighted += t.vertical_N * t.region->centroid_W, weight += t.vertical_N;
    }
    if (a.total_vertical_N > 0) {
      a.left_pct = 100.0 * left / a.total_vertical_N;
      a.right_pct = 100.0 - a.left_pct;
      a.anterior_pct = 100.0 * front / a.total_vertical_N;
      a.posterior_pct = 100.0 - a.anterior_pct;
    }
    if (weight > 0) a.centre_of_force_W = weighted / weight, a.has_centre = true;
  }
  for (ToothForce& t : report.teeth) {
    const double total = report.arch(t.jaw).total_vertical_N;
    t.share_pct = total > 0 ? 100.0 * t.vertical_N / total : 0.0;
  }
  return report;
}

Vec3 leftDirection(const Model& model) {
  Vec3 sum[2] = {Vec3::Zero(), Vec3::Zero()};
  int count[2] = {0, 0};
  for (const SurfaceModel& sm : model.surfaces) {
    if (sm.jaw != Jaw::kLower) continue;
    for (std::size_t i = 0; i < sm.surface.nodeCount(); ++i) {
      const auto fdi = toothNumber(model.labels[labelOfAtom(sm.surface.nodeLabel(i))]);
      if (!fdi) continue;
      const int side = toothOnLeft(*fdi) ? 0 : 1;
      sum[side] += model.lower_body.X_WL0 * sm.surface.node(i);
      ++count[side];
    }
  }
  if (count[0] == 0 || count[1] == 0) return Vec3::Zero();
  return (sum[0] / count[0] - sum[1] / count[1]).normalized();
}

namespace {

// The lower teeth's loads: the working side's, its canine's, the balancing side's, the arch's.
struct SideLoads {
  double side = 0, canine = 0, other = 0, total = 0;
};

SideLoads sideLoads(const OcclusionReport& report, bool left) {
  SideLoads s;
  s.total = report.lower.total_vertical_N;
  for (const ToothForce& t : report.teeth) {
    if (t.jaw != Jaw::kLower) continue;
    const double load = std::max(0.0, t.vertical_N);
    if (toothOnLeft(t.fdi) != left) {
      s.other += load;
      continue;
    }
    s.side += load;
    if (canineTooth(t.fdi)) s.canine += load;
  }
  return s;
}

std::string kindOf(const Guidance& g, const SideLoads& s) {
  const bool canine_guides =
      std::any_of(g.guiding_teeth.begin(), g.guiding_teeth.end(), canineTooth);
  if (!g.balancing_contacts.empty()) return "balancing contact";
  if (!(s.side > 0)) return "none";
  if (s.canine >= kCanineDominance * s.side) return "canine guidance";
  if (canine_guides && g.guiding_teeth.size() >= 2) return "group function";
  return "posterior contact";
}

// The teeth that should be free (see Guidance): the balancing side's, and with canine guidance
// the working side's other teeth.
void addInterference(const OcclusionReport& report, bool left, const SideLoads& s, Guidance& g) {
  const bool canine_guidance = s.side > 0 && s.canine >= kCanineDominance * s.side;
  double free_N = 0;
  for (const ToothForce& t : report.teeth) {
    if (t.jaw != Jaw::kLower) continue;
    const bool working = toothOnLeft(t.fdi) == left;
    if (working && !(canine_guidance && !canineTooth(t.fdi))) continue;
    free_N += std::max(0.0, t.vertical_N);
    if (t.vertical_N >= kGuidingShare * s.total) g.interfering_teeth.push_back(t.fdi);
  }
  std::sort(g.interfering_teeth.begin(), g.interfering_teeth.end());
  g.interference_pct = 100.0 * free_N / s.total;
}

}  // namespace

Guidance classifyGuidance(const OcclusionReport& report, const Vec3& left_W,
                          const Vec3& displacement_W) {
  Guidance g;
  const ArchBalance& lower = report.lower;
  g.lateral_m = left_W.dot(displacement_W);
  if (!(lower.total_vertical_N > 0)) {
    g.kind = "none";
    return g;
  }
  const bool left =
      std::abs(g.lateral_m) > kExcursion_m ? g.lateral_m > 0 : lower.left_pct >= lower.right_pct;
  g.working_side = left ? "left" : "right";
  const SideLoads s = sideLoads(report, left);
  for (const ToothForce& t : report.teeth) {
    if (t.jaw != Jaw::kLower) continue;
    if (toothOnLeft(t.fdi) == left && s.side > 0 && t.vertical_N >= kGuidingShare * s.side)
      g.guiding_teeth.push_back(t.fdi);
    if (toothOnLeft(t.fdi) != left && t.vertical_N >= kGuidingShare * s.total)
      g.balancing_contacts.push_back(t.fdi);
  }
  std::sort(g.guiding_teeth.begin(), g.guiding_teeth.end());
  std::sort(g.balancing_contacts.begin(), g.balancing_contacts.end());
  g.canine_pct = s.side > 0 ? 100.0 * s.canine / s.side : 0.0;
  g.working_pct = 100.0 * s.side / s.total;
  g.balancing_pct = 100.0 * s.other / s.total;
  addInterference(report, left, s, g);
  g.kind = kindOf(g, s);
  return g;
}

Guidance guidanceAt(const OcclusionReport& report, const Vec3& left_W,
                    const Vec3& control_displacement_W) {
  const double lateral_m = left_W.dot(control_displacement_W);
  if (std::abs(lateral_m) >= kExcursion_m)
    return classifyGuidance(report, left_W, control_displacement_W);
  Guidance g;
  g.kind = "no excursion";
  g.excursion = false;
  g.lateral_m = lateral_m;
  return g;
}

}  // namespace quern
