// Unit tests of engine/dynamics/model_forces: each force element's Jacobian against central
// differences of its wrench, and the elements' sum against the Simulation's own stages.
#include "engine/dynamics/model_forces.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/dynamics/simulation.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"
#include "tests/support/run_scenario.h"

namespace quern {
namespace {

using testing::IsNearVec;

// A model with no contact and some of: two clench springs, a point load, gravity and mass damping.
enum Parts { kSprings = 1, kLoad = 2, kGravity = 4, kDamping = 8, kAll = 15 };
Model bodyModel(const Iso3& X_WL0, int parts = kAll) {
  Model m;
  m.lower_body.mass_kg = 0.2;
  m.lower_body.principal_inertia_kg_m2 = Vec3(1e-4, 2e-4, 3e-4);
  m.lower_body.X_WL0 = X_WL0;
  m.X_LW0 = X_WL0.inverse();
  ClenchSpringSettings a;
  a.name = "NC";
  a.p_WN0 = X_WL0 * Vec3(0.02, -0.01, 0.005);
  a.axis_W = Vec3(0.1, 1, 0).normalized();
  ClenchSpringSettings b = a;
  b.name = "NR";
  b.p_WN0 = X_WL0 * Vec3(-0.03, 0.02, -0.01);
  b.stiffness_N_per_m = 20000;
  if (parts & kSprings) {
    m.springs.emplace_back(a, m.X_LW0);
    m.springs.emplace_back(b, m.X_LW0);
  }
  PointLoad load;
  load.node = "NC";
  load.p_LN = Vec3(0.01, 0.03, -0.02);
  for (int k = 0; k < 3; ++k) {
    load.force_N[k].kind = LoadLaw::Kind::kConstant;
    load.force_N[k].value = 10.0 * (k + 1);
  }
  if (parts & kLoad) m.loads.push_back(load);
  if (parts & kGravity) m.integrator.gravity_W = Vec3(0, -9.81, 0);
  if (parts & kDamping) m.integrator.mass_damping_per_s = 300;
  return m;
}

JawState stateOf(const Model& m, const Iso3& X, const Vec3& v, const Vec3& w) {
  JawState s;
  s.X_WL = X;
  s.v_com_W = v;
  s.w_W = w;
  s.I_W = inertiaWorld(X, m.lower_body.principal_inertia_kg_m2);
  return s;
}

// Each kind of element alone, so that a small term (the damping's turning, 1e-3 of a spring's
// stiffness) is held to its own scale.
class ElementJacobian : public ::testing::TestWithParam<int> {};

TEST_P(ElementJacobian, MatchesDifferences) {
  testing::Random rng(5);
  const Iso3 X0 = rng.transform(0.05);
  const Model m = bodyModel(X0, GetParam());
  ContactKernel kernel(m);
  ForceSum forces = modelForces(m, kernel, 0);
  Iso3 X = X0;
  X.translation() += Vec3(1e-3, 2e-3, -1e-3);
  const Vec3 v(0.01, -0.02, 0.005), w(0.3, -0.1, 0.2);
  WrenchJacobian J;
  forces.evaluate(stateOf(m, X, v, w), &J);
  // Central differences of 1e-7: truncation (1e-7)^2 of the curvature, rounding 1e-16 of the
  // wrench over 1e-7; 1e-6 of the largest entry (plus 1e-12 for an all-zero block) covers both.
  const double eps = 1e-7;
  Mat6 Dq, Du;
  for (int j = 0; j < 6; ++j) {
    Vec6 dq = Vec6::Zero();
    dq[j] = eps;
    Dq.col(j) = (forces.evaluate(stateOf(m, perturbed(X, dq), v, w), nullptr).asVector() -
                 forces.evaluate(stateOf(m, perturbed(X, -dq), v, w), nullptr).asVector()) /
                (2 * eps);
    Vec3 dv = Vec3::Zero(), dw = Vec3::Zero();
    (j < 3 ? dv : dw)[j % 3] = eps;
    Du.col(j) = (forces.evaluate(stateOf(m, X, v + dv, w + dw), nullptr).asVector() -
                 forces.evaluate(stateOf(m, X, v - dv, w - dw), nullptr).asVector()) /
                (2 * eps);
  }
  const double tol_q = 1e-6 * Dq.cwiseAbs().maxCoeff() + 1e-12;
  const double tol_u = 1e-6 * Du.cwiseAbs().maxCoeff() + 1e-12;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(J.dw_dq(i, j), Dq(i, j), tol_q) << "dw/dq (" << i << ", " << j << ")";
      EXPECT_NEAR(J.dw_du(i, j), Du(i, j), tol_u) << "dw/du (" << i << ", " << j << ")";
    }
}

INSTANTIATE_TEST_SUITE_P(Kinds, ElementJacobian,
                         ::testing::Values(kSprings, kLoad, kGravity, kDamping, kAll));

TEST(ModelForces, OneElementPerSpringAndLoadAfterTheContact) {
  const Model m = bodyModel(Iso3::Identity());
  ContactKernel kernel(m);
  EXPECT_EQ(modelForces(m, kernel, 0).size(), 1u + 2 + 1 + 1 + 1);
}

TEST(ModelForces, ClenchRampScalesThePrestrainOverTheFirstPhase) {
  EXPECT_EQ(clenchScale(0, 0.05), 1.0);  // no ramp
  EXPECT_EQ(clenchScale(0.2, 0.05), 0.25);
  EXPECT_EQ(clenchScale(0.2, 0.3), 1.0);
  const Model m = bodyModel(Iso3::Identity());
  ContactKernel kernel(m);
  ForceSum ramped = modelForces(m, kernel, 0.2);
  JawState s = stateOf(m, Iso3::Identity(), Vec3::Zero(), Vec3::Zero());
  s.t_s = 0.05;
  const Wrench w = ramped.evaluate(s, nullptr);
  // At the start pose each spring pulls k s e; a quarter of it at t = 0.05 s, plus load and weight.
  Vec3 expected = m.loads[0].at(0.05) + m.lower_body.mass_kg * m.integrator.gravity_W;
  for (const ClenchSpring& c : m.springs) expected += 0.25 * c.initialForce_N() * c.axis_W;
  EXPECT_THAT(w.F_W, IsNearVec(expected, 1e-12 * expected.norm()));
}

TEST(ModelForces, SumEqualsTheSimulationsStagesOnTheGoat) {
  // The implicit path's elements and the stages that report a step's forces sum the same terms
  // in the same order: the same wrench up to the lever arms' rounding (r = R p_LN against
  // X_WL p_LN - p_com_W), 1e-12 of the clench.
  generators::registerProjectGenerators();
  io::Scenario s = io::loadScenario(testing::sourcePath("tests/scenarios/data/goat_small.yaml"));
  s.time.integrator = IntegratorKind::kImplicit;
  const io::BuiltModel built = io::buildModel(s);
  Simulation sim(built.model);
  sim.finish();
  ContactKernel kernel(built.model);
  ForceSum forces = modelForces(built.model, kernel, 0);
  JawState state = stateOf(built.model, sim.X_WL(), Vec3::Zero(), Vec3::Zero());
  const Wrench w = forces.evaluate(state, nullptr);
  ASSERT_GT(sim.forces().contact_F_W.norm(), 1.0);
  const double tol = 1e-12 * built.model.initialClenchForce_N();
  EXPECT_THAT(w.F_W, IsNearVec(sim.forces().total_F_W, tol));
  EXPECT_THAT(w.T_W, IsNearVec(sim.forces().total_T_W, tol));
}

}  // namespace
}  // namespace quern
