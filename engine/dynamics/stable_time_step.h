// Critical time step of explicit (semi-implicit Euler) stepping of one rigid body on springs.
//
// Linearised about the current pose, the body's 6 degrees of freedom obey M q'' + C q' + K q = 0,
// with M = diag(m I, I_W) and K assembled from every active spring: a spring of stiffness k along
// unit n at r (from the centre of mass) adds k J^T J with J = [n^T, (r x n)^T]. The stiffest mode
// has omega_max^2 = lambda_max(M^-1 K) (generalised symmetric eigenproblem, Eigen). Symplectic
// Euler is stable for omega dt <= 2 (sqrt(1 + zeta^2) - zeta), zeta = alpha / (2 omega) for the
// mass-proportional damping alpha; measured on this machine: 137 us at 0.2 kg under 300 N of
// tooth contact, close to 2 sqrt(m / (N k)) (../shared/notes/contact-kernel-findings.md).
#pragma once

#include <vector>

#include "engine/core/types.h"

namespace quern {

struct LinearSpring {
  Vec3 p_W;  // point of attachment on the body
  Vec3 n_W;  // direction (unit); ignored for an isotropic spring
  double stiffness_N_per_m;
  bool isotropic;  // acts in all three directions (clench springs, sticking friction + normal)
};

struct StableStep {
  double omega_max_rad_per_s = 0.0;
  double critical_dt_s = std::numeric_limits<double>::infinity();
  std::size_t springs = 0;
};

StableStep estimateStableStep(double mass_kg, const Mat3& inertia_W, const Vec3& p_com_W,
                              const std::vector<LinearSpring>& springs, double mass_damping_per_s);

}  // namespace quern

namespace quern {

class Simulation;
struct Model;

// From the contacts active now, the clench springs and sticking friction.
StableStep estimateStableStep(const Simulation& sim);
// Before a run: every node within the candidate skin at the initial pose counts as active, which
// over-estimates the stiffness and so under-estimates the critical step.
StableStep estimateInitialStableStep(const Model& model);

}  // namespace quern
