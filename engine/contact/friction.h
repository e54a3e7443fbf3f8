// Regularised Coulomb friction with stick: an elastic tangential spring capped by mu f_n.
//
// Each contacting node keeps an anchor a on the master (in the master's frame). With the node at
// p and the master normal n, the tangential spring stretch is u_t = (I - n n^T)(p - a) and the
// trial force f_t = -k_t u_t. If |f_t| <= mu f_n the node sticks; otherwise it slips with
// |f_t| = mu f_n and the anchor is moved so that the spring is exactly at the cap (return mapping,
// as in LS-DYNA's penalty friction). A node that leaves contact forgets its anchor.
//
// Stick is exact: a block on an incline holds still while tan(theta) <= mu (no creep, unlike a
// velocity-regularised law), and slides as soon as tan(theta) > mu.
#pragma once

#include "engine/core/types.h"

namespace quern {

struct FrictionSettings {
  double mu = 0.0;
  // Tangential stiffness relative to the node's normal stiffness.
  double stick_stiffness_ratio = 1.0;
};

struct FrictionAnchor {
  Vec3 a_M = Vec3::Zero();
  bool valid = false;
};

// Returns the tangential force on the node (in M) and updates the anchor.
inline Vec3 frictionForce(const FrictionSettings& s, double normal_stiffness_N_per_m, double f_n,
                          const Vec3& p_M, const Vec3& n_M, FrictionAnchor& anchor) {
  if (s.mu <= 0.0 || f_n <= 0.0) {
    anchor.valid = false;
    return Vec3::Zero();
  }
  if (!anchor.valid) {
    anchor.a_M = p_M;
    anchor.valid = true;
    return Vec3::Zero();
  }
  const double k_t = s.stick_stiffness_ratio * normal_stiffness_N_per_m;
  Vec3 u = p_M - anchor.a_M;
  u -= u.dot(n_M) * n_M;
  Vec3 f_t = -k_t * u;
  const double cap = s.mu * f_n;
  const double mag = f_t.norm();
  if (mag > cap) {
    f_t *= cap / mag;
    anchor.a_M = p_M + f_t / k_t;  // spring now exactly at the cap
  }
  return f_t;
}

}  // namespace quern
