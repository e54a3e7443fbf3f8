#include "engine/contact/contact_kernel.h"

namespace quern {

ContactKernel::ContactKernel(const Model& model) : model_(model) {
  passes_.resize(model.pairs.size());
  motion_.resize(model.pairs.size());
  for (std::size_t i = 0; i < model.pairs.size(); ++i) {
    passes_[i].resize(model.pairs[i].passes.size());
    motion_[i].resize(model.pairs[i].passes.size());
  }
}

void ContactKernel::gatherCandidates(const JawKinematics& jaw) {
  jaw_ = jaw;
  const Iso3 X_LW = jaw.X_WL.inverse();
  const Vec3& p_com_W = jaw.X_WL.translation();
  for (std::size_t i = 0; i < model_.pairs.size(); ++i) {
    const ContactPairModel& pair = model_.pairs[i];
    for (std::size_t k = 0; k < pair.passes.size(); ++k) {
      const ContactPassModel& pass = pair.passes[k];
      RelativeMotion& m = motion_[i][k];
      if (pass.slave_jaw == Jaw::kLower) {
        // Lower nodes against upper facets: the master frame is W.
        m.X_MS = jaw.X_WL;
        m.w_MS_M = jaw.w_W;
        m.v_MSo_M = jaw.v_com_W - jaw.w_W.cross(p_com_W);
      } else {
        // Upper nodes against lower facets: the master frame is L, and the world moves in it.
        m.X_MS = X_LW;
        m.w_MS_M = -(X_LW.linear() * jaw.w_W);
        m.v_MSo_M = -(X_LW.linear() * jaw.v_com_W);
      }
      quern::gatherCandidates(model_.surfaces[pass.slave_surface].surface, model_.surfaces[pass.master_surface].surface,
                              m.X_MS, model_.integrator.skin_m, passes_[i][k]);
    }
  }
}

void ContactKernel::computeContactForces() {
  const Vec3& p_com_W = jaw_.X_WL.translation();
  force_W_.setZero();
  Vec3 moment_W = Vec3::Zero();  // about the world origin
  for (std::size_t i = 0; i < model_.pairs.size(); ++i) {
    const ContactPairModel& pair = model_.pairs[i];
    for (std::size_t k = 0; k < pair.passes.size(); ++k) {
      const ContactPassModel& pass = pair.passes[k];
      const Iso3 X_WM = pass.slave_jaw == Jaw::kLower ? Iso3::Identity() : jaw_.X_WL;
      ContactPassState& state = passes_[i][k];
      quern::computeContactForces(model_.surfaces[pass.slave_surface].surface, model_.surfaces[pass.master_surface].surface,
                                  pass, pair.law, motion_[i][k], X_WM, state);
      // Chunk sums in chunk order: the same bits whatever the thread count.
      const double sign = pass.slave_jaw == Jaw::kLower ? 1.0 : -1.0;
      for (std::size_t c = 0; c < state.chunk_force_W.size(); ++c) {
        force_W_ += sign * state.chunk_force_W[c];
        moment_W += sign * state.chunk_moment_W[c];
      }
    }
  }
  torque_W_ = moment_W - p_com_W.cross(force_W_);
}

int ContactKernel::candidateRebuilds() const {
  int n = 0;
  for (const auto& pair : passes_)
    for (const ContactPassState& pass : pair) n += pass.candidates.rebuildCount();
  return n;
}

std::size_t ContactKernel::candidateCount() const {
  std::size_t n = 0;
  for (const auto& pair : passes_)
    for (const ContactPassState& pass : pair) n += pass.candidates.entries.size();
  return n;
}

std::size_t ContactKernel::activeCount() const {
  std::size_t n = 0;
  for (const auto& pair : passes_)
    for (const ContactPassState& pass : pair)
      for (const NodeContact& c : pass.results) n += c.active;
  return n;
}

}  // namespace quern
