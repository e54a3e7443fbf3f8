// Unit tests of engine/collision/contact_surface: signed distance against analytic solids, outward
// normals, interpolated offsets, node areas, and the walk against the BVH.
#include "engine/collision/contact_surface.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"
#include "tests/support/reference_geometry.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

constexpr double kInf = std::numeric_limits<double>::infinity();
// The box mesh is the exact box, so its signed distance equals the analytic one up to rounding
// of cm-scale coordinates: 1e-17 m per operation, 1e-15 m with a wide margin.
constexpr double kExact_m = 1e-15;

const Vec3 kLo(-0.01, -0.006, -0.004), kHi(0.012, 0.006, 0.004);

ContactSurface boxSurface(const Eigen::Vector3i& cells = Eigen::Vector3i(6, 4, 3)) {
  return ContactSurface(makeBox(kLo, kHi, cells), {});
}

TEST(ContactSurface, BoxSignedDistanceEqualsAnalytic) {
  // Random points in and around the box, including the corner and edge regions where the sign
  // comes from the vertex and edge pseudo-normals rather than any face normal.
  testing::Random rng(1);
  const ContactSurface s = boxSurface();
  int inside = 0, outside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p = rng.inBox(kLo - Vec3::Constant(0.006), kHi + Vec3::Constant(0.006));
    const SurfacePoint sp = s.closestByTree(p, kInf);
    ASSERT_TRUE(sp.found());
    const double expected = testing::boxSignedDistance(p, kLo, kHi);
    EXPECT_NEAR(sp.signed_distance, expected, kExact_m) << p.transpose();
    (expected < 0 ? inside : outside)++;
    // The closest point is p moved back along the normal by the signed distance.
    EXPECT_THAT(Vec3(p - sp.signed_distance * sp.normal), IsNearVec(sp.point, kExact_m));
    // The normal is the outward gradient of the distance.
    EXPECT_THAT(sp.normal, IsNearVec(testing::boxGradient(p, kLo, kHi), 1e-9)) << p.transpose();
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 300);
}

TEST(ContactSurface, BoxCornerRegionsSignFromVertexPseudoNormal) {
  // Points along the corner diagonals, just outside and just inside: only the vertex
  // pseudo-normal gets these right (each face normal alone would call some of them inside).
  const ContactSurface s = boxSurface(Eigen::Vector3i(1, 1, 1));
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 v((corner & 1) ? kHi.x() : kLo.x(), (corner & 2) ? kHi.y() : kLo.y(),
                 (corner & 4) ? kHi.z() : kLo.z());
    const Vec3 out = (v - 0.5 * (kLo + kHi)).cwiseSign();
    for (double eps : {1e-9, 1e-6, 1e-3}) {
      EXPECT_GT(s.closestByTree(v + eps * out.normalized(), kInf).signed_distance, 0.0)
          << corner << " " << eps;
      EXPECT_LT(s.closestByTree(v - eps * out.normalized(), kInf).signed_distance, 0.0)
          << corner << " " << eps;
    }
  }
}

TEST(ContactSurface, IcosphereSignedDistanceBracketedByItsTwoBalls) {
  // The icosphere lies between the ball of its in-radius and the sphere through its vertices, and
  // the signed distance is monotone under inclusion:  |p - c| - r <= d(p) <= |p - c| - r_in.
  // Where both bounds have the same sign, the sign is certain.
  testing::Random rng(2);
  const Vec3 c(1e-3, -2e-3, 5e-4);
  const double r = 0.01;
  const TriMesh mesh = makeIcosphere(c, r, 3);
  const double r_in = testing::inRadius(mesh, c);
  const ContactSurface s(mesh, {});
  int signs = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p = c + rng.inBall(2 * r);
    const SurfacePoint sp = s.closestByTree(p, kInf);
    const double rho = (p - c).norm();
    EXPECT_GE(sp.signed_distance, rho - r - kExact_m);
    EXPECT_LE(sp.signed_distance, rho - r_in + kExact_m);
    if (rho > r || rho < r_in) {
      EXPECT_EQ(sp.signed_distance > 0, rho > r) << p.transpose();
      ++signs;
    }
    // Outward normal: radial outside; inside (not too near the centre, where the nearest facet
    // is any of them) the normal of a facet on the point's side.
    if (rho > r || (rho > 0.5 * r_in && rho < r_in)) {
      EXPECT_GT(sp.normal.dot((p - c).normalized()), 0.0) << p.transpose();
    }
  }
  EXPECT_GT(signs, 2500);
}

TEST(ContactSurface, NormalOnTheSurfaceIsThePseudoNormal) {
  const ContactSurface s = boxSurface();
  // The centre of the +y face: the face normal.
  const SurfacePoint sp = s.closestByTree(Vec3(0.001, kHi.y(), 0.0005), kInf);
  EXPECT_NEAR(sp.signed_distance, 0.0, kExact_m);
  EXPECT_THAT(sp.normal, IsNearVec(Vec3::UnitY(), 1e-12));
  // A box corner: the angle-weighted mean of three faces with angles pi/2 each: (1, 1, 1)/sqrt 3.
  const SurfacePoint corner = s.closestByTree(kHi, kInf);
  EXPECT_THAT(corner.normal, IsNearVec(Vec3::Ones().normalized(), 1e-12));
}

TEST(ContactSurface, OffsetsAreInterpolatedLinearly) {
  // A per-node offset that is an affine function of position is reproduced exactly by barycentric
  // interpolation at the closest point, wherever that point is (face, edge, vertex).
  testing::Random rng(3);
  const TriMesh mesh = makeIcosphere(Vec3::Zero(), 0.01, 2);
  const Vec3 g(0.02, -0.01, 0.03);  // offsets between 0.4 and 1 mm across the sphere
  auto offset = [&](const Vec3& x) { return 7e-4 + g.dot(x); };
  std::vector<double> offsets;
  for (const Vec3& v : mesh.vertices) offsets.push_back(offset(v));
  const ContactSurface s(mesh, offsets);
  EXPECT_THAT(s.maxOffset(), IsRelNear(*std::max_element(offsets.begin(), offsets.end()), 0.0));
  for (int i = 0; i < 500; ++i) {
    const SurfacePoint sp = s.closestByTree(rng.inBall(0.02), kInf);
    // Rounding of a three-term weighted sum of 1e-3 values: 1e-18 m.
    EXPECT_NEAR(sp.offset_m, offset(sp.point), 1e-17);
  }
  for (std::size_t v = 0; v < mesh.vertexCount(); ++v) EXPECT_EQ(s.nodeOffset(v), offsets[v]);
}

TEST(ContactSurface, MissingOffsetsDefaultToZero) {
  const ContactSurface s = boxSurface();
  EXPECT_EQ(s.maxOffset(), 0.0);
  for (std::size_t v = 0; v < s.nodeCount(); ++v) EXPECT_EQ(s.nodeOffset(v), 0.0);
  EXPECT_EQ(s.closestByTree(Vec3(0.05, 0, 0), kInf).offset_m, 0.0);
}

TEST(ContactSurface, NodeAreasSumToTheSurfaceArea) {
  const ContactSurface s = boxSurface(Eigen::Vector3i(5, 3, 2));
  double sum = 0;
  for (std::size_t i = 0; i < s.nodeCount(); ++i) sum += s.nodeArea(i);
  const Vec3 e = kHi - kLo;
  // One rounding per triangle area in the sum: 1e-12 relative.
  EXPECT_THAT(sum, IsRelNear(2 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x()), 1e-12));
}

TEST(ContactSurface, NodeVectorAreasCloseOnAClosedSurface) {
  // Sum of A_t n_t over a closed surface is zero (divergence theorem); the sum of their lengths
  // is bounded by the area (equal on a flat patch).
  const ContactSurface s(makeIcosphere(Vec3(0.01, 0, 0), 0.01, 3), {});
  Vec3 sum = Vec3::Zero();
  double lengths = 0, areas = 0;
  for (std::size_t i = 0; i < s.nodeCount(); ++i) {
    sum += s.nodeVectorArea(i);
    lengths += s.nodeVectorArea(i).norm();
    areas += s.nodeArea(i);
    EXPECT_LE(s.nodeVectorArea(i).norm(), s.nodeArea(i) * (1 + 1e-12));
    // On a sphere it points outward.
    EXPECT_GT(s.nodeVectorArea(i).dot(s.node(i) - Vec3(0.01, 0, 0)), 0.0);
  }
  // Rounding of 1280 terms of ~1e-6 m^2 each: 1e-18 m^2.
  EXPECT_LE(sum.norm(), 1e-18);
  EXPECT_LE(lengths, areas);
  TriMesh patch;
  patch.vertices = {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.01, 0.01, 0), Vec3(0, 0.01, 0)};
  patch.triangles = {Tri(0, 1, 2), Tri(0, 2, 3)};
  const ContactSurface flat(patch, {});
  Vec3 flat_sum = Vec3::Zero();
  for (std::size_t i = 0; i < flat.nodeCount(); ++i) flat_sum += flat.nodeVectorArea(i);
  EXPECT_THAT(flat_sum, IsNearVec(Vec3(0, 0, 1e-4), 1e-19));
}

TEST(ContactSurface, BoundingSphereContainsEveryNode) {
  const ContactSurface s(makeIcosphere(Vec3(0.01, 0.02, 0.03), 0.005, 2), {});
  for (std::size_t i = 0; i < s.nodeCount(); ++i)
    EXPECT_LE((s.node(i) - s.boundCentre()).norm(), s.boundRadius_m());
  // About the box centre of a sphere it is the sphere, give or take the box centre's offset.
  EXPECT_NEAR(s.boundRadius_m(), 0.005, 1e-4);
}

TEST(ContactSurface, OpenPatchIsOneSided) {
  // A square patch in the plane z = 0 facing +z: in front positive, behind negative.
  TriMesh patch;
  patch.vertices = {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.01, 0.01, 0), Vec3(0, 0.01, 0)};
  patch.triangles = {Tri(0, 1, 2), Tri(0, 2, 3)};
  const ContactSurface s(patch, {});
  EXPECT_NEAR(s.closestByTree(Vec3(0.004, 0.006, 2e-3), kInf).signed_distance, 2e-3, kExact_m);
  EXPECT_NEAR(s.closestByTree(Vec3(0.004, 0.006, -2e-3), kInf).signed_distance, -2e-3, kExact_m);
  EXPECT_THAT(s.closestByTree(Vec3(0.004, 0.006, -2e-3), kInf).normal,
              IsNearVec(Vec3::UnitZ(), 1e-12));
  // Past the boundary edge, in front: the boundary edge's normal is the face's, still positive.
  EXPECT_GT(s.closestByTree(Vec3(0.015, 0.005, 1e-3), kInf).signed_distance, 0.0);
}

TEST(ContactSurface, TreeSearchRespectsMaxDistance) {
  const ContactSurface s = boxSurface();
  const Vec3 p(kHi.x() + 1e-3, 0, 0);  // 1 mm off the +x face
  EXPECT_FALSE(s.closestByTree(p, 0.9e-3).found());
  EXPECT_TRUE(s.closestByTree(p, 1.1e-3).found());
}

TEST(ContactSurface, WalkFromAnyStartMatchesTreeNearASphere) {
  // Distance from a point to a sphere falls monotonically toward its radial projection, so the
  // walk over 1-rings descends from any start to the true closest triangle.
  testing::Random rng(4);
  const Vec3 c(0.002, 0.0, -0.001);
  const double r = 0.01;
  const ContactSurface s(makeIcosphere(c, r, 3), {});
  const int nt = static_cast<int>(s.mesh().triangleCount());
  for (int i = 0; i < 500; ++i) {
    const Vec3 p = c + rng.uniform(0.8, 1.2) * r * rng.unitVector();
    const SurfacePoint tree = s.closestByTree(p, kInf);
    const SurfacePoint walk = s.closestByWalk(p, rng.integer(0, nt - 1), 1000);
    ASSERT_TRUE(walk.found()) << i;
    // The same triangle arithmetic: equal distances (a tie may pick another triangle).
    EXPECT_EQ(std::abs(walk.signed_distance), std::abs(tree.signed_distance)) << i;
    EXPECT_EQ(walk.signed_distance > 0, tree.signed_distance > 0) << i;
  }
}

TEST(ContactSurface, WalkWithDefaultStepsSettlesFromNearbyStarts) {
  // In use the walk restarts from the last closest triangle: a few steps at most. From a
  // neighbour's neighbour it must settle well inside the default 64 steps.
  testing::Random rng(5);
  const ContactSurface s(makeIcosphere(Vec3::Zero(), 0.01, 4), {});
  for (int i = 0; i < 300; ++i) {
    const Vec3 p = rng.uniform(0.95, 1.05) * 0.01 * rng.unitVector();
    const SurfacePoint tree = s.closestByTree(p, kInf);
    const Adjacency& nb = s.triangleNeighbours();
    const int first = *(nb.begin(tree.triangle) + rng.integer(0, int(nb.size(tree.triangle)) - 1));
    const int start = *(nb.begin(first) + rng.integer(0, int(nb.size(first)) - 1));
    const SurfacePoint walk = s.closestByWalk(p, start);
    ASSERT_TRUE(walk.found());
    EXPECT_EQ(std::abs(walk.signed_distance), std::abs(tree.signed_distance));
  }
}

TEST(ContactSurface, WalkMatchesTreeOnABoxFromStartsOnTheNearestFace) {
  // From a point near a face, the distance over that face falls monotonically toward the
  // point's projection (or toward the edge nearest to it), so walks started anywhere on the
  // nearest face descend to the true triangle. This is how the walk is used: restarted from the
  // last closest triangle, which moves by at most a ring per step.
  testing::Random rng(6);
  const TriMesh mesh = makeBox(kLo, kHi, Eigen::Vector3i(6, 4, 3));
  const ContactSurface s(mesh, {});
  int tested = 0;
  for (int i = 0; i < 20000 && tested < 500; ++i) {
    const Vec3 p = rng.inBox(kLo - Vec3::Constant(1e-3), kHi + Vec3::Constant(1e-3));
    const SurfacePoint tree = s.closestByTree(p, kInf);
    if (std::abs(tree.signed_distance) > 1e-3) continue;  // near the surface
    const Vec3 face_normal = triangleNormal(mesh, tree.triangle);
    const int start = rng.integer(0, int(mesh.triangleCount()) - 1);
    if (triangleNormal(mesh, start).dot(face_normal) < 0.99) continue;  // another face
    const SurfacePoint walk = s.closestByWalk(p, start, 1000);
    ASSERT_TRUE(walk.found());
    EXPECT_EQ(std::abs(walk.signed_distance), std::abs(tree.signed_distance))
        << p.transpose() << " from " << start;
    EXPECT_EQ(walk.signed_distance > 0, tree.signed_distance > 0);
    ++tested;
  }
  EXPECT_GT(tested, 300);
}

TEST(ContactSurface, WalkFromAnAdjacentFaceCanDescendIntoTheOppositeFace) {
  // Documented limitation, greedy variant (found by the random walk test above with starts on
  // any face): a point 0.38 mm above the +z face, a walk started on the +y face near x = 11 mm.
  // Each step takes the nearest triangle of the ring, which trades the x offset against z; the
  // walk goes down the +y face, over the -y/-z... edge onto -z, and the point's projection on -z
  // is a local minimum: the walk reports the point 8.4 mm deep inside the box.
  const TriMesh mesh = makeBox(kLo, kHi, Eigen::Vector3i(6, 4, 3));
  const ContactSurface s(mesh, {});
  const Vec3 p(-0.00089451241625309978, -0.0025920030408670596, 0.004382320751705175);
  const SurfacePoint tree = s.closestByTree(p, kInf);
  const SurfacePoint start = s.closestByTree(Vec3(0.0107778, kHi.y() + 1e-5, -0.000444444), kInf);
  ASSERT_GT(triangleNormal(mesh, start.triangle).y(), 0.99);  // on the +y face
  const SurfacePoint walk = s.closestByWalk(p, start.triangle, 1000);
  ASSERT_TRUE(walk.found());
  EXPECT_NEAR(tree.signed_distance, p.z() - kHi.z(), kExact_m);
  EXPECT_NEAR(walk.signed_distance, -(p.z() - kLo.z()), kExact_m)
      << "walk ended on triangle " << walk.triangle;
  EXPECT_LT(triangleNormal(mesh, walk.triangle).z(), -0.99);  // on the -z face
}

TEST(ContactSurface, WalkStopsInALocalMinimumOnTheOppositeFaceOfABox) {
  // Documented limitation ("exact whenever the true closest triangle is reached by steps that
  // each reduce the distance"): from the middle of the -y face, a point just above the middle of
  // the +y face is farther along every neighbouring triangle, so the walk settles on -y.
  const TriMesh mesh = makeBox(kLo, kHi, Eigen::Vector3i(6, 4, 3));
  const ContactSurface s(mesh, {});
  const Vec3 p(0.001, kHi.y() + 1e-4, 0.0005);
  const SurfacePoint tree = s.closestByTree(p, kInf);
  const SurfacePoint bottom = s.closestByTree(Vec3(0.001, kLo.y() - 1e-4, 0.0005), kInf);
  const SurfacePoint walk = s.closestByWalk(p, bottom.triangle, 1000);
  ASSERT_TRUE(walk.found());
  EXPECT_NEAR(tree.signed_distance, 1e-4, kExact_m);
  // Stuck on -y, and behind that face's normal: the walk reports the point 12 mm deep inside.
  EXPECT_NEAR(walk.signed_distance, -(1e-4 + (kHi.y() - kLo.y())), kExact_m);
  EXPECT_LT(triangleNormal(mesh, walk.triangle).y(), -0.99);
}

TEST(ContactSurface, ShellSignsAndInnerSocketWalk) {
  // Spherical shell: the cavity is outside the solid (positive), the wall inside (negative). The
  // inner surface is concave seen from the cavity, but the distance from a cavity point to a
  // sphere is still unimodal: walks started on the inner sphere find the true triangle. The
  // inner and outer spheres are not connected, so a walk started on the outer sphere cannot
  // reach the socket: it stops at the outer sphere's nearest point (a local minimum).
  testing::Random rng(7);
  const Vec3 c(0.0, 0.001, 0.0);
  const double r_in = 0.006, r_out = 0.01;
  const int level = 3;
  const TriMesh mesh = makeSphericalShell(c, r_in, r_out, level);
  const ContactSurface s(mesh, {});
  const int outer_count = int(makeIcosphere(c, r_out, level).triangleCount());
  const int nt = int(mesh.triangleCount());
  const double rin_in = testing::inRadius(makeIcosphere(c, r_in, level), c);
  for (int i = 0; i < 300; ++i) {
    const Vec3 u = rng.unitVector();
    const Vec3 cavity = c + rng.uniform(0.5, 0.95) * rin_in * u;  // inside the socket
    const Vec3 wall = c + rng.uniform(0.5 * (r_in + r_out) - 5e-4, 0.5 * (r_in + r_out) + 5e-4) * u;
    const SurfacePoint in_cavity = s.closestByTree(cavity, kInf);
    EXPECT_GT(in_cavity.signed_distance, 0.0);
    EXPECT_GE(in_cavity.triangle, outer_count);  // nearest to the socket
    EXPECT_LT(s.closestByTree(wall, kInf).signed_distance, 0.0);
    // Socket normal: outward from the solid, i.e. toward the centre.
    EXPECT_LT(in_cavity.normal.dot(u), 0.0);

    const SurfacePoint inner_walk = s.closestByWalk(cavity, rng.integer(outer_count, nt - 1), 1000);
    ASSERT_TRUE(inner_walk.found());
    EXPECT_EQ(std::abs(inner_walk.signed_distance), std::abs(in_cavity.signed_distance));

    const SurfacePoint outer_walk = s.closestByWalk(cavity, rng.integer(0, outer_count - 1), 1000);
    ASSERT_TRUE(outer_walk.found());
    EXPECT_LT(outer_walk.triangle, outer_count);
    EXPECT_GT(std::abs(outer_walk.signed_distance), std::abs(in_cavity.signed_distance));
  }
}

TEST(ContactSurface, WalkThatDoesNotSettleReportsNotFound) {
  // One step cannot cross a level-4 sphere: the caller must fall back to the tree.
  const ContactSurface s(makeIcosphere(Vec3::Zero(), 0.01, 4), {});
  const Vec3 p(0, 0.0101, 0);
  const SurfacePoint far_start = s.closestByTree(-p, kInf);
  EXPECT_FALSE(s.closestByWalk(p, far_start.triangle, 1).found());
}

}  // namespace
}  // namespace quern
