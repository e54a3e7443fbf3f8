// Reduction of a system of forces to its central axis (Skirbutis et al. 2015, Materials and
// methods). Forces F_i at points r_i are equivalent to
//   F = sum F_i,   M = sum r_i x F_i   (about the origin O).
// M splits into a part along F and a part across it:
//   M_c = (M.F) F / |F|^2,   M_p = M - M_c,
// and the point of action on the central axis nearest to O is
//   r = (|M_p| / |F|) (F x M) / |F x M|  =  (F x M) / |F|^2.
// About any point on the central axis the system is F plus the couple M_c parallel to F (a
// wrench); M.F and M_c do not depend on the choice of O, r does. With F = 0 the system is a pure
// couple M (no action point); with F x M = 0 the axis passes through O.
#pragma once

#include "engine/core/types.h"

namespace quern {

enum class ResultantKind { kNone, kForce, kCouple };

struct CentralAxis {
  ResultantKind kind = ResultantKind::kNone;
  Vec3 F = Vec3::Zero();
  Vec3 M_O = Vec3::Zero();  // about the origin
  Vec3 M_c = Vec3::Zero();  // along F
  Vec3 M_p = Vec3::Zero();  // across F
  Vec3 r = Vec3::Zero();    // action point: the foot of the perpendicular from O (kForce only)
  double pitch_m = 0;       // |M_c| / |F| signed by M.F
};

// force_scale_N: below force_scale_N * 1e-12 the force counts as zero (pure couple or nothing).
CentralAxis reduceToCentralAxis(const Vec3& F, const Vec3& M_O, double force_scale_N = 1.0);

}  // namespace quern
