// Unit tests of engine/collision/candidate_list: the rebuilt list is exactly the brute-force set
// of slave nodes whose gap lower bound is under the skin; staleness, odometer and due().
#include "engine/collision/candidate_list.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"
#include "tests/support/reference_geometry.h"

namespace quern {
namespace {

// The master is an exact box mesh, so the engine's signed distance equals the analytic one up to
// rounding of cm-scale numbers (1e-15 m, see contact_surface_test). Nodes whose bound is within
// that of the skin could go either way and are not judged.
constexpr double kRounding_m = 1e-15;
constexpr double kSkin_m = 1e-4;  // the engine's default: 0.1 mm

const Vec3 kLo(-0.02, -0.01, -0.02), kHi(0.02, 0.0, 0.02);  // master top face at y = 0

struct Surfaces {
  ContactSurface master;
  ContactSurface slave;
};

Surfaces makeSurfaces(testing::Random& rng) {
  const TriMesh box = makeBox(kLo, kHi, Eigen::Vector3i(8, 2, 8));
  std::vector<double> master_offsets;
  for (std::size_t i = 0; i < box.vertexCount(); ++i)
    master_offsets.push_back(rng.uniform(0.0, 3e-4));
  const TriMesh ball = makeIcosphere(Vec3::Zero(), 0.004, 3);
  std::vector<double> slave_offsets;
  for (std::size_t i = 0; i < ball.vertexCount(); ++i)
    slave_offsets.push_back(rng.uniform(0.0, 2e-4));
  return {ContactSurface(box, master_offsets), ContactSurface(ball, slave_offsets)};
}

// Slave pose: random orientation, the ball's lowest point `height` above the master's top face,
// somewhere over the face.
Iso3 poseAbove(testing::Random& rng, double height) {
  Iso3 X = Iso3::Identity();
  X.linear() = rng.rotation();
  X.translation() = Vec3(rng.uniform(-0.01, 0.01), 0.004 + height, rng.uniform(-0.01, 0.01));
  return X;
}

TEST(CandidateList, RebuildListsExactlyTheNodesUnderTheSkin) {
  testing::Random rng(1);
  const Surfaces s = makeSurfaces(rng);
  for (int trial = 0; trial < 40; ++trial) {
    // From a clear gap of 0.6 mm to a penetration of 0.09 mm past the surfaces.
    const Iso3 X_MS = poseAbove(rng, rng.uniform(-9e-5, 6e-4));
    CandidateList list;
    list.rebuild(s.slave, s.master, X_MS, kSkin_m);
    ASSERT_TRUE(list.built());
    std::size_t e = 0;
    for (std::size_t i = 0; i < s.slave.nodeCount(); ++i) {
      const Vec3 p_M = X_MS * s.slave.node(i);
      const double bound =
          testing::boxSignedDistance(p_M, kLo, kHi) - s.slave.nodeOffset(i) - s.master.maxOffset();
      const bool listed = e < list.entries.size() && list.entries[e].node == int(i);
      if (std::abs(bound - kSkin_m) > kRounding_m) {
        EXPECT_EQ(listed, bound < kSkin_m)
            << "trial " << trial << ", node " << i << ", bound " << bound;
      }
      if (!listed) continue;
      const CandidateList::Entry& entry = list.entries[e++];
      // "Everything in the list is examined on the next evaluation": zero slack, checked at 0.
      EXPECT_EQ(entry.slack_m, 0.0);
      EXPECT_EQ(entry.checked_at_m, 0.0);
      // The stored triangle is a closest one.
      const TriMesh& m = s.master.mesh();
      const double d2 =
          squaredDistanceToTriangle(p_M, m.corner(entry.triangle, 0), m.corner(entry.triangle, 1),
                                    m.corner(entry.triangle, 2));
      EXPECT_EQ(d2, testing::bruteForceDistanceSq(m, p_M));
      // Everything listed is examined at the next evaluation.
      EXPECT_TRUE(list.due(entry));
    }
    EXPECT_EQ(e, list.entries.size()) << "entries out of node order";
    EXPECT_EQ(list.rebuildCount(), 1);
  }
}

TEST(CandidateList, EntriesAreSortedByNode) {
  testing::Random rng(2);
  const Surfaces s = makeSurfaces(rng);
  CandidateList list;
  list.rebuild(s.slave, s.master, poseAbove(rng, -5e-5), kSkin_m);
  ASSERT_GT(list.entries.size(), 5u);
  for (std::size_t k = 1; k < list.entries.size(); ++k)
    EXPECT_LT(list.entries[k - 1].node, list.entries[k].node);
}

TEST(CandidateList, FarAwayGivesAnEmptyList) {
  testing::Random rng(3);
  const Surfaces s = makeSurfaces(rng);
  CandidateList list;
  list.rebuild(s.slave, s.master, poseAbove(rng, 0.01), kSkin_m);
  EXPECT_TRUE(list.built());
  EXPECT_TRUE(list.entries.empty());
}

TEST(CandidateList, DeeplyPenetratingNodesAreListed) {
  // The header: the list holds every node whose gap lower bound d - t_s - max t_m is below the
  // skin. A node 1 mm inside the master has d = -1 mm: its bound is far below the skin, it is in
  // contact and must be listed. (At the start of a run the jaws may be placed overlapping, and a
  // large step or a fast load can carry nodes deeper than the skin between two rebuilds.)
  testing::Random rng(4);
  const Surfaces s = makeSurfaces(rng);
  const Iso3 X_MS = poseAbove(rng, -1e-3);  // the ball's lowest point 1 mm below the top face
  CandidateList list;
  list.rebuild(s.slave, s.master, X_MS, kSkin_m);
  std::vector<int> missing;
  int expected = 0;
  std::size_t e = 0;
  for (std::size_t i = 0; i < s.slave.nodeCount(); ++i) {
    const Vec3 p_M = X_MS * s.slave.node(i);
    const double bound =
        testing::boxSignedDistance(p_M, kLo, kHi) - s.slave.nodeOffset(i) - s.master.maxOffset();
    const bool listed = e < list.entries.size() && list.entries[e].node == int(i);
    if (listed) ++e;
    if (bound < kSkin_m - kRounding_m) {
      ++expected;
      if (!listed) missing.push_back(int(i));
    }
  }
  EXPECT_GT(expected, 0);
  EXPECT_TRUE(missing.empty()) << missing.size() << " of " << expected
                               << " nodes under the skin are missing, e.g. node " << missing.front()
                               << " at depth "
                               << -testing::boxSignedDistance(X_MS * s.slave.node(missing.front()),
                                                              kLo, kHi);
}

TEST(CandidateList, StaleOnceTheMotionSinceTheBuildReachesTheSkin) {
  testing::Random rng(5);
  const Surfaces s = makeSurfaces(rng);
  const Iso3 X0 = poseAbove(rng, 2e-4);
  CandidateList list;
  list.rebuild(s.slave, s.master, X0, kSkin_m);
  EXPECT_FALSE(list.stale());
  // Pure translations: the motion bound is the translation itself.
  const Vec3 dir = rng.unitVector();
  for (const double t : {0.3 * kSkin_m, 0.6 * kSkin_m, 0.99 * kSkin_m}) {
    Iso3 X = X0;
    X.pretranslate(t * dir);
    list.advance(s.slave, X);
    EXPECT_FALSE(list.stale()) << t;
  }
  Iso3 X = X0;
  X.pretranslate(1.01 * kSkin_m * dir);
  list.advance(s.slave, X);
  EXPECT_TRUE(list.stale());
  // Back to the build pose: no longer stale, but the odometer kept counting.
  list.advance(s.slave, X0);
  EXPECT_FALSE(list.stale());
  EXPECT_NEAR(list.odometer(), 2.02 * kSkin_m, kRounding_m);
  // A rebuild resets both.
  list.rebuild(s.slave, s.master, X0, kSkin_m);
  EXPECT_EQ(list.odometer(), 0.0);
  EXPECT_EQ(list.rebuildCount(), 2);
}

TEST(CandidateList, RotationCountsTheFarthestNodeOfTheBoundingSphere) {
  // A rotation by theta about the slave's bounding centre moves its farthest node by
  // 2 R sin(theta / 2): stale exactly when that reaches the skin.
  testing::Random rng(6);
  const Surfaces s = makeSurfaces(rng);
  const Iso3 X0 = poseAbove(rng, 2e-4);
  const double R = s.slave.boundRadius_m();
  const double theta_skin = 2 * std::asin(kSkin_m / (2 * R));
  for (const double f : {0.98, 1.02}) {
    CandidateList list;
    list.rebuild(s.slave, s.master, X0, kSkin_m);
    Iso3 X = X0;
    X.rotate(Eigen::AngleAxisd(f * theta_skin, Vec3::UnitZ()));  // the ball is centred on its frame
    list.advance(s.slave, X);
    EXPECT_EQ(list.stale(), f > 1) << f;
  }
}

TEST(CandidateList, DueOnceTheOdometerPassesTheSlack) {
  testing::Random rng(7);
  const Surfaces s = makeSurfaces(rng);
  const Iso3 X0 = poseAbove(rng, -5e-5);
  CandidateList list;
  list.rebuild(s.slave, s.master, X0, kSkin_m);
  ASSERT_FALSE(list.entries.empty());
  CandidateList::Entry& e = list.entries.front();
  const double slack = 5e-5;
  list.markChecked(e, slack);
  EXPECT_FALSE(list.due(e));
  const Vec3 dir = Vec3::UnitX();
  Iso3 X = X0;
  X.pretranslate(0.4 * slack * dir);
  list.advance(s.slave, X);
  EXPECT_FALSE(list.due(e));
  X.pretranslate(0.4 * slack * dir);
  list.advance(s.slave, X);
  EXPECT_FALSE(list.due(e));  // 0.8 slack travelled
  X.pretranslate(0.3 * slack * dir);
  list.advance(s.slave, X);
  EXPECT_TRUE(list.due(e));  // 1.1 slack
  // Re-examined now with a new slack: counted from the current odometer reading.
  list.markChecked(e, slack);
  EXPECT_EQ(e.checked_at_m, list.odometer());
  EXPECT_FALSE(list.due(e));
  // Zero slack (in contact): due at every step.
  list.markChecked(e, 0.0);
  EXPECT_TRUE(list.due(e));
}

TEST(CandidateList, LaterRebuildsSearchOnlyNodesWhoseClearanceRanOut) {
  // The header: a node left out with bound b stays out for another b - skin of motion, so later
  // rebuilds skip it. A ball approaching a larger ball along a diagonal has many nodes inside the
  // master's bounding box yet far from its surface, which a rebuild must search unless their
  // clearance holds. Along a path of small steps each rebuild must list exactly the set a fresh
  // list finds at the same pose, while searching fewer nodes.
  const ContactSurface master(makeIcosphere(Vec3::Zero(), 0.01, 4), {});
  const ContactSurface slave(makeIcosphere(Vec3::Zero(), 0.004, 3), {});
  const Vec3 diagonal = Vec3(1, 1, 1).normalized();
  Iso3 X = Iso3::Identity();
  X.translation() = (0.014 + 3e-4) * diagonal;  // 0.3 mm apart
  CandidateList list;
  list.rebuild(slave, master, X, kSkin_m);
  int rebuilds = 0, fewer = 0;
  for (int step = 0; step < 60; ++step) {
    X.pretranslate(-0.1 * kSkin_m * diagonal);  // 0.6 mm in all: 0.3 mm into the master
    X.rotate(Eigen::AngleAxisd(2e-3, Vec3::UnitX()));
    list.advance(slave, X);
    if (!list.stale()) continue;
    list.rebuild(slave, master, X, kSkin_m);
    ++rebuilds;
    CandidateList fresh;
    fresh.rebuild(slave, master, X, kSkin_m);
    fewer += list.searchedAtLastRebuild() < fresh.searchedAtLastRebuild();
    ASSERT_EQ(list.entries.size(), fresh.entries.size()) << "step " << step;
    for (std::size_t e = 0; e < fresh.entries.size(); ++e) {
      EXPECT_EQ(list.entries[e].node, fresh.entries[e].node) << "step " << step;
      EXPECT_EQ(list.entries[e].triangle, fresh.entries[e].triangle) << "step " << step;
    }
  }
  EXPECT_GT(list.entries.size(), 0u);
  EXPECT_GT(rebuilds, 5);
  EXPECT_EQ(fewer, rebuilds);
}

}  // namespace
}  // namespace quern
