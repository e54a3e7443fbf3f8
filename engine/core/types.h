// Basic math types. Everything inside the engine is SI (m, N, s, rad, kg).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace quern {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Tri = Eigen::Vector3i;  // vertex indices of one triangle, counter-clockwise seen from outside
// Rigid transform X_AB: maps coordinates in frame B to frame A (Drake monogram notation).
using Iso3 = Eigen::Isometry3d;

}  // namespace quern
