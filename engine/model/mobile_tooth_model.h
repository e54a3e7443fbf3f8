// A lower tooth that moves on its periodontal ligament (dynamics/mobile_tooth.h has the design).
//
// Frames and points, all in the lower jaw's body frame L at q = 0:
//   e_L  the root's axis, unit, pointing apically (into the socket): intrusion delta > 0 along it;
//   a_L, b_L  unit axes across the root (e, a, b right-handed): tipping theta_a, theta_b about
//   them; c_L  the centre of resistance: mid-root, half the root length apical of the crown's
//   cervical
//        end (the crown vertex farthest along e). The root is a cylinder (pdl_law.h) whose PDL
//        resists tipping symmetrically about its middle, so that is where a force moves the tooth
//        without tipping it; the meshes hold crowns only, so the root is placed by its length.
// The tooth's small rigid motion relative to L: p -> c + R(theta)(p - c) + delta e,
// R(theta) the rotation by the vector theta_a a + theta_b b.
#pragma once

#include <string>

#include "engine/core/types.h"
#include "engine/model/pdl_settings.h"

namespace quern {

struct MobileToothModel {
  int fdi = 0;
  std::string region;  // its label, "T46"
  int surface = -1;    // its own contact surface in Model::surfaces
  Vec3 c_L = Vec3::Zero();
  Vec3 e_L = -Vec3::UnitY();
  Vec3 a_L = Vec3::UnitX();
  Vec3 b_L = Vec3::UnitZ();
  PdlSettings pdl;

  // The tooth's pose in L at deflection q = (delta, theta_a, theta_b).
  Iso3 X_LT(const Vec3& q) const {
    const Vec3 theta = q.y() * a_L + q.z() * b_L;
    const double angle = theta.norm();
    Iso3 X = Iso3::Identity();
    if (angle > 0) X.linear() = Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix();
    X.translation() = c_L - X.linear() * c_L + q.x() * e_L;
    return X;
  }
};

}  // namespace quern
