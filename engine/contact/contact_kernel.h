// All contact passes of a model at one pose: candidate gathering, exact node-to-facet queries,
// penalty and friction forces, and their sum as a wrench on the lower jaw. The Simulation drives
// it once per step; the benchmarks drive it along a prescribed path.
#pragma once

#include <vector>

#include "engine/contact/contact_pass.h"
#include "engine/model/model.h"

namespace quern {

struct JawKinematics {
  Iso3 X_WL = Iso3::Identity();  // lower jaw body frame (centre of mass) in world
  Vec3 v_com_W = Vec3::Zero();
  Vec3 w_W = Vec3::Zero();
};

class ContactKernel {
 public:
  explicit ContactKernel(const Model& model);

  // Rebuilds the candidate lists of the passes whose skin the jaw has moved through; with
  // only_surface >= 0, of that surface's passes alone.
  void gatherCandidates(const JawKinematics& jaw, int only_surface = -1);
  // Evaluates every due candidate at the pose given to gatherCandidates. The passes' per-node
  // results describe this pose only after a kPerNode evaluation. With only_surface >= 0 only
  // that surface's passes are evaluated, and the wrench and tangent are theirs alone.
  void computeContactForces(const ContactEvaluation& evaluation, int only_surface = -1);
  // A lower surface's pose in L (a mobile tooth displaced on its PDL, mobile_tooth_model.h);
  // identity unless set. Takes effect at the next gatherCandidates.
  void setSurfacePose(int surface, const Iso3& X_LS) {
    X_LS_[surface] = X_LS;
    moved_[surface] = 1;
  }
  void computeContactForces(ContactDetail detail = ContactDetail::kPerNode) {
    computeContactForces(ContactEvaluation{detail});
  }
  // Makes the anchors last written to `from` the history `to` (kTrial to kAccepted: the evaluated
  // state is accepted; kTrial to kStage: a stage's state is the next evaluations' start).
  void keepFriction(FrictionHistory from, FrictionHistory to);

  const Vec3& force_W() const { return force_W_; }    // on the lower jaw
  const Vec3& torque_W() const { return torque_W_; }  // about its centre of mass
  // dw/dq and dw/du of (force_W, torque_W), after an evaluation with a tangent.
  WrenchJacobian jacobian() const { return tangent_.aboutCentre(jaw_.X_WL.translation()); }
  // [pair][pass]
  const std::vector<std::vector<ContactPassState>>& passStates() const { return passes_; }
  // One pair's force on the lower jaw and its deepest node, from the last evaluation's chunk sums.
  Vec3 pairForce_W(int pair) const;
  double pairMaxPenetration_m(int pair) const;
  // The pair's elastic-foundation layer has given way from now on (a crushed bolus).
  void markCrushed(int pair);
  int candidateRebuilds() const;
  std::size_t candidateCount() const;
  std::size_t activeCount() const;

 private:
  const Model& model_;
  JawKinematics jaw_;
  std::vector<std::vector<ContactPassState>> passes_;
  std::vector<std::vector<RelativeMotion>> motion_;
  std::vector<Iso3> X_LS_;   // per surface: its pose in L (identity: fixed to the jaw)
  std::vector<char> moved_;  // per surface: X_LS_ was set (else L's own expressions, bit for bit)
  static bool inFilter(const ContactPassModel& pass, int only_surface);
  struct Task {
    int pair, pass, chunk;
    PassCounters searches;
  };
  std::vector<Task> tasks_;  // this step's chunks of all passes
  Vec3 force_W_ = Vec3::Zero();
  Vec3 torque_W_ = Vec3::Zero();
  ContactTangent tangent_;
  bool gathered_ = false;
};

}  // namespace quern
