#include "engine/analysis/functional_surface.h"

#include <fnmatch.h>

#include <algorithm>
#include <limits>

namespace quern {

namespace {
// A node faces the antagonist when its normal is within 60 degrees of the antagonist's inward
// normal.
constexpr double kFacing = 0.5;
}  // namespace

std::vector<Vec3> functionalNodes(const Model& model, Jaw jaw,
                                  const std::vector<std::string>& labels, double band_m,
                                  const std::string& only_pair) {
  std::vector<char> wanted(model.labels.size(), 0);
  for (std::size_t l = 0; l < model.labels.size(); ++l)
    for (const std::string& p : labels)
      wanted[l] |= fnmatch(p.c_str(), model.labels[l].c_str(), 0) == 0;
  std::vector<Vec3> points;
  const Iso3& X_WL = model.lower_body.X_WL0;
  for (const ContactPairModel& pair : model.pairs) {
    if (!only_pair.empty() && pair.name != only_pair) continue;
    const int own = jaw == Jaw::kUpper ? pair.upper_surface : pair.lower_surface;
    const int other = jaw == Jaw::kUpper ? pair.lower_surface : pair.upper_surface;
    const ContactSurface& s = model.surfaces[own].surface;
    const ContactSurface& o = model.surfaces[other].surface;
    // Own nodes to the antagonist's frame.
    const Iso3 X_OS = jaw == Jaw::kUpper ? X_WL.inverse() : X_WL;
    const Iso3 X_WS = jaw == Jaw::kUpper ? Iso3::Identity() : X_WL;
    for (std::size_t i = 0; i < s.nodeCount(); ++i) {
      if (!wanted[labelOfAtom(s.nodeLabel(i))]) continue;
      const double reach = band_m + s.nodeOffset(i) + o.maxOffset();
      const Vec3 p_O = X_OS * s.node(i);
      SurfacePoint sp = o.closestByTree(p_O, reach);
      // Deeper inside the antagonist than the reach: the gap is negative, under any band.
      if (!sp.found() && o.tree().bounds().squaredDistance(p_O) == 0.0)
        sp = o.closestByTree(p_O, std::numeric_limits<double>::infinity());
      if (!sp.found() || sp.signed_distance - s.nodeOffset(i) - sp.offset_m >= band_m) continue;
      // Only nodes whose surface faces the antagonist: not the side walls that come near it.
      const Vec3 a = X_OS.linear() * s.nodeVectorArea(i);
      if (a.dot(sp.normal) < -kFacing * a.norm()) points.push_back(X_WS * s.node(i));
    }
  }
  return points;
}

SphereFit fitFunctionalSphere(const Model& model, Jaw jaw, const std::vector<std::string>& labels,
                              double band_m, const std::string& pair) {
  return fitSphere(functionalNodes(model, jaw, labels, band_m, pair));
}

}  // namespace quern
