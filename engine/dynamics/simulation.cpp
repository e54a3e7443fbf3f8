#include "engine/dynamics/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "engine/dynamics/model_forces.h"
#include "engine/dynamics/stop_times.h"

namespace quern {

namespace {

// Six significant digits, in any magnitude (std::to_string prints 1e-7 as 0.000000).
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

Simulation::Simulation(const Model& model, StepObserver* observer)
    : model_(model),
      // The kinematic mode integrates nothing: it steps the time by dt, as the explicit path.
      explicit_(model.integrator.kind == IntegratorKind::kExplicit ||
                model.motion.mode == MotionModel::Mode::kKinematic),
      body_(model.lower_body),
      observer_(observer),
      contact_(model),
      teeth_(model) {
  forces_.spring_F_W.resize(model.springs.size());
  forces_.load_F_W.resize(model.loads.size());
  if (model.musculature) {
    // Activations start at the excitation's value at t = 0: a muscle excited from the start is
    // in its steady state, one ramped up starts relaxed.
    activation_track_ =
        std::make_unique<ActivationTrack>(*model.musculature, model.integrator.dt_s);
    activation_ = activation_track_->atStep(0);
  }
  bolus_.resize(model.boluses.size());
  for (const SurfaceModel& s : model_.surfaces)
    if (s.jaw == Jaw::kLower)
      reach_m_ = std::max(reach_m_, s.surface.boundCentre().norm() + s.surface.boundRadius_m());
  if (explicit_) return;
  const IntegratorSettings& in = model.integrator;
  state_.X_WL = model.lower_body.X_WL0;
  state_.I_W = inertiaWorld(state_.X_WL, model.lower_body.principal_inertia_kg_m2);
  const double reach = reach_m_ > 0 ? reach_m_ : 1.0;
  if (in.kind == IntegratorKind::kImplicit) {
    implicit_ = std::make_unique<ImplicitIntegrator>(
        in.implicit, in.newton,
        RigidInertia{model.lower_body.mass_kg, model.lower_body.principal_inertia_kg_m2}, reach);
  } else {
    const double alpha = in.quasi_static.stabilization_per_s > 0
                             ? in.quasi_static.stabilization_per_s
                             : in.mass_damping_per_s;
    quasi_static_ = std::make_unique<QuasiStaticSolver>(
        in.quasi_static, in.newton,
        RigidInertia{model.lower_body.mass_kg, model.lower_body.principal_inertia_kg_m2}, reach,
        alpha);
    if (in.quasi_static.ramp_clench)
      clench_ramp_end_s_ = model.phases.empty() ? in.duration_s : model.phases.front().end_s;
  }
  elements_ = modelForces(model, contact_, clench_ramp_end_s_, activation_track_.get(),
                          teeth_.empty() ? nullptr : &teeth_);
  stops_ = quern::stopTimes(model);
}

void Simulation::setVelocity(const Vec3& v_W, const Vec3& w_W) {
  body_.setVelocity(v_W, w_W);
  state_.v_com_W = v_W;
  state_.w_W = w_W;
  contact_current_ = false;
}

double Simulation::time_s() const {
  return explicit_ ? static_cast<double>(step_) * model_.integrator.dt_s : state_.t_s;
}

bool Simulation::done() const {
  return explicit_ ? step_ >= model_.integrator.stepCount() : next_stop_ >= stops_.size();
}

double Simulation::clenchScale() const {
  return quern::clenchScale(clench_ramp_end_s_, time_s());
}

void Simulation::step() {
  driveMotion();
  gatherCandidates();
  settleTeeth();
  computeContactForces();
  updateBoluses();
  applySprings();
  applyMuscles();
  applyGuide();
  applyLoads();
  record();
  integrate();
  advanceActivations();
}

void Simulation::finish() {
  driveMotion();
  gatherCandidates();
  settleTeeth();
  computeContactForces();
  updateBoluses();
  applySprings();
  applyMuscles();
  applyGuide();
  applyLoads();
  record();
}

void Simulation::driveMotion() {
  if (model_.motion.mode != MotionModel::Mode::kKinematic) return;
  const MotionState target = model_.motion.target(time_s());
  body_.setState(target.X_WL, target.v_W, target.w_W);
}

// The implicit integrators' last evaluation was at the accepted state: its sums stand unless the
// observer wants this step's per-node records.
bool Simulation::contactStands() const {
  return contact_current_ && observer_ && !outputStep();
}

void Simulation::gatherCandidates() {
  if (contactStands()) return;
  contact_.gatherCandidates({X_WL(), linearVelocity_W(), angularVelocity_W()});
}

void Simulation::settleTeeth() {
  if (teeth_.empty() || contactStands()) return;
  teeth_.solve(contact_, {X_WL(), linearVelocity_W(), angularVelocity_W()},
               FrictionHistory::kAccepted);
}

void Simulation::computeContactForces() {
  // Per-node contact records are read only by the observer, at its output steps; without an
  // observer the caller may read them after any step. The implicit integrators evaluate from
  // the accepted friction anchors and keep them.
  const bool per_node = !observer_ || outputStep();
  if (!(contact_current_ && !per_node)) {
    const FrictionHistory to = explicit_ ? FrictionHistory::kAccepted : FrictionHistory::kTrial;
    contact_.computeContactForces({per_node ? ContactDetail::kPerNode : ContactDetail::kSumsOnly,
                                   false, FrictionHistory::kAccepted, to});
  }
  forces_.contact_F_W = contact_.force_W();
  forces_.contact_T_W = contact_.torque_W();
}

// A bolus is captured once it carries this much: a real touch, not the rounding of a start pose
// that separates the teeth to within a micrometre.
constexpr double kBolusCapture_N = 1.0;

void Simulation::updateBoluses() {
  for (std::size_t i = 0; i < bolus_.size(); ++i) {
    const BolusModel& b = model_.boluses[i];
    BolusState& st = bolus_[i];
    st.F_W = contact_.pairForce_W(b.pair);
    st.max_penetration_m = contact_.pairMaxPenetration_m(b.pair);
    if (!st.captured() && st.F_W.norm() >= kBolusCapture_N) st.captured_s = time_s();
    // Latched: from the next step on the whole layer keeps only its residual pressure.
    if (!st.crushed() && st.max_penetration_m > b.crushDepth_m()) {
      st.crushed_s = time_s();
      contact_.markCrushed(b.pair);
    }
  }
}

void Simulation::applyMuscles() {
  if (!model_.musculature) return;
  // The jaw's state of the integrator in use (Bullet's body stays at the start pose unless
  // the run is explicit).
  forces_.muscles = musclesWrench(*model_.musculature, activation_, X_WL(), linearVelocity_W(),
                                  angularVelocity_W(), nullptr, &muscle_out_);
}

void Simulation::advanceActivations() {
  if (!model_.musculature) return;
  const double t = time_s();
  activation_ = explicit_ ? activation_track_->atStep(step_) : activation_track_->at(t);
  activation_track_->release(t);
}

double Simulation::excitation(std::size_t muscle) const {
  return excitationAt(model_.musculature->muscles.at(muscle).excitation, time_s());
}

void Simulation::applySprings() {
  const Iso3 X_WL = this->X_WL();
  const double scale = clenchScale();
  for (std::size_t i = 0; i < model_.springs.size(); ++i)
    forces_.spring_F_W[i] = model_.springs[i].force_W(X_WL, scale);
}

void Simulation::applyGuide() {
  if (model_.motion.mode != MotionModel::Mode::kGuided) return;
  const Wrench w = guideWrench(model_.motion.guide, model_.motion.target(time_s()),
                               {X_WL(), linearVelocity_W(), angularVelocity_W()});
  forces_.guide_F_W = w.F_W;
  forces_.guide_T_W = w.T_W;
}

void Simulation::applyLoads() {
  const Iso3 X_WL = this->X_WL();
  const Vec3& p_com_W = X_WL.translation();
  const double t = time_s();
  for (std::size_t i = 0; i < model_.loads.size(); ++i) forces_.load_F_W[i] = model_.loads[i].at(t);

  Vec3 F = forces_.contact_F_W + forces_.muscles.F_W;
  Vec3 T = forces_.contact_T_W + forces_.muscles.T_W;
  if (model_.motion.mode == MotionModel::Mode::kGuided) {
    F += forces_.guide_F_W;
    T += forces_.guide_T_W;
  }
  for (std::size_t i = 0; i < model_.springs.size(); ++i) {
    F += forces_.spring_F_W[i];
    T += (X_WL * model_.springs[i].p_LN - p_com_W).cross(forces_.spring_F_W[i]);
  }
  for (std::size_t i = 0; i < model_.loads.size(); ++i) {
    F += forces_.load_F_W[i];
    T += (X_WL * model_.loads[i].p_LN - p_com_W).cross(forces_.load_F_W[i]);
  }
  const double m = model_.lower_body.mass_kg;
  F += m * model_.integrator.gravity_W;
  const double alpha = model_.integrator.mass_damping_per_s;
  if (alpha > 0.0) {
    F -= alpha * m * linearVelocity_W();
    T -= alpha * (inertia_W() * angularVelocity_W());
  }
  forces_.total_F_W = F;
  forces_.total_T_W = T;
}

void Simulation::record() {
  if (observer_ && outputStep()) observer_->observe(*this);
}

bool Simulation::outputStep() const {
  if (!explicit_) return step_ == 0 || (next_stop_ > 0 && stops_[next_stop_ - 1] == state_.t_s);
  return step_ % model_.integrator.stepsPerOutput() == 0 || done();
}

void Simulation::integrate() {
  if (model_.motion.mode == MotionModel::Mode::kKinematic) {
    ++step_;  // the next step's pose comes from the motion
    return;
  }
  switch (model_.integrator.kind) {
    case IntegratorKind::kExplicit:
      body_.step(model_.integrator.dt_s, forces_.total_F_W, forces_.total_T_W);
      break;
    case IntegratorKind::kImplicit:
      integrateImplicit();
      break;
    case IntegratorKind::kQuasiStatic:
      integrateQuasiStatic();
      break;
  }
  ++step_;
  checkSpeed();
}

void Simulation::integrateImplicit() {
  const double t_stop = stops_[next_stop_];
  const StepRecord r =
      implicit_->advance(state_, {forces_.total_F_W, forces_.total_T_W}, t_stop, elements_);
  if (!r.converged)
    throw InstabilityError("the implicit step did not converge at t = " + number(state_.t_s) +
                           " s even at the smallest step (" +
                           number(model_.integrator.implicit.dt_min_s) +
                           " s): the residual stayed at " + number(r.residual_N) +
                           " N (a residual that stalls where friction turns from slip to stick "
                           "may be accepted with time.newton.stall_tolerance)");
  if (state_.t_s == t_stop) ++next_stop_;
  contact_current_ = true;
  if (observer_) observer_->stepTaken(*this, r);
}

void Simulation::integrateQuasiStatic() {
  const double t_stop = stops_[next_stop_];
  const StepRecord r = quasi_static_->advance(state_, t_stop, elements_);
  if (!r.converged) {
    // Where equilibrium is lost (friction starts to slip, the jaw snaps over a cusp) the solver
    // follows an overdamped motion whose force alpha M dq/dt weakens as a run is stretched in
    // time: the goat's stroke at 2 s instead of 0.4 s fails here with alpha unchanged and runs,
    // to within 0.01 pp of the 0.4 s shares, with alpha five times as large.
    const QuasiStaticSettings& qs = model_.integrator.quasi_static;
    const double alpha =
        qs.stabilization_per_s > 0 ? qs.stabilization_per_s : model_.integrator.mass_damping_per_s;
    throw InstabilityError(
        "no static equilibrium found at t = " + number(t_stop) + " s (load step from " +
        number(state_.t_s) + " s, residual " + number(r.residual_N) +
        " N): the loads may exceed what contact, friction and springs can hold, the load step "
        "may be too large (time.quasi_static.load_steps), or the stabilising force that carries "
        "the jaw where equilibrium is lost too weak for the run's pace (alpha = " +
        number(alpha) +
        " /s, time.quasi_static.stabilization_per_s; it acts on dq/dt, so a run stretched in "
        "time needs alpha scaled with it)");
  }
  state_.t_s = t_stop;  // exactly, whatever the bisections' sums
  ++next_stop_;
  contact_current_ = true;
  if (observer_) observer_->stepTaken(*this, r);
}

void Simulation::checkSpeed() const {
  // The fastest point of the jaw's parts, bounded by the centre's speed plus |w| times their reach.
  const double speed = linearVelocity_W().norm() + angularVelocity_W().norm() * reach_m_;
  if (!std::isfinite(speed) || speed > model_.integrator.max_speed_m_per_s)
    throw InstabilityError(
        "the run became unstable at t = " + std::to_string(time_s()) +
        " s (the lower jaw moves at " + std::to_string(speed) + " m/s, beyond " +
        std::to_string(model_.integrator.max_speed_m_per_s) +
        " m/s): the time step is too long for the contact stiffness; compare time.dt_s with the "
        "critical step that 'quern info' reports");
}

double Simulation::kineticEnergy_J() const {
  const Vec3 v = linearVelocity_W();
  const Vec3 w = angularVelocity_W();
  return 0.5 * model_.lower_body.mass_kg * v.squaredNorm() + 0.5 * w.dot(inertia_W() * w);
}

double Simulation::springEnergy_J() const {
  const Iso3 X_WL = this->X_WL();
  double e = 0;
  for (const ClenchSpring& s : model_.springs) e += s.energy_J(X_WL);
  return e;
}

double Simulation::contactEnergy_J() const {
  double e = 0;
  for (const auto& pair : contact_.passStates())
    for (const ContactPassState& pass : pair)
      for (const NodeContact& c : pass.results)
        if (c.active) e += 0.5 * c.stiffness_N_per_m * c.penetration_m * c.penetration_m;
  return e;
}

}  // namespace quern
