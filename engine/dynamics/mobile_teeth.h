// The model's mobile teeth at the jaw's state: each tooth's deflection q solved so that it is in
// equilibrium on its PDL (mobile_tooth.h has the design), and the jaw's wrench Jacobian with the
// teeth condensed out.
//
// Tooth i's contact wrench w_i = (F, T about the centre of mass C) depends on the pose of its
// surface only. A deflection dq moves every point x of the tooth by
//   e d(delta) + dtheta x (x - c) = [e d(delta) + dtheta x (C - c)] + dtheta x (x - C),
// the jaw-pose perturbation (dp_C, dtheta) = S dq with the columns of S
//   (e; 0),  (a x (C - c); a),  (b x (C - c); b),
// and the generalised force Q = (F . e, M_c . a, M_c . b), M_c = T + (C - c) x F, is S^T w. So
//   dQ/dq = S^T K_i S,  dR/dx = S^T K_i,  dw/dq = K_i S,
// K_i = dw_i/dx the tooth's passes' tangent (contact_tangent.h). Left out of K_i S: the lever
// arm's change about the fixed C (|F| against the contact stiffness times a tooth's size), and
// the tooth's own velocity in the damping; the residual stays exact, so Newton pays at most an
// iteration for them.
#pragma once

#include <vector>

#include "engine/contact/contact_kernel.h"
#include "engine/dynamics/mobile_tooth.h"
#include "engine/model/model.h"

namespace quern {

class MobileTeeth {
 public:
  explicit MobileTeeth(const Model& model);

  bool empty() const { return teeth_.empty(); }
  // Solves each mobile tooth at the jaw's kinematics, warm-started from its last q, in model
  // order, and leaves its surface displaced in the kernel: the next whole evaluation from the
  // same friction history `from` gives the jaw the contact wrench at the displaced teeth. The
  // teeth's own evaluations write the trial friction history only.
  void solve(ContactKernel& kernel, const JawKinematics& jaw, FrictionHistory from);
  // J (the kernel's whole tangent at the solved teeth) minus each tooth's K S (dR/dq)^-1 S^T K.
  void condense(WrenchJacobian& J) const;

  // Per tooth of model.mobile_teeth: the deflection (delta, theta_a, theta_b) (unit: m, rad).
  const Vec3& q(std::size_t tooth) const { return state_[tooth].q; }
  // Solves that ended at the iteration limit (their q kept) since the start.
  long unconvergedSolves() const { return unconverged_; }

 private:
  struct ToothState {
    Vec3 q = Vec3::Zero();
    Mat6 K = Mat6::Zero();    // the tooth's dw/dx at q
    Mat63 S = Mat63::Zero();  // dq to the jaw-pose perturbation
    Mat3 dR_dq = Mat3::Identity();
  };
  const std::vector<MobileToothModel>& teeth_;
  std::vector<ToothState> state_;
  long unconverged_ = 0;
};

}  // namespace quern
