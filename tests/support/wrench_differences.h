// Central differences of a wrench against the lower jaw's pose and velocity: what the analytic
// 6x6 Jacobians of a force element (engine/core/wrench.h, WrenchJacobian) are checked against.
// Pose coordinates are a translation and a rotation vector applied in world; velocities the
// linear and the angular one, as the implicit integrators perturb them.
#pragma once

#include <Eigen/Geometry>

#include "engine/core/types.h"
#include "engine/core/wrench.h"

namespace quern::testing {

// X moved by dq: dq.head<3>() added to the translation, the rotation by the vector dq.tail<3>()
// applied before X's own (in world).
inline Iso3 perturbed(const Iso3& X, const Vec6& dq) {
  Iso3 Y = X;
  Y.translation() += dq.head<3>();
  const Vec3 th = dq.tail<3>();
  if (th.norm() > 0) Y.linear() = Eigen::AngleAxisd(th.norm(), th.normalized()) * X.linear();
  return Y;
}

struct WrenchDifferences {
  Mat6 dw_dq, dw_du;
};

// wrench(Y, v, w) returns the Vec6 wrench at pose Y and velocities v, w; each column of the
// result is the central difference over a step of h in one coordinate.
template <class WrenchAt>
WrenchDifferences wrenchDifferences(const WrenchAt& wrench, const Iso3& X, const Vec3& v,
                                    const Vec3& w, double h) {
  WrenchDifferences d;
  for (int j = 0; j < 6; ++j) {
    Vec6 e = Vec6::Zero();
    e[j] = h;
    d.dw_dq.col(j) = (wrench(perturbed(X, e), v, w) - wrench(perturbed(X, -e), v, w)) / (2 * h);
    const Vec3 dv = e.head<3>(), dw = e.tail<3>();
    d.dw_du.col(j) = (wrench(X, v + dv, w + dw) - wrench(X, v - dv, w - dw)) / (2 * h);
  }
  return d;
}

}  // namespace quern::testing
