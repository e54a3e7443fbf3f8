#include "engine/dynamics/stable_time_step.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace quern {

StableStep estimateStableStep(double mass_kg, const Mat3& inertia_W, const Vec3& p_com_W,
                              const std::vector<LinearSpring>& springs, double alpha) {
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  Mat6 K = Mat6::Zero();
  auto add = [&](const Vec3& r, const Vec3& n, double k) {
    Vec6 J;
    J << n, r.cross(n);
    K += k * J * J.transpose();
  };
  for (const LinearSpring& s : springs) {
    const Vec3 r = s.p_W - p_com_W;
    if (s.isotropic) {
      for (int i = 0; i < 3; ++i) add(r, Vec3::Unit(i), s.stiffness_N_per_m);
    } else {
      add(r, s.n_W, s.stiffness_N_per_m);
    }
  }
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = mass_kg * Mat3::Identity();
  M.bottomRightCorner<3, 3>() = inertia_W;
  StableStep out;
  out.springs = springs.size();
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> solver(K, M);
  const double lambda = solver.eigenvalues().maxCoeff();
  if (!(lambda > 0.0)) return out;
  out.omega_max_rad_per_s = std::sqrt(lambda);
  const double zeta = alpha / (2.0 * out.omega_max_rad_per_s);
  out.critical_dt_s = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / out.omega_max_rad_per_s;
  return out;
}

}  // namespace quern

#include "engine/dynamics/simulation.h"

namespace quern {

namespace {

void addSprings(const Model& model, const Iso3& X_WL, std::vector<LinearSpring>& springs) {
  for (const ClenchSpring& s : model.springs)
    springs.push_back({X_WL * s.p_LN, s.axis_W, s.stiffness_N_per_m, true});
}

}  // namespace

StableStep estimateStableStep(const Simulation& sim) {
  const Model& model = sim.model();
  const Iso3 X_WL = sim.X_WL();
  std::vector<LinearSpring> springs;
  addSprings(model, X_WL, springs);
  for (std::size_t i = 0; i < model.pairs.size(); ++i) {
    const ContactLaw& law = model.pairs[i].law;
    for (const ContactPassState& pass : sim.passStates()[i])
      for (const NodeContact& c : pass.results) {
        if (!c.active) continue;
        if (c.sticking)
          springs.push_back(
              {c.p_W, c.n_W,
               c.stiffness_N_per_m * std::max(1.0, law.friction.stick_stiffness_ratio), true});
        else
          springs.push_back({c.p_W, c.n_W, c.stiffness_N_per_m, false});
      }
  }
  const Mat3 I_W = sim.inertia_W();
  return estimateStableStep(model.lower_body.mass_kg, I_W, X_WL.translation(), springs,
                            model.integrator.mass_damping_per_s);
}

StableStep estimateInitialStableStep(const Model& model) {
  const Iso3& X_WL = model.lower_body.X_WL0;
  std::vector<LinearSpring> springs;
  addSprings(model, X_WL, springs);
  for (const ContactPairModel& pair : model.pairs) {
    for (const ContactPassModel& pass : pair.passes) {
      const ContactSurface& slave = model.surfaces[pass.slave_surface].surface;
      const ContactSurface& master = model.surfaces[pass.master_surface].surface;
      const Iso3 X_MS = pass.slave_jaw == Jaw::kLower ? X_WL : X_WL.inverse();
      const Iso3 X_WM = pass.slave_jaw == Jaw::kLower ? Iso3::Identity() : X_WL;
      CandidateList list;
      list.rebuild(slave, master, X_MS, model.integrator.skin_m);
      const bool friction = pair.law.friction.mu > 0;
      for (const CandidateList::Entry& e : list.entries) {
        const Vec3 p_M = X_MS * slave.node(e.node);
        const SurfacePoint sp = master.closestByTree(p_M, std::numeric_limits<double>::infinity());
        const double area =
            std::max(0.0, -(X_MS.linear() * slave.nodeVectorArea(e.node)).dot(sp.normal));
        const double depth = std::max(0.0, -contactGap(slave, e.node, master, sp));
        const double k = nodeTangentStiffness(pair.law.penalty, area, pass.pressure_share, depth);
        springs.push_back(
            {X_WM * p_M, X_WM.linear() * sp.normal,
             friction ? k * std::max(1.0, pair.law.friction.stick_stiffness_ratio) : k, friction});
      }
    }
  }
  const Mat3 R = X_WL.linear();
  const Mat3 I_W = R * model.lower_body.principal_inertia_kg_m2.asDiagonal() * R.transpose();
  return estimateStableStep(model.lower_body.mass_kg, I_W, X_WL.translation(), springs,
                            model.integrator.mass_damping_per_s);
}

}  // namespace quern
