#include "engine/io/model_mobile_teeth.h"

#include <algorithm>

#include "engine/core/error.h"
#include "engine/dynamics/tooth_roots.h"
#include "engine/geometry/long_axis.h"
#include "engine/geometry/tooth_numbering.h"

namespace quern::io {

namespace {

bool hasLowerPart(const PartSet& parts, const std::string& label) {
  return std::any_of(parts.parts.begin(), parts.parts.end(),
                     [&](const Part& p) { return p.jaw == Jaw::kLower && p.region == label; });
}

const EditSettings* implantOn(const Scenario& s, const std::string& label) {
  for (const EditSettings& e : s.edits)
    if (e.implant && e.jaw == Jaw::kLower && e.region == label) return &e;
  return nullptr;
}

}  // namespace

std::vector<std::string> mobileToothLabels(const Scenario& s, const PartSet& parts,
                                           std::vector<std::string>& warnings) {
  const TeethSettings& t = s.teeth;
  std::vector<int> fdi = t.mobile;
  if (t.all_mobile)
    for (const Part& p : parts.parts) {
      const auto n = toothNumber(p.region);
      if (p.jaw != Jaw::kLower || !n || std::count(fdi.begin(), fdi.end(), *n)) continue;
      if (implantOn(s, p.region))
        warnings.push_back("teeth.mobile: all leaves " + p.region +
                           " rigid: it carries an implant, fixed to the bone");
      else
        fdi.push_back(*n);
    }
  std::sort(fdi.begin(), fdi.end());
  fdi.erase(std::unique(fdi.begin(), fdi.end()), fdi.end());
  std::vector<std::string> labels;
  for (int n : fdi) {
    const std::string label = "T" + std::to_string(n);
    if (const EditSettings* e = implantOn(s, label))
      throw InputError(t.at.file, "teeth.mobile", t.at.line,
                       "tooth " + std::to_string(n) + " carries an implant (" + e->file + ":" +
                           std::to_string(e->line) +
                           "), fixed rigidly to the bone: it cannot move on a PDL");
    if (!hasLowerPart(parts, label))
      throw InputError(t.at.file, "teeth.mobile", t.at.line,
                       "no lower tooth " + std::to_string(n) +
                           " in the geometry (removed, or not numbered: region: fdi)");
    labels.push_back(label);
  }
  return labels;
}

MobileToothModel mobileToothModel(const Scenario& s, const PartSet& parts, const std::string& label,
                                  int surface, const Iso3& X_LW) {
  std::vector<Vec3> crown_L;
  for (const Part& p : parts.parts)
    if (p.jaw == Jaw::kLower && p.region == label)
      for (const Vec3& v : p.mesh_W.vertices) crown_L.push_back(X_LW * v);
  MobileToothModel t;
  t.region = label;
  t.fdi = *toothNumber(label);
  t.surface = surface;
  t.pdl = lowerToothPdl(t.fdi, s.teeth.pdl);
  // The root's axis: the crown's principal axis nearest the clench axis (upward, occlusal for a
  // lower tooth), pointing away from it.
  const Vec3 up_L = X_LW.linear() * s.clench_axis_W;
  const Vec3 occlusal_L = principalAxisNearest(crown_L, up_L);
  t.e_L = -occlusal_L;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : crown_L) centroid += v;
  centroid /= static_cast<double>(crown_L.size());
  double cervical = 0;  // the crown's farthest reach along the root axis
  for (const Vec3& v : crown_L) cervical = std::max(cervical, (v - centroid).dot(t.e_L));
  t.c_L = centroid + (cervical + 0.5 * t.pdl.root_length_m) * t.e_L;
  // Across the root: a from the body axis least aligned with it, b = e x a.
  Vec3 seed = Vec3::UnitX();
  for (const Vec3& axis : {Vec3(Vec3::UnitY()), Vec3(Vec3::UnitZ())})
    if (std::abs(axis.dot(t.e_L)) < std::abs(seed.dot(t.e_L))) seed = axis;
  t.a_L = t.e_L.cross(seed).normalized();
  t.b_L = t.e_L.cross(t.a_L);
  return t;
}

}  // namespace quern::io
