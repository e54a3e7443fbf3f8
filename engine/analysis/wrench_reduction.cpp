#include "engine/analysis/wrench_reduction.h"

#include "engine/core/tolerances.h"

namespace quern {

CentralAxis reduceToCentralAxis(const Vec3& F, const Vec3& M_O, double force_scale_N) {
  CentralAxis a;
  a.F = F;
  a.M_O = M_O;
  const double zero_force = tol::kForce_N * force_scale_N;
  const double f2 = F.squaredNorm();
  if (f2 <= zero_force * zero_force) {
    // A couple is a moment with no force; it is zero below the force floor times a metre.
    a.kind = M_O.norm() > zero_force * 1.0 ? ResultantKind::kCouple : ResultantKind::kNone;
    a.F.setZero();
    a.M_p = M_O;
    return a;
  }
  a.kind = ResultantKind::kForce;
  a.M_c = (M_O.dot(F) / f2) * F;
  a.M_p = M_O - a.M_c;
  a.r = F.cross(M_O) / f2;
  a.pitch_m = M_O.dot(F) / f2;
  return a;
}

}  // namespace quern
