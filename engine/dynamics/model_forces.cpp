#include "engine/dynamics/model_forces.h"

#include <algorithm>

#include "engine/dynamics/musculature.h"

namespace quern {

Wrench ContactElement::evaluate(const JawState& s, WrenchJacobian* J) {
  kernel_.gatherCandidates(s);
  if (teeth_) teeth_->solve(kernel_, s, base_);
  kernel_.computeContactForces(
      {ContactDetail::kSumsOnly, J != nullptr, base_, FrictionHistory::kTrial});
  if (J) *J = kernel_.jacobian();
  if (J && teeth_) teeth_->condense(*J);
  return {kernel_.force_W(), kernel_.torque_W()};
}

void ContactElement::keepStage() {
  kernel_.keepFriction(FrictionHistory::kTrial, FrictionHistory::kStage);
  base_ = FrictionHistory::kStage;
}

void ContactElement::accept() {
  kernel_.keepFriction(FrictionHistory::kTrial, FrictionHistory::kAccepted);
  base_ = FrictionHistory::kAccepted;
}

double clenchScale(double ramp_end_s, double t_s) {
  return ramp_end_s > 0.0 ? std::min(1.0, t_s / ramp_end_s) : 1.0;
}

namespace {

class SpringElement : public ForceElement {
 public:
  SpringElement(const ClenchSpring& spring, double ramp_end_s)
      : spring_(spring), ramp_end_s_(ramp_end_s) {}
  Wrench evaluate(const JawState& s, WrenchJacobian* J) override {
    const Vec3 r_W = s.X_WL.linear() * spring_.p_LN;
    const Vec3 f_W = spring_.force_W(s.X_WL, clenchScale(ramp_end_s_, s.t_s));
    if (J)
      *J = pointWrenchJacobian(r_W, f_W, -spring_.stiffness_N_per_m * Mat3::Identity(),
                               Mat3::Zero(), s.w_W);
    return pointWrench(r_W, f_W);
  }

 private:
  const ClenchSpring& spring_;
  double ramp_end_s_;
};

class PointLoadElement : public ForceElement {
 public:
  explicit PointLoadElement(const PointLoad& load) : load_(load) {}
  Wrench evaluate(const JawState& s, WrenchJacobian* J) override {
    const Vec3 r_W = s.X_WL.linear() * load_.p_LN;
    const Vec3 f_W = load_.at(s.t_s);
    if (J) *J = pointWrenchJacobian(r_W, f_W, Mat3::Zero(), Mat3::Zero(), s.w_W);
    return pointWrench(r_W, f_W);
  }

 private:
  const PointLoad& load_;
};

class GravityElement : public ForceElement {
 public:
  explicit GravityElement(const Vec3& weight_N) : weight_N_(weight_N) {}
  Wrench evaluate(const JawState&, WrenchJacobian* J) override {
    if (J) *J = WrenchJacobian{};
    return {weight_N_, Vec3::Zero()};
  }

 private:
  Vec3 weight_N_;
};

class MassDampingElement : public ForceElement {
 public:
  MassDampingElement(double mass_kg, double alpha_per_s) : m_(mass_kg), alpha_(alpha_per_s) {}
  Wrench evaluate(const JawState& s, WrenchJacobian* J) override {
    const Vec3 L_W = s.I_W * s.w_W;
    if (J) {
      *J = WrenchJacobian{};
      J->dw_du.block<3, 3>(0, 0) = -alpha_ * m_ * Mat3::Identity();
      J->dw_du.block<3, 3>(3, 3) = -alpha_ * s.I_W;
      J->dw_dq.block<3, 3>(3, 3) = alpha_ * (skew(L_W) - s.I_W * skew(s.w_W));
    }
    return {-(alpha_ * m_ * s.v_com_W), -(alpha_ * L_W)};
  }

 private:
  double m_, alpha_;
};

// The muscles at the activations of the trial state's time: a stage ending at t sees the
// activations the explicit reference has at t.
class MuscleElement : public ForceElement {
 public:
  MuscleElement(const Musculature& m, ActivationTrack& activations)
      : m_(m), activations_(activations) {}
  Wrench evaluate(const JawState& s, WrenchJacobian* J) override {
    return musclesWrench(m_, activations_.at(s.t_s), s.X_WL, s.v_com_W, s.w_W, J);
  }

 private:
  const Musculature& m_;
  ActivationTrack& activations_;
};

// Guided mode: the spring-damper toward the motion's pose at the trial state's time.
class GuideElement : public ForceElement {
 public:
  explicit GuideElement(const MotionModel& motion) : motion_(motion) {}
  Wrench evaluate(const JawState& s, WrenchJacobian* J) override {
    const MotionState target = motion_.target(s.t_s);
    const MotionState jaw{s.X_WL, s.v_com_W, s.w_W};
    if (J) *J = guideWrenchJacobian(motion_.guide, target, jaw);
    return guideWrench(motion_.guide, target, jaw);
  }

 private:
  const MotionModel& motion_;
};

}  // namespace

ForceSum modelForces(const Model& model, ContactKernel& kernel, double clench_ramp_end_s,
                     ActivationTrack* activations, MobileTeeth* teeth) {
  ForceSum sum;
  sum.add(std::make_unique<ContactElement>(kernel, teeth));
  for (const ClenchSpring& s : model.springs)
    sum.add(std::make_unique<SpringElement>(s, clench_ramp_end_s));
  for (const PointLoad& l : model.loads) sum.add(std::make_unique<PointLoadElement>(l));
  if (model.motion.mode == MotionModel::Mode::kGuided)
    sum.add(std::make_unique<GuideElement>(model.motion));
  if (model.musculature && activations)
    sum.add(std::make_unique<MuscleElement>(*model.musculature, *activations));
  const double m = model.lower_body.mass_kg;
  if (model.integrator.gravity_W != Vec3::Zero())
    sum.add(std::make_unique<GravityElement>(m * model.integrator.gravity_W));
  if (model.integrator.mass_damping_per_s > 0.0)
    sum.add(std::make_unique<MassDampingElement>(m, model.integrator.mass_damping_per_s));
  return sum;
}

}  // namespace quern
