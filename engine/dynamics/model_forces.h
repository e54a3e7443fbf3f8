// The force elements of a Model, for the implicit integrator and the quasi-static solver: contact
// (the Simulation's kernel), each clench spring, each point load, gravity and mass-proportional
// damping, in the order the explicit path sums them (Simulation::applyLoads).
//
// Jacobians (engine/core/wrench.h, pointWrenchJacobian for a force f at a body point):
//   clench spring  f = k (p_FN + s e - p_N)   df/dp = -k I
//   point load     f = f(t)                   df/dp = 0 (its torque still turns with the lever arm)
//   gravity        m g at the centre of mass  none
//   guide          motion/motion_guide.h (guided mode; its target moves with the trial time)
//   muscles        musculature.h (each muscle's force along its path at the insertion), at the
//                  activations of the trial state's time (activation_track.h)
//   damping        F = -alpha m v, T = -alpha I_W w:
//                  dF/dv = -alpha m I, dT/dw = -alpha I_W,
//                  dT/dtheta = alpha ([I_W w]x - I_W [w]x)   (I_W turns with the body)
#pragma once

#include <memory>

#include "engine/dynamics/activation_track.h"
#include "engine/dynamics/force_element.h"
#include "engine/dynamics/mobile_teeth.h"
#include "engine/model/model.h"

namespace quern {

// The contact kernel as a force element: trial states from the accepted (or stage) friction
// anchors, wrench sums only.
class ContactElement : public ForceElement {
 public:
  // With teeth: each mobile tooth settled on its PDL before the kernel's evaluation, and the
  // Jacobian with the teeth condensed out (mobile_teeth.h).
  explicit ContactElement(ContactKernel& kernel, MobileTeeth* teeth = nullptr)
      : kernel_(kernel), teeth_(teeth) {}
  Wrench evaluate(const JawState& s, WrenchJacobian* J) override;
  void keepStage() override;
  void accept() override;
  void reject() override { base_ = FrictionHistory::kAccepted; }

 private:
  ContactKernel& kernel_;
  MobileTeeth* teeth_;
  FrictionHistory base_ = FrictionHistory::kAccepted;
};

// The pre-strain factor of the clench springs at t: 1, or t / ramp_end_s up to 1 while a
// quasi-static run ramps the clench over its first phase (ramp_end_s > 0).
double clenchScale(double ramp_end_s, double t_s);

// Every force element of the model; clench_ramp_end_s as for clenchScale; the muscles at the
// activations of `activations` at each trial state's time, when the model has muscles; the
// contact with `teeth` settled, when the model has mobile teeth.
ForceSum modelForces(const Model& model, ContactKernel& kernel, double clench_ramp_end_s,
                     ActivationTrack* activations = nullptr, MobileTeeth* teeth = nullptr);

}  // namespace quern
