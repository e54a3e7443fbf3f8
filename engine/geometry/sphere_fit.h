// Least-squares sphere through a point set.
//
// First the algebraic fit |p|^2 = 2 c.p + (r^2 - |c|^2), linear in (c, r^2 - |c|^2); then
// Gauss-Newton on the geometric residuals |p_i - c| - r, which is what "best sphere" means.
// The seed (Skirbutis et al. 2015, Fig. 7) fits the goat's occlusal and articular surfaces so.
#pragma once

#include <vector>

#include "engine/core/types.h"

namespace quern {

struct SphereFit {
  Vec3 centre = Vec3::Zero();
  double radius_m = 0.0;
  double rms_residual_m = 0.0;  // root mean square of |p - c| - r
  std::size_t points = 0;
  bool valid = false;  // false for fewer than 4 points or a planar set
};

SphereFit fitSphere(const std::vector<Vec3>& points);

}  // namespace quern
