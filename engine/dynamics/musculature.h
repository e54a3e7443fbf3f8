// The muscles of a compiled model and the wrench they put on the lower jaw together.
//
// The Model holds its muscles through a pointer to this struct (model/model.h declares it only:
// the model folder precedes dynamics). The sum is a pure function of the activations and the jaw's
// state, so the explicit step applies its wrench and an implicit integrator can wrap it as a force
// element with its 6x6 Jacobian (core/wrench.h):
//   w = sum_m w_m(a_m, q, u),   dw/dq = sum_m dw_m/dq,   dw/du = sum_m dw_m/du
// (muscle_path.h gives each muscle's terms; the activations are given, activation_track.h).
#pragma once

#include <vector>

#include "engine/dynamics/muscle.h"

namespace quern {

struct Musculature {
  std::vector<Muscle> muscles;
};

// The muscles' summed wrench on the lower jaw (torque about its centre of mass). With `J`, its
// Jacobian; with `each`, every muscle's own output, in order.
Wrench musclesWrench(const Musculature& m, const std::vector<double>& activations, const Iso3& X_WL,
                     const Vec3& v_com_W, const Vec3& w_W, WrenchJacobian* J = nullptr,
                     std::vector<MuscleOutput>* each = nullptr);

}  // namespace quern
