// Static equilibrium of the lower jaw under its force elements (springs, loads, contact, later
// muscles), by Newton's method with load stepping: no mass, no damping, no velocity.
//
// Each phase is cut into N load steps; at the load step ending at t the pose q solves
//   w(q, 0, t) = 0
// starting from the previous equilibrium, with J = -dw/dq from the elements' Jacobians
// (newton_solver.h; torque rows over the jaw's reach). Time is the load parameter: the loads
// follow their laws in t, and the clench springs' pre-strain may ramp over the first phase
// (integrator_settings.h). Friction is path-dependent stick/slip over the load steps: each step
// evaluates the return mapping from the anchors of the last equilibrium (friction.h), a node
// that comes into contact is anchored where it was at that equilibrium, and the anchors move on
// only when the step has converged.
//
// Where equilibrium is lost (a limit point: the jaw snaps over a cusp), a load step from t_0 to t
// that does not converge is solved again with the stabilising force of an overdamped motion,
//   w(q, 0, t) - alpha M (q - q_0) / (t - t_0) = 0,   M = diag(m I, I_W),
// backward Euler of alpha M dq/dt = w (Abaqus/Standard's automatic stabilisation follows the same
// idea with a viscous force). Its size is reported. The next steps stay stabilised while that
// force exceeds the stall tolerance (the jaw still moves); below it the step is a static
// equilibrium within tolerance, and the solver returns to plain statics. A stabilised step that
// still fails is split in two (at most max_bisections times), which also stiffens it.
#pragma once

#include "engine/dynamics/force_element.h"
#include "engine/dynamics/implicit_integrator.h"
#include "engine/dynamics/step_record.h"
#include "engine/model/integrator_settings.h"

namespace quern {

class QuasiStaticSolver {
 public:
  // reach_m: the largest distance of the jaw's surfaces from its centre of mass; alpha_per_s the
  // stabilisation's rate (settings.stabilization_per_s, or the scenario's mass damping).
  QuasiStaticSolver(const QuasiStaticSettings& settings, const NewtonSettings& newton,
                    const RigidInertia& inertia, double reach_m, double alpha_per_s);

  // The equilibrium at t_s from the one in `state` (which it replaces when it converges).
  StepRecord advance(JawState& state, double t_s, ForceSum& forces);

 private:
  bool solve(JawState& state, double t_s, bool stabilize, ForceSum& forces,
             StepRecord& record) const;
  bool bisect(JawState& state, double t_s, int depth, ForceSum& forces, StepRecord& record);

  QuasiStaticSettings settings_;
  NewtonSettings newton_;
  RigidInertia inertia_;
  double reach_m_;
  double alpha_per_s_;
  bool moving_ = false;  // the last step needed a stabilising force above the stall tolerance
};

}  // namespace quern
