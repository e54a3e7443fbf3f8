// The lower jaw as a rigid body: its mass, principal inertia and initial pose (dynamics/rigid_body
// builds the Bullet body from it).
#pragma once

#include "engine/core/types.h"

namespace quern {

struct RigidBodySettings {
  double mass_kg = 1.0;
  Vec3 principal_inertia_kg_m2 = Vec3::Ones();  // about the centre of mass, body axes
  Iso3 X_WL0 = Iso3::Identity();                // initial pose: centre of mass, principal axes
};

}  // namespace quern
