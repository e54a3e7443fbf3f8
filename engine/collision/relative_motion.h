// Pose and velocity of a slave surface's frame S relative to a master surface's frame M.
#pragma once

#include "engine/core/types.h"

namespace quern {

struct RelativeMotion {
  Iso3 X_MS = Iso3::Identity();  // slave frame in master frame
  Vec3 w_MS_M = Vec3::Zero();    // angular velocity of S in M, expressed in M
  Vec3 v_MSo_M = Vec3::Zero();   // velocity of the slave material point at M's origin, in M

  // Velocity relative to M of the slave material point now at p_M.
  Vec3 velocityAt(const Vec3& p_M) const { return v_MSo_M + w_MS_M.cross(p_M); }
};

// Upper bound on |X_a p - X_b p| over all p within the sphere (centre, radius) in the slave frame.
double motionBound(const Iso3& X_a, const Iso3& X_b, const Vec3& centre, double radius);

}  // namespace quern
