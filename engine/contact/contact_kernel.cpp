#include "engine/contact/contact_kernel.h"

#include <algorithm>

#include "engine/core/parallel.h"

namespace quern {

ContactKernel::ContactKernel(const Model& model)
    : model_(model),
      X_LS_(model.surfaces.size(), Iso3::Identity()),
      moved_(model.surfaces.size(), 0) {
  passes_.resize(model.pairs.size());
  motion_.resize(model.pairs.size());
  for (std::size_t i = 0; i < model.pairs.size(); ++i) {
    passes_[i].resize(model.pairs[i].passes.size());
    motion_[i].resize(model.pairs[i].passes.size());
  }
}

bool ContactKernel::inFilter(const ContactPassModel& pass, int only_surface) {
  return only_surface < 0 || pass.slave_surface == only_surface ||
         pass.master_surface == only_surface;
}

void ContactKernel::gatherCandidates(const JawKinematics& jaw, int only_surface) {
  jaw_ = jaw;
  const Vec3& p_com_W = jaw.X_WL.translation();
  for (std::size_t i = 0; i < model_.pairs.size(); ++i) {
    const ContactPairModel& pair = model_.pairs[i];
    for (std::size_t k = 0; k < pair.passes.size(); ++k) {
      const ContactPassModel& pass = pair.passes[k];
      if (!inFilter(pass, only_surface)) continue;
      RelativeMotion& m = motion_[i][k];
      // The lower surface's frame S in W: L itself, or a displaced mobile tooth's, whose small
      // motion relative to L is quasi-static (it moves with the jaw's velocity).
      const int lower = pass.slave_jaw == Jaw::kLower ? pass.slave_surface : pass.master_surface;
      const bool moved = moved_[lower] != 0;
      const Iso3 X_WS = moved ? Iso3(jaw.X_WL * X_LS_[lower]) : jaw.X_WL;
      if (pass.slave_jaw == Jaw::kLower) {
        // Lower nodes against upper facets: the master frame is W.
        m.X_MS = X_WS;
        m.w_MS_M = jaw.w_W;
        m.v_MSo_M = jaw.v_com_W - jaw.w_W.cross(p_com_W);
      } else {
        // Upper nodes against lower facets: the master frame is S, and the world moves in it
        // (with the jaw's material point at S's origin).
        const Iso3 X_SW = X_WS.inverse();
        const Vec3 v_So_W =
            moved ? Vec3(jaw.v_com_W + jaw.w_W.cross(X_WS.translation() - p_com_W)) : jaw.v_com_W;
        m.X_MS = X_SW;
        m.w_MS_M = -(X_SW.linear() * jaw.w_W);
        m.v_MSo_M = -(X_SW.linear() * v_So_W);
      }
      quern::gatherCandidates(model_.surfaces[pass.slave_surface].surface,
                              model_.surfaces[pass.master_surface].surface, m.X_MS,
                              model_.integrator.skin_m, passes_[i][k]);
      if (!gathered_) passes_[i][k].history_X_MS.fill(m.X_MS);
    }
  }
  gathered_ = true;
}

void ContactKernel::computeContactForces(const ContactEvaluation& evaluation, int only_surface) {
  // Every chunk of every pass in one parallel loop: one fork and one join per step, and a
  // thread that runs while the other waits for a core takes the remaining chunks.
  tasks_.clear();
  std::size_t entries = 0;
  for (std::size_t i = 0; i < model_.pairs.size(); ++i)
    for (std::size_t k = 0; k < model_.pairs[i].passes.size(); ++k) {
      if (!inFilter(model_.pairs[i].passes[k], only_surface)) continue;
      const int chunks = beginEvaluation(passes_[i][k], evaluation);
      passes_[i][k].history_X_MS[static_cast<int>(evaluation.to)] = motion_[i][k].X_MS;
      for (int c = 0; c < chunks; ++c)
        tasks_.push_back({static_cast<int>(i), static_cast<int>(k), c, {}});
      entries += passes_[i][k].candidates.entries.size();
    }
  const int n = static_cast<int>(tasks_.size());
  const bool parallel = entries > static_cast<std::size_t>(kParallelMinimum);
#pragma omp parallel for schedule(dynamic, 1) if (parallel)
  for (int t = 0; t < n; ++t) {
    Task& task = tasks_[t];
    const ContactPairModel& pair = model_.pairs[task.pair];
    const ContactPassModel& pass = pair.passes[task.pass];
    const Iso3 X_WM = pass.slave_jaw == Jaw::kLower ? Iso3::Identity()
                      : moved_[pass.master_surface] ? Iso3(jaw_.X_WL * X_LS_[pass.master_surface])
                                                    : jaw_.X_WL;
    task.searches = evaluateChunk(model_.surfaces[pass.slave_surface].surface,
                                  model_.surfaces[pass.master_surface].surface, pass, pair.law,
                                  motion_[task.pair][task.pass], X_WM, evaluation,
                                  passes_[task.pair][task.pass], task.chunk);
  }
  // Chunk sums in task order: the same bits whatever the thread count.
  const Vec3& p_com_W = jaw_.X_WL.translation();
  force_W_.setZero();
  Vec3 moment_W = Vec3::Zero();  // about the world origin
  tangent_.clear();
  for (const Task& task : tasks_) {
    const ContactPassModel& pass = model_.pairs[task.pair].passes[task.pass];
    ContactPassState& state = passes_[task.pair][task.pass];
    const double sign = pass.slave_jaw == Jaw::kLower ? 1.0 : -1.0;
    force_W_ += sign * state.chunk_force_W[task.chunk];
    moment_W += sign * state.chunk_moment_W[task.chunk];
    state.searches += task.searches;
    if (!evaluation.tangent) continue;
    const TangentSums& t = state.chunk_tangent[task.chunk];
    tangent_.K0 += t.K0;
    tangent_.D0 += t.D0;
    const bool lower = pass.slave_jaw == Jaw::kLower;
    (lower ? tangent_.P_lower : tangent_.P_upper) += sign * t.pf;
    (lower ? tangent_.F_lower : tangent_.F_upper) += sign * state.chunk_force_W[task.chunk];
  }
  torque_W_ = moment_W - p_com_W.cross(force_W_);
}

void ContactKernel::keepFriction(FrictionHistory from, FrictionHistory to) {
  for (auto& pair : passes_)
    for (ContactPassState& pass : pair) {
      std::swap(pass.history(from), pass.history(to));
      std::swap(pass.history_X_MS[static_cast<int>(from)], pass.history_X_MS[static_cast<int>(to)]);
    }
}

Vec3 ContactKernel::pairForce_W(int pair) const {
  Vec3 f = Vec3::Zero();
  for (std::size_t k = 0; k < passes_[pair].size(); ++k) {
    const double sign = model_.pairs[pair].passes[k].slave_jaw == Jaw::kLower ? 1.0 : -1.0;
    for (const Vec3& c : passes_[pair][k].chunk_force_W) f += sign * c;
  }
  return f;
}

double ContactKernel::pairMaxPenetration_m(int pair) const {
  double d = 0.0;
  for (const ContactPassState& pass : passes_[pair])
    for (double c : pass.chunk_max_penetration_m) d = std::max(d, c);
  return d;
}

void ContactKernel::markCrushed(int pair) {
  for (ContactPassState& pass : passes_[pair]) pass.crushed = true;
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
