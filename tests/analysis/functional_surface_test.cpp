// Unit tests of engine/analysis/functional_surface: the nodes within a band of the antagonist at
// the initial pose, facing it, and the sphere through them.
#include "engine/analysis/functional_surface.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/units.h"
#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"

namespace quern {
namespace {

using testing::IsNearVec;

using units::kMillimetre;

// A 10 x 10 mm patch on a 2 mm grid (36 nodes), in the lower jaw's frame at y = 0, facing -y
// (or +y when flipped).
TriMesh patch(bool facing_down) {
  TriMesh box = makeBox(Vec3(-5, -1, -5) * kMillimetre, Vec3(5, 0, 5) * kMillimetre,
                        Eigen::Vector3i(5, 1, 5));
  TriMesh p;
  p.vertices = box.vertices;
  for (std::size_t t = 0; t < box.triangleCount(); ++t)
    if (triangleNormal(box, t).y() > 0.5) p.triangles.push_back(box.triangles[t]);
  // Keep only the used vertices (the patch's 36).
  weldVertices(p, 0.0);
  TriMesh compact;
  std::vector<int> index(p.vertexCount(), -1);
  for (const Tri& t : p.triangles) {
    Tri r;
    for (int k = 0; k < 3; ++k) {
      if (index[t[k]] < 0) {
        index[t[k]] = int(compact.vertices.size());
        compact.vertices.push_back(p.vertices[t[k]]);
      }
      r[k] = index[t[k]];
    }
    compact.triangles.push_back(r);
  }
  if (facing_down) flipOrientation(compact);
  return compact;
}

// Upper jaw: a 40 x 10 x 40 mm box with its top face at y = 0 (world). Lower jaw: `lower` in its
// frame, placed at height `height` above the world origin.
Model model(const TriMesh& lower, double height, double upper_offset = 0.0,
            double lower_offset = 0.0) {
  Model m;
  const TriMesh upper = makeBox(Vec3(-20, -10, -20) * kMillimetre, Vec3(20, 0, 20) * kMillimetre,
                                Eigen::Vector3i(20, 5, 20));
  m.surfaces.push_back(
      {"R",
       Jaw::kUpper,
       ContactSurface(upper, std::vector<double>(upper.vertexCount(), upper_offset)),
       {}});
  m.surfaces.push_back(
      {"R",
       Jaw::kLower,
       ContactSurface(lower, std::vector<double>(lower.vertexCount(), lower_offset)),
       {}});
  ContactPairModel pair;
  pair.name = "R";
  m.labels = {"R"};
  pair.upper_surface = 0;
  pair.lower_surface = 1;
  m.pairs.push_back(pair);
  m.lower_body.X_WL0 = Iso3::Identity();
  m.lower_body.X_WL0.translation() = Vec3(0, height, 0);
  m.X_LW0 = m.lower_body.X_WL0.inverse();
  return m;
}

TEST(FunctionalSurface, NodesWithinTheBandAndFacingTheAntagonist) {
  const Model m = model(patch(true), 0.5 * kMillimetre);
  EXPECT_EQ(functionalNodes(m, Jaw::kLower, {"R"}, 1.0 * kMillimetre).size(), 36u);
  EXPECT_EQ(functionalNodes(m, Jaw::kLower, {"R"}, 0.4 * kMillimetre).size(), 0u);
  // World positions of the lower nodes, at the initial pose.
  for (const Vec3& p : functionalNodes(m, Jaw::kLower, {"R"}, 1.0 * kMillimetre))
    EXPECT_NEAR(p.y(), 0.5 * kMillimetre, 1e-18);
  // Other regions are not asked for.
  EXPECT_TRUE(functionalNodes(m, Jaw::kLower, {"LJ"}, 1.0 * kMillimetre).empty());
}

TEST(FunctionalSurface, OffsetsCountAgainstTheBand) {
  // 1.5 mm apart with 0.3 mm offsets on each side: gap 0.9 mm.
  const Model m = model(patch(true), 1.5 * kMillimetre, 0.3 * kMillimetre, 0.3 * kMillimetre);
  EXPECT_EQ(functionalNodes(m, Jaw::kLower, {"R"}, 1.0 * kMillimetre).size(), 36u);
  EXPECT_EQ(functionalNodes(m, Jaw::kLower, {"R"}, 0.8 * kMillimetre).size(), 0u);
}

TEST(FunctionalSurface, SurfacesFacingAwayAreNotFunctional) {
  const Model m = model(patch(false), 0.5 * kMillimetre);
  EXPECT_TRUE(functionalNodes(m, Jaw::kLower, {"R"}, 1.0 * kMillimetre).empty());
}

TEST(FunctionalSurface, UpperNodesUnderThePatch) {
  // Seen from the upper jaw: its top-face nodes (2 mm grid at even mm) under the 10 x 10 mm
  // patch, 0.5 mm below it, are within 1 mm; the nearest ones outside the footprint are 1 mm off
  // laterally (at x or z = +-6 mm: sqrt(1^2 + 0.5^2) > 1 mm), so exactly the 5 x 5 at x, z in
  // {-4, ..., 4} mm count.
  const Model m = model(patch(true), 0.5 * kMillimetre);
  const std::vector<Vec3> nodes = functionalNodes(m, Jaw::kUpper, {"R"}, 1.0 * kMillimetre);
  EXPECT_EQ(nodes.size(), 25u);
  for (const Vec3& p : nodes) {
    EXPECT_EQ(p.y(), 0.0);
    EXPECT_LE(std::abs(p.x()), 4 * kMillimetre + 1e-15);
    EXPECT_LE(std::abs(p.z()), 4 * kMillimetre + 1e-15);
  }
}

TEST(FunctionalSurface, OverlappingSurfacesAreFunctional) {
  // "whose gap to the same region on the other jaw, past the offsets, is under band_m": a node
  // 3 mm inside the antagonist has a gap of -3 mm, under any band, although a BVH query cut off
  // at band + offsets would not find it (as CandidateList.DeeplyPenetratingNodesAreListed).
  const Model m = model(patch(true), -3.0 * kMillimetre);
  EXPECT_EQ(functionalNodes(m, Jaw::kLower, {"R"}, 2.0 * kMillimetre).size(), 36u);
}

TEST(FunctionalSurface, SphereThroughAConcentricBallAndSocket) {
  // A ball of radius 10 mm in a socket of 10.5 mm: every ball node is 0.5 mm from the socket and
  // faces it; the fitted sphere is the ball (its vertices are on it).
  const Vec3 c(2 * kMillimetre, -30 * kMillimetre, 1 * kMillimetre);
  Model m;
  const TriMesh socket = makeSphericalShell(c, 10.5 * kMillimetre, 15 * kMillimetre, 3);
  const TriMesh ball = makeIcosphere(Vec3::Zero(), 10 * kMillimetre, 3);
  m.surfaces.push_back({"LJ", Jaw::kUpper, ContactSurface(socket, {}), {}});
  m.surfaces.push_back({"LJ", Jaw::kLower, ContactSurface(ball, {}), {}});
  ContactPairModel pair;
  pair.name = "LJ";
  m.labels = {"LJ"};
  pair.upper_surface = 0;
  pair.lower_surface = 1;
  m.pairs.push_back(pair);
  m.lower_body.X_WL0.translation() = c;
  const SphereFit fit = fitFunctionalSphere(m, Jaw::kLower, {"LJ"}, 1.0 * kMillimetre);
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.points, ball.vertexCount());
  EXPECT_THAT(fit.centre, IsNearVec(c, 1e-12));  // exact data: Gauss-Newton to rounding
  EXPECT_NEAR(fit.radius_m, 10 * kMillimetre, 1e-12);
}

}  // namespace
}  // namespace quern
