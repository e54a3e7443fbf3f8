// A `quern rehab` study that carves a crown free of interference along a motion (the
// functionally generated path, analysis/functional_carving.h) and checks the carved crown:
//
//   name: human_crown_46_functional
//   case: ../scenarios/human_f1_crown_46_curve.yaml   # a kinematic motion with the crown on it
//   carve:
//     tooth: T46                  # the crown's tooth (lower jaw)
//     clearance_mm: 0.02          # the gap left to the antagonists' envelope
//     min_height_mm: 1.0          # the carved surface stays this far above the crown's base
//     tolerance_mm: 0.01          # the check: no interference deeper than this at any output
//   clench:
//     scenario: ../scenarios/human_f1_crown_46_clench.yaml   # the same crown in a clench
//     min_contralateral_share_pct: 50   # the carved crown keeps this much of 36's share
#pragma once

#include <string>

#include "engine/analysis/functional_carving.h"

namespace quern::io {

struct FunctionalCrownStudy {
  std::string file;
  std::string name;
  std::string case_file;  // the motion-driven scenario with the uncarved crown
  std::string tooth;      // e.g. T46, on the lower jaw
  double clearance_m = CarvingSettings{}.clearance_m;    // (unit: m)
  double min_height_m = CarvingSettings{}.min_height_m;  // (unit: m)
  double tolerance_m = 10e-6;  // the check along the motion: the deepest interference (unit: m)
  std::string clench_file;     // the same crown in a clench
  double min_contralateral_share_pct = 50;  // of the contralateral tooth's clench share (unit: %)
};

// Whether a study file is of this kind (it has `carve`).
bool isFunctionalCrownStudy(const std::string& path);
FunctionalCrownStudy loadFunctionalCrownStudy(const std::string& path);

}  // namespace quern::io
