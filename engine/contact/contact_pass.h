// One pass of node-to-surface contact: the nodes of a slave surface against the facets of a
// master surface on the other jaw. Two-way contact runs two passes with the roles swapped.
#pragma once

#include <array>
#include <vector>

#include "engine/collision/candidate_list.h"
#include "engine/collision/contact_surface.h"
#include "engine/contact/contact_tangent.h"
#include "engine/contact/friction.h"
#include "engine/contact/penalty.h"
#include "engine/core/jaw.h"
#include "engine/model/contact_law.h"
#include "engine/model/contact_pair.h"

namespace quern {

// What one candidate node does this step.
struct NodeContact {
  bool active = false;
  double penetration_m = 0;
  double normal_force_N = 0;
  double stiffness_N_per_m = 0;
  double area_m2 = 0;       // area the node presents along the contact normal
  Vec3 f_W = Vec3::Zero();  // total force on the slave node, world frame
  Vec3 p_W = Vec3::Zero();  // slave node position, world frame
  Vec3 n_W = Vec3::Zero();  // master outward normal, world frame
  bool sticking = false;
  int slave_atom = -1;  // labels of the two sides in contact (atom ids)
  int master_atom = -1;
};

// How the closest triangles were found.
struct PassCounters {
  int walk_fallbacks = 0;  // walks that did not settle and used the BVH
  long walks = 0;          // neighbourhood searches
  long shortcuts = 0;      // evaluations of the last triangle alone (NeighbourhoodBound)
  PassCounters& operator+=(const PassCounters& o) {
    walk_fallbacks += o.walk_fallbacks, walks += o.walks, shortcuts += o.shortcuts;
    return *this;
  }
};

// Whether an evaluation writes every candidate's NodeContact or only the chunk sums. Per-node
// records are only read at output steps; leaving them out of the other steps saves most of the
// step's memory traffic.
enum class ContactDetail { kPerNode, kSumsOnly };

// Which friction anchors an evaluation starts from and where it leaves the updated ones. The
// explicit path updates the accepted anchors in place; an implicit step evaluates trial states
// from the accepted anchors (or, in its second stage, from the first stage's) and keeps the trial
// anchors only once the state is accepted.
enum class FrictionHistory { kAccepted, kStage, kTrial };

struct ContactEvaluation {
  ContactDetail detail = ContactDetail::kPerNode;
  bool tangent = false;  // also sum the wrench's Jacobian (contact_tangent.h)
  FrictionHistory from = FrictionHistory::kAccepted;
  FrictionHistory to = FrictionHistory::kAccepted;
};

struct ContactPassState {
  CandidateList candidates;
  std::vector<FrictionAnchor> anchors;  // accepted; parallel to candidates.entries
  std::vector<FrictionAnchor> stage_anchors, trial_anchors;  // likewise, see FrictionHistory
  std::vector<NodeContact> results;  // parallel to candidates.entries; set by kPerNode evaluations
  // Sums over each fixed chunk of kParallelChunk entries (force on the slave nodes and its moment
  // about the world origin, and with a tangent its Jacobian sums), added up in chunk order: the
  // same bits for any thread count.
  std::vector<Vec3> chunk_force_W, chunk_moment_W;
  std::vector<TangentSums> chunk_tangent;
  std::vector<double> chunk_max_penetration_m;  // deepest node of each chunk (a bolus' strain)
  bool crushed = false;   // an elastic-foundation layer that gave way (the Simulation's latch)
  PassCounters searches;  // since the start
  // The slave-in-master pose at which each history was written. A trial evaluation anchors a node
  // that had no anchor where the node was at its history's pose (the start of the step), so an
  // implicit step or a load step counts the whole increment's tangential motion, as backward
  // Euler does; the explicit path anchors at first contact.
  std::array<Iso3, 3> history_X_MS{Iso3::Identity(), Iso3::Identity(), Iso3::Identity()};

  std::vector<FrictionAnchor>& history(FrictionHistory h) {
    return h == FrictionHistory::kAccepted ? anchors
           : h == FrictionHistory::kStage  ? stage_anchors
                                           : trial_anchors;
  }
};

// The gap past both offsets between a slave node and its closest point on the master (negative:
// penetration). An open (one-sided) master touches only over its faces and interior edges, and
// only down to its layer depth: elsewhere the gap is infinite.
inline double contactGap(const ContactSurface& slave, int node, const ContactSurface& master,
                         const SurfacePoint& sp) {
  const double gap = sp.signed_distance - slave.nodeOffset(node) - sp.offset_m;
  if (master.open() && (sp.on_boundary || -gap > master.maxDepth_m()))
    return std::numeric_limits<double>::infinity();
  return gap;
}

// Rebuilds the candidate list if the motion since its build reached the skin (keeping the
// friction anchors of nodes that stay listed).
void gatherCandidates(const ContactSurface& slave, const ContactSurface& master, const Iso3& X_MS,
                      double skin_m, ContactPassState& state);

// Sizes the per-chunk sums for one evaluation of the candidate list; returns the chunk count.
int beginEvaluation(ContactPassState& state, const ContactEvaluation& evaluation);
// Evaluates the due candidates of one chunk at the current relative motion and writes the chunk's
// sums (and, with kPerNode, its NodeContacts). Chunks touch disjoint entries: any number may run
// at once. X_WM maps master to world.
PassCounters evaluateChunk(const ContactSurface& slave, const ContactSurface& master,
                           const ContactPassModel& pass, const ContactLaw& law,
                           const RelativeMotion& motion, const Iso3& X_WM,
                           const ContactEvaluation& evaluation, ContactPassState& state, int chunk);

// One pass alone, chunk by chunk, with per-node results (the ContactKernel evaluates all passes'
// chunks in one parallel loop).
void computeContactForces(const ContactSurface& slave, const ContactSurface& master,
                          const ContactPassModel& pass, const ContactLaw& law,
                          const RelativeMotion& motion, const Iso3& X_WM, ContactPassState& state);

}  // namespace quern
