// The changing state of a run (MuJoCo's mjData) and the step that advances it.
//
// One step, in order (docs/architecture.md has a section per stage):
//   driveMotion()           kinematic mode: the jaw put at the motion's pose
//                           (engine/model/motion_model.h)
//   gatherCandidates()      rebuild the contact candidate lists if the jaw moved by the skin
//   settleTeeth()           each mobile tooth in equilibrium on its PDL (mobile_teeth.h)
//   computeContactForces()  exact node-to-facet penalty contact with offsets and friction
//   updateBoluses()         latch each bolus' capture and crushing
//   applySprings()          pre-strained clench springs
//   applyMuscles()          the muscles' wrench at their activations
//   applyGuide()            guided mode: the spring-damper toward the motion's pose
//   applyLoads()            control-node force laws, gravity, mass-proportional damping
//   record()                hand the consistent state at t_n to the observer (output steps only)
//   integrate()             advance the lower jaw: Bullet by dt under the summed wrench
//                           (explicit), one error-controlled TR-BDF2 step (implicit), or to the
//                           equilibrium of the next load step (quasi_static); the kinematic
//                           mode only advances the time, by dt
//   advanceActivations()    each muscle's activation at t_n+1 (activation_track.h)
// The implicit integrators evaluate the force elements (model_forces.h) at trial states inside
// integrate(); the stages above give the accepted state's forces to the observer. Activations
// are a function of time alone (activation_track.h): trial states see those of their own time.
#pragma once

#include <memory>
#include <stdexcept>
#include <vector>

#include "engine/contact/contact_kernel.h"
#include "engine/dynamics/activation_track.h"
#include "engine/dynamics/implicit_integrator.h"
#include "engine/dynamics/mobile_teeth.h"
#include "engine/dynamics/musculature.h"
#include "engine/dynamics/quasi_static_solver.h"
#include "engine/dynamics/rigid_body.h"
#include "engine/model/model.h"

namespace quern {

class Simulation;

// The lower jaw moved faster than any jaw can: the run has become unstable.
class InstabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void observe(const Simulation& sim) = 0;
  // After each accepted step of the implicit integrator or load step of the quasi-static solver.
  virtual void stepTaken(const Simulation&, const StepRecord&) {}
};

struct AppliedForces {
  Vec3 contact_F_W = Vec3::Zero();  // on the lower jaw
  Vec3 contact_T_W = Vec3::Zero();  // about its centre of mass
  std::vector<Vec3> spring_F_W;     // per spring, on the lower jaw
  std::vector<Vec3> load_F_W;       // per point load
  Wrench muscles;                   // all muscles together (torque about the centre of mass)
  Vec3 guide_F_W = Vec3::Zero();    // the motion guide's, at the centre of mass (guided mode)
  Vec3 guide_T_W = Vec3::Zero();    // about the centre of mass
  Vec3 total_F_W = Vec3::Zero();
  Vec3 total_T_W = Vec3::Zero();
};

// A bolus' state: captured when it first carries its capture force, crushed (latched) when its
// most compressed node first passes the crushing strain.
struct BolusState {
  Vec3 F_W = Vec3::Zero();  // on the lower jaw, this step
  double max_penetration_m = 0.0;
  double captured_s = -1.0;  // -1: not yet
  double crushed_s = -1.0;
  bool captured() const { return captured_s >= 0.0; }
  bool crushed() const { return crushed_s >= 0.0; }
};

class Simulation {
 public:
  explicit Simulation(const Model& model, StepObserver* observer = nullptr);

  void step();
  // Evaluates the forces at the current state and records it without advancing (the last output).
  void finish();
  void setVelocity(const Vec3& v_W, const Vec3& w_W);

  const Model& model() const { return model_; }
  IntegratorKind integrator() const { return model_.integrator.kind; }
  long stepIndex() const { return step_; }
  double time_s() const;
  bool done() const;
  Iso3 X_WL() const { return explicit_ ? body_.pose() : state_.X_WL; }
  Vec3 linearVelocity_W() const { return explicit_ ? body_.linearVelocity() : state_.v_com_W; }
  Vec3 angularVelocity_W() const { return explicit_ ? body_.angularVelocity() : state_.w_W; }
  Mat3 inertia_W() const { return explicit_ ? body_.inertiaWorld() : state_.I_W; }
  // The times the implicit integrators stop at and record (outputs, phase ends, load steps).
  const std::vector<double>& stopTimes() const { return stops_; }
  const AppliedForces& forces() const { return forces_; }
  // [pair][pass]
  const std::vector<std::vector<ContactPassState>>& passStates() const {
    return contact_.passStates();
  }

  double kineticEnergy_J() const;
  double springEnergy_J() const;
  // Penalty potential sum k delta^2 / 2 over active nodes (the frictionless, undamped part).
  double contactEnergy_J() const;
  int candidateRebuilds() const { return contact_.candidateRebuilds(); }
  // Per muscle of model().musculature, in order (empty without muscles).
  const std::vector<double>& activations() const { return activation_; }
  double excitation(std::size_t muscle) const;
  const std::vector<MuscleOutput>& muscleOutputs() const { return muscle_out_; }
  // Per bolus of model().boluses.
  const std::vector<BolusState>& boluses() const { return bolus_; }
  // The deflections of model().mobile_teeth on their PDL.
  const MobileTeeth& mobileTeeth() const { return teeth_; }

 private:
  void driveMotion();
  void gatherCandidates();
  void settleTeeth();
  void computeContactForces();
  bool contactStands() const;  // the last evaluation at the accepted state serves this step
  void updateBoluses();
  void applySprings();
  void applyMuscles();
  void applyGuide();
  void applyLoads();
  void record();
  void integrate();
  void integrateImplicit();
  void integrateQuasiStatic();
  void checkSpeed() const;
  void advanceActivations();
  bool outputStep() const;  // the observer sees this step
  double clenchScale() const;

  const Model& model_;
  const bool explicit_;
  RigidBody body_;
  StepObserver* observer_;
  ContactKernel contact_;
  MobileTeeth teeth_;
  AppliedForces forces_;
  std::unique_ptr<ActivationTrack> activation_track_;
  std::vector<double> activation_;  // at time_s()
  std::vector<MuscleOutput> muscle_out_;
  std::vector<BolusState> bolus_;
  long step_ = 0;
  double reach_m_ = 0;  // the farthest point of the jaw's surfaces from its centre of mass
  // Implicit and quasi-static: the state, the force elements, the solver, the stops.
  JawState state_;
  ForceSum elements_;
  std::unique_ptr<ImplicitIntegrator> implicit_;
  std::unique_ptr<QuasiStaticSolver> quasi_static_;
  double clench_ramp_end_s_ = 0;
  std::vector<double> stops_;
  std::size_t next_stop_ = 0;
  bool contact_current_ = false;  // the kernel's last evaluation was at the accepted state
};

}  // namespace quern
