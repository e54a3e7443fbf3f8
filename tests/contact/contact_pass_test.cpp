// Unit tests of engine/contact/contact_pass: a flat grid of nodes (the bottom of a block) pressed
// into a big box, with offsets, damping, friction, frames, anchors across rebuilds, and results
// that do not depend on the OpenMP thread count.
#include "engine/contact/contact_pass.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "engine/core/parallel.h"
#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

constexpr double kK_N_per_m = 60000.0;
constexpr double kSkin_m = 1e-4;
constexpr double kDelta_m = 2e-5;  // 20 um: a typical tooth penetration
constexpr int kCells = 10;         // 11 x 11 = 121 bottom nodes
constexpr int kBottomNodes = (kCells + 1) * (kCells + 1);
// Node and face coordinates are exact binary fractions of cm numbers; a penetration comes out of
// one subtraction and a distance: 1e-15 m is hundreds of ulps at 1 cm.
constexpr double kLength_m = 1e-15;
constexpr double kForce_N = kK_N_per_m * kLength_m;
// The normal is (p - q) / |p - q| with |p - q| = delta: rounding of the positions turns it by up
// to kLength_m / delta, which puts a few 1e-13 N of the 1.2 N normal force into a tangential
// component.
constexpr double kDirection_rad = kLength_m / kDelta_m;
constexpr double kNodeForce_N = kK_N_per_m * kDelta_m;

// Master: a 10 x 2 x 10 cm box with its top face at y = 0 (frame M). Slave: a 1 cm block
// 2 mm high, its bottom face at y = 0 of frame S.
ContactSurface master(std::vector<double> offsets = {}) {
  return ContactSurface(
      makeBox(Vec3(-0.05, -0.02, -0.05), Vec3(0.05, 0.0, 0.05), Eigen::Vector3i(4, 1, 4)), offsets);
}
TriMesh blockMesh() {
  return makeBox(Vec3(-0.005, 0.0, -0.005), Vec3(0.005, 0.002, 0.005),
                 Eigen::Vector3i(kCells, 1, kCells));
}

Iso3 pressedBy(double delta, const Vec3& lateral = Vec3(0.0031, 0, -0.0017)) {
  Iso3 X = Iso3::Identity();
  X.translation() = lateral + Vec3(0, -delta, 0);
  return X;
}

ContactLaw perNodeLaw(double mu = 0.0, double damping_s = 0.0) {
  ContactLaw law;
  law.penalty.stiffness_N_per_m = kK_N_per_m;
  law.penalty.damping_s = damping_s;
  law.friction.mu = mu;
  return law;
}

struct Pass {
  ContactPassState state;
  ContactPassModel model;
  RelativeMotion motion;
  Iso3 X_WM = Iso3::Identity();

  void run(const ContactSurface& slave, const ContactSurface& m, const ContactLaw& law,
           const Iso3& X_MS) {
    motion.X_MS = X_MS;
    gatherCandidates(slave, m, X_MS, kSkin_m, state);
    computeContactForces(slave, m, model, law, motion, X_WM, state);
  }
  int active() const {
    int n = 0;
    for (const NodeContact& c : state.results) n += c.active;
    return n;
  }
  Vec3 total() const {
    Vec3 f = Vec3::Zero();
    for (const NodeContact& c : state.results)
      if (c.active) f += c.f_W;
    return f;
  }
};

TEST(ContactPass, FlatGridPressedIntoABoxActivatesItsBottomNodes) {
  const ContactSurface slave(blockMesh(), {});
  const ContactSurface m = master();
  Pass pass;
  pass.run(slave, m, perNodeLaw(), pressedBy(kDelta_m));
  EXPECT_EQ(pass.active(), kBottomNodes);
  for (std::size_t i = 0; i < pass.state.results.size(); ++i) {
    const NodeContact& c = pass.state.results[i];
    if (!c.active) continue;
    EXPECT_NEAR(slave.node(pass.state.candidates.entries[i].node).y(), 0.0, 0.0);  // a bottom node
    EXPECT_NEAR(c.penetration_m, kDelta_m, kLength_m);
    EXPECT_NEAR(c.normal_force_N, kK_N_per_m * kDelta_m, kForce_N);
    EXPECT_EQ(c.stiffness_N_per_m, kK_N_per_m);
    EXPECT_THAT(c.n_W, IsNearVec(Vec3::UnitY(), 1e-12));
    EXPECT_THAT(c.f_W, IsNearVec(Vec3(0, kK_N_per_m * kDelta_m, 0), kForce_N));
    EXPECT_THAT(
        c.p_W,
        IsNearVec(pressedBy(kDelta_m) * slave.node(pass.state.candidates.entries[i].node), 0.0));
  }
  EXPECT_THAT(pass.total(),
              IsNearVec(Vec3(0, kBottomNodes * kK_N_per_m * kDelta_m, 0), kBottomNodes * kForce_N));
  EXPECT_EQ(pass.state.searches.walk_fallbacks, 0);
}

TEST(ContactPass, ClearOfTheSurfaceNothingIsActive) {
  const ContactSurface slave(blockMesh(), {});
  const ContactSurface m = master();
  Pass pass;
  pass.run(slave, m, perNodeLaw(), pressedBy(-5e-5));  // 50 um above, inside the skin
  EXPECT_EQ(int(pass.state.candidates.entries.size()), kBottomNodes);  // listed ...
  EXPECT_EQ(pass.active(), 0);                                         // ... but not touching
  EXPECT_EQ(pass.total(), Vec3::Zero());
}

TEST(ContactPass, OffsetsStartContactEarlyAndAddToThePenetration) {
  // Offsets t_s on the slave and t_m on the master: gap = d - t_s - t_m. At a separation of
  // 30 um with t_s = 20 um and t_m = 15 um every bottom node penetrates by 5 um.
  const TriMesh mesh = blockMesh();
  const ContactSurface slave(mesh, std::vector<double>(mesh.vertexCount(), 2e-5));
  const TriMesh mm =
      makeBox(Vec3(-0.05, -0.02, -0.05), Vec3(0.05, 0.0, 0.05), Eigen::Vector3i(4, 1, 4));
  const ContactSurface m(mm, std::vector<double>(mm.vertexCount(), 1.5e-5));
  Pass pass;
  pass.run(slave, m, perNodeLaw(), pressedBy(-3e-5));
  EXPECT_EQ(pass.active(), kBottomNodes);
  for (const NodeContact& c : pass.state.results)
    if (c.active) {
      EXPECT_NEAR(c.penetration_m, 5e-6, kLength_m);
    }
}

TEST(ContactPass, PressureLawCarriesKappaDeltaOverTheArea) {
  // With k_i = kappa A_i share, a flat one-sided patch pressed by delta carries
  // share kappa delta A in total.
  TriMesh patch;
  const TriMesh block = blockMesh();
  patch.vertices = block.vertices;
  for (std::size_t t = 0; t < block.triangleCount(); ++t)
    if (triangleNormal(block, t).y() < -0.5) patch.triangles.push_back(block.triangles[t]);
  const ContactSurface slave(patch, {});
  const ContactSurface m = master();
  ContactLaw law;
  law.penalty.law = StiffnessLaw::kPressure;
  law.penalty.pressure_N_per_m3 = 2e12;
  Pass pass;
  pass.model.pressure_share = 0.5;
  pass.run(slave, m, law, pressedBy(kDelta_m));
  EXPECT_EQ(pass.active(), kBottomNodes);
  const double area = 0.01 * 0.01;
  // A sum of 121 terms: 1e-12 relative.
  EXPECT_THAT(pass.total().y(), IsRelNear(0.5 * 2e12 * kDelta_m * area, 1e-12));
}

TEST(ContactPass, DampingUsesTheApproachSpeedAlongTheNormal) {
  const ContactSurface slave(blockMesh(), {});
  const ContactSurface m = master();
  const double beta = 2e-3, v = 0.004;  // approaching at 4 mm/s
  Pass pass;
  pass.motion.v_MSo_M = Vec3(0.001, -v, 0.0);  // the tangential part does not count
  pass.run(slave, m, perNodeLaw(0.0, beta), pressedBy(kDelta_m));
  ASSERT_EQ(pass.active(), kBottomNodes);
  for (const NodeContact& c : pass.state.results)
    if (c.active) {
      EXPECT_NEAR(c.normal_force_N, kK_N_per_m * (kDelta_m + beta * v), kForce_N);
    }
  // Separating faster than delta / beta = 1 cm/s: no tension.
  Pass leaving;
  leaving.motion.v_MSo_M = Vec3(0, 0.02, 0);
  leaving.run(slave, m, perNodeLaw(0.0, beta), pressedBy(kDelta_m));
  for (const NodeContact& c : leaving.state.results) EXPECT_EQ(c.normal_force_N, 0.0);
}

TEST(ContactPass, ForcesAreReportedInTheWorldFrame) {
  testing::Random rng(1);
  const ContactSurface slave(blockMesh(), {});
  const ContactSurface m = master();
  Pass pass;
  pass.X_WM = rng.transform(0.05);
  pass.run(slave, m, perNodeLaw(), pressedBy(kDelta_m));
  ASSERT_EQ(pass.active(), kBottomNodes);
  const Vec3 up_W = pass.X_WM.linear() * Vec3::UnitY();
  for (std::size_t i = 0; i < pass.state.results.size(); ++i) {
    const NodeContact& c = pass.state.results[i];
    if (!c.active) continue;
    EXPECT_THAT(c.n_W, IsNearVec(up_W, 1e-12));
    EXPECT_THAT(c.f_W, IsNearVec(Vec3(kK_N_per_m * kDelta_m * up_W), 1e-12));
    const Vec3 p_M = pressedBy(kDelta_m) * slave.node(pass.state.candidates.entries[i].node);
    EXPECT_THAT(c.p_W, IsNearVec(pass.X_WM * p_M, 1e-16));
  }
}

TEST(ContactPass, FrictionSticksThenSlipsAtTheCap) {
  const ContactSurface slave(blockMesh(), {});
  const ContactSurface m = master();
  const double mu = 0.3, f_n = kK_N_per_m * kDelta_m;  // 1.2 N per node, cap 0.36 N (6 um)
  Pass pass;
  pass.run(slave, m, perNodeLaw(mu), pressedBy(kDelta_m));
  for (const NodeContact& c : pass.state.results)
    if (c.active) {
      EXPECT_TRUE(c.sticking);
      // First contact: the anchor is set, no tangential force.
      EXPECT_NEAR(c.f_W.x(), 0.0, kNodeForce_N * kDirection_rad);
    }
  // 2 um along x: stick, f_t = -k u.
  pass.run(slave, m, perNodeLaw(mu), pressedBy(kDelta_m, Vec3(0.0031 + 2e-6, 0, -0.0017)));
  for (const NodeContact& c : pass.state.results)
    if (c.active) {
      EXPECT_TRUE(c.sticking);
      EXPECT_NEAR(c.f_W.x(), -kK_N_per_m * 2e-6, kForce_N * 10);
      EXPECT_NEAR(c.f_W.y(), f_n, kForce_N);
    }
  // 20 um: slip at mu f_n.
  pass.run(slave, m, perNodeLaw(mu), pressedBy(kDelta_m, Vec3(0.0031 + 2e-5, 0, -0.0017)));
  for (const NodeContact& c : pass.state.results)
    if (c.active) {
      EXPECT_FALSE(c.sticking);
      EXPECT_THAT(-c.f_W.x(), IsRelNear(mu * f_n, 1e-12));
    }
}

TEST(ContactPass, FrictionAnchorsSurviveACandidateRebuild) {
  // Slide 0.15 mm (past the 0.1 mm skin): the list is rebuilt, and the nodes still listed keep
  // their anchors, so friction opposes the slide at the cap instead of restarting at zero.
  const ContactSurface slave(blockMesh(), {});
  const ContactSurface m = master();
  const double mu = 0.3, f_n = kK_N_per_m * kDelta_m;
  Pass pass;
  pass.run(slave, m, perNodeLaw(mu), pressedBy(kDelta_m));
  ASSERT_EQ(pass.state.candidates.rebuildCount(), 1);
  pass.run(slave, m, perNodeLaw(mu), pressedBy(kDelta_m, Vec3(0.0031 + 1.5e-4, 0, -0.0017)));
  EXPECT_EQ(pass.state.candidates.rebuildCount(), 2);
  ASSERT_EQ(pass.active(), kBottomNodes);
  for (const NodeContact& c : pass.state.results)
    if (c.active) {
      EXPECT_THAT(-c.f_W.x(), IsRelNear(mu * f_n, 1e-12));
    }
}

TEST(ContactPass, LeavingContactReleasesTheAnchor) {
  const ContactSurface slave(blockMesh(), {});
  const ContactSurface m = master();
  Pass pass;
  pass.run(slave, m, perNodeLaw(0.3), pressedBy(kDelta_m));
  pass.run(slave, m, perNodeLaw(0.3), pressedBy(-1e-5));  // lifted 10 um: no contact, same list
  EXPECT_EQ(pass.state.candidates.rebuildCount(), 1);
  for (const FrictionAnchor& a : pass.state.anchors) EXPECT_FALSE(a.valid);
  // Back in contact 5 um to the side: a fresh anchor, no tangential force.
  pass.run(slave, m, perNodeLaw(0.3), pressedBy(kDelta_m, Vec3(0.0031 + 5e-6, 0, -0.0017)));
  for (const NodeContact& c : pass.state.results)
    if (c.active) {
      EXPECT_NEAR(c.f_W.x(), 0.0, kNodeForce_N * kDirection_rad);
    }
}

std::vector<NodeContact> runWithThreads(int threads) {
  // A finely meshed block (61 x 61 = 3721 bottom nodes: more than kParallelMinimum, so the
  // per-node loops do run on several threads), tilted and pressed obliquely into the box with
  // friction and damping over a few steps that include a rebuild, so that every branch runs.
  omp_set_num_threads(threads);
  testing::Random rng(7);
  const TriMesh block =
      makeBox(Vec3(-0.006, 0.0, -0.006), Vec3(0.006, 0.002, 0.006), Eigen::Vector3i(60, 1, 60));
  std::vector<double> offsets;
  for (std::size_t i = 0; i < block.vertexCount(); ++i) offsets.push_back(rng.uniform(0, 1e-5));
  const ContactSurface slave(block, offsets);
  const ContactSurface m = master();
  Pass pass;
  pass.motion.v_MSo_M = Vec3(0.001, -0.002, 0.0005);
  pass.motion.w_MS_M = Vec3(0.1, 0.2, -0.3);
  Iso3 X = Iso3::Identity();
  X.rotate(Eigen::AngleAxisd(2e-3, Vec3(1, 0, 1).normalized()));  // 12 um of tilt across the block
  X.translation() = Vec3(0.001, -1e-5, 0.002);
  for (int step = 0; step < 4; ++step) {
    X.pretranslate(Vec3(4e-5, -5e-6, 2e-5));
    pass.run(slave, m, perNodeLaw(0.4, 1e-3), X);
  }
  EXPECT_GE(pass.state.candidates.rebuildCount(), 2);
  EXPECT_GT(int(pass.state.candidates.entries.size()), kParallelMinimum);
  EXPECT_GT(pass.active(), 1000);
  return pass.state.results;
}

TEST(ContactPass, ResultsDoNotDependOnTheThreadCount) {
  const int before = omp_get_max_threads();
  const std::vector<NodeContact> one = runWithThreads(1);
  const std::vector<NodeContact> two = runWithThreads(2);
  const std::vector<NodeContact> three = runWithThreads(3);
  omp_set_num_threads(before);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(one.size(), three.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    // Bitwise: every node is computed by the same arithmetic whichever thread runs it.
    for (const auto* other : {&two, &three}) {
      const NodeContact& b = (*other)[i];
      EXPECT_EQ(one[i].active, b.active) << i;
      EXPECT_EQ(std::memcmp(one[i].f_W.data(), b.f_W.data(), sizeof(double) * 3), 0) << i;
      EXPECT_EQ(std::memcmp(&one[i].penetration_m, &b.penetration_m, sizeof(double)), 0) << i;
      EXPECT_EQ(one[i].sticking, b.sticking) << i;
    }
  }
}

}  // namespace
}  // namespace quern
