#include "engine/dynamics/mobile_teeth.h"

namespace quern {

namespace {

// The columns of S (mobile_teeth.h) for the tooth at q, in W.
Mat63 perturbationBasis(const MobileToothModel& t, const Iso3& X_WL, const Vec3& q) {
  const Mat3& R_WL = X_WL.linear();
  const Vec3 e = R_WL * t.e_L, a = R_WL * t.a_L, b = R_WL * t.b_L;
  const Vec3 c_W = X_WL * (t.c_L + q.x() * t.e_L);  // the centre moves with the intrusion
  const Vec3 C_minus_c = X_WL.translation() - c_W;
  Mat63 S = Mat63::Zero();
  S.block<3, 1>(0, 0) = e;
  S.block<3, 1>(0, 1) = a.cross(C_minus_c);
  S.block<3, 1>(3, 1) = a;
  S.block<3, 1>(0, 2) = b.cross(C_minus_c);
  S.block<3, 1>(3, 2) = b;
  return S;
}

}  // namespace

MobileTeeth::MobileTeeth(const Model& model)
    : teeth_(model.mobile_teeth), state_(model.mobile_teeth.size()) {}

void MobileTeeth::solve(ContactKernel& kernel, const JawKinematics& jaw, FrictionHistory from) {
  const ContactEvaluation own{ContactDetail::kSumsOnly, true, from, FrictionHistory::kTrial};
  for (std::size_t i = 0; i < teeth_.size(); ++i) {
    const MobileToothModel& t = teeth_[i];
    ToothState& st = state_[i];
    const ToothContactFn contact = [&](const Vec3& q) {
      kernel.setSurfacePose(t.surface, t.X_LT(q));
      kernel.gatherCandidates(jaw, t.surface);
      kernel.computeContactForces(own, t.surface);
      Eigen::Matrix<double, 6, 1> w;
      w << kernel.force_W(), kernel.torque_W();
      st.K = kernel.jacobian().dw_dq;
      st.S = perturbationBasis(t, jaw.X_WL, q);
      return ToothContact{st.S.transpose() * w, st.S.transpose() * st.K * st.S};
    };
    const ToothEquilibrium eq = solveToothEquilibrium(t.pdl, contact, st.q);
    if (!eq.converged) ++unconverged_;
    st.q = eq.q;
    st.dR_dq = eq.dR_dq;
    // The last evaluation was at eq.q unless the line search ended the solve: put it there.
    kernel.setSurfacePose(t.surface, t.X_LT(st.q));
    kernel.gatherCandidates(jaw, t.surface);
  }
}

void MobileTeeth::condense(WrenchJacobian& J) const {
  for (const ToothState& st : state_) {
    const Mat63 KS = st.K * st.S;
    J.dw_dq = condensedJacobian(J.dw_dq, KS, st.S.transpose() * st.K, st.dR_dq);
  }
}

}  // namespace quern
