// A virtual T-Scan: the bite seen tooth by tooth. Teeth are the reported regions named by FDI
// number (T11 ... T48, engine/geometry/tooth_numbering.h). For each jaw, every tooth's share is its
// component along the clench axis as a percentage of that jaw's teeth together; the centre of
// force is the force-weighted mean of the teeth's contact centroids; balance splits the bite into
// left (quadrants 2, 3) and right (1, 4), anterior (incisors and canines) and posterior.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/analysis/region_report.h"

namespace quern {

struct ToothForce {
  int fdi = 0;
  Jaw jaw = Jaw::kLower;
  const RegionResult* region = nullptr;
  double vertical_N = 0;    // along the clench axis
  double share_pct = 0;     // of its jaw's teeth
};

struct ArchBalance {
  double total_vertical_N = 0;
  double left_pct = 0, right_pct = 0, anterior_pct = 0, posterior_pct = 0;
  Vec3 centre_of_force_W = Vec3::Zero();
  bool has_centre = false;
};

// Which teeth guide a lateral excursion, from the lower teeth on the working side.
struct Guidance {
  std::string working_side;           // "left" or "right"
  std::vector<int> guiding_teeth;     // FDI numbers carrying >= 10 % of the working side's load
  std::string kind;                   // "canine guidance", "group function", "posterior contact", "none"
  double canine_pct = 0;              // the working canine's part of the working side's load
};

struct OcclusionReport {
  std::vector<ToothForce> teeth;      // in region order
  ArchBalance upper, lower;
  const ArchBalance& arch(Jaw j) const { return j == Jaw::kUpper ? upper : lower; }
};

// The FDI number of a tooth region name ("T36" -> 36), if it is one.
std::optional<int> toothNumber(const std::string& region);

OcclusionReport reduceOcclusion(const Model& model, const std::vector<RegionResult>& regions);

// The working side is the side whose lower teeth carry more of the load.
Guidance classifyGuidance(const OcclusionReport& report);

}  // namespace quern
