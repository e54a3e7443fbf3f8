// Unit tests of engine/geometry/primitives: every primitive is a closed, outward solid with the
// expected counts and a volume bracketed by its analytic shape.
#include "engine/geometry/primitives.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.h"
#include "engine/geometry/mass_properties.h"
#include "engine/geometry/mesh_topology.h"
#include "tests/support/matchers.h"
#include "tests/support/reference_geometry.h"

namespace quern {
namespace {

using testing::IsRelNear;

// Volumes are sums of one triple product per triangle: 1e-12 relative for < 10^5 terms.
constexpr double kRelSum = 1e-12;
// A vertex is c + r u with |u| = 1 to an ulp: |v - c| = r within a few ulps of 1 cm, 1e-16 m.
constexpr double kOnSphere_m = 1e-16;

double ballVolume(double r) {
  return 4.0 / 3.0 * units::kPi * r * r * r;
}

TEST(Primitives, BoxIsAClosedSolidWithGridCounts) {
  const Vec3 lo(-2e-3, 1e-3, 3e-3), hi(5e-3, 4e-3, 1.1e-2);
  for (const Eigen::Vector3i& n :
       {Eigen::Vector3i(1, 1, 1), Eigen::Vector3i(3, 2, 5), Eigen::Vector3i(7, 1, 2)}) {
    const TriMesh box = makeBox(lo, hi, n);
    const MeshDiagnosis d = diagnose(box);
    EXPECT_TRUE(d.closedSolid()) << d.problems();
    EXPECT_EQ(d.degenerate_triangles, 0u);
    // Grid points on the surface: all lattice points minus the interior ones.
    const long all = long(n.x() + 1) * (n.y() + 1) * (n.z() + 1);
    const long inner = long(n.x() - 1) * (n.y() - 1) * (n.z() - 1);
    EXPECT_EQ(long(box.vertexCount()), all - inner) << n.transpose();
    EXPECT_EQ(long(box.triangleCount()), 4L * (n.x() * n.y() + n.y() * n.z() + n.z() * n.x()));
    EXPECT_THAT(d.signed_volume_m3, IsRelNear((hi - lo).prod(), kRelSum));
  }
}

TEST(Primitives, BoxFacesPointAwayFromTheCentre) {
  const Vec3 lo(0, 0, 0), hi(1, 2, 3);
  const TriMesh box = makeBox(lo, hi, Eigen::Vector3i(2, 2, 2));
  const Vec3 centre = 0.5 * (lo + hi);
  for (std::size_t t = 0; t < box.triangleCount(); ++t) {
    const Vec3 n = triangleNormal(box, t);
    const Vec3 m = (box.corner(t, 0) + box.corner(t, 1) + box.corner(t, 2)) / 3.0;
    // Axis-aligned: one component is +-1 exactly (to rounding), pointing outward.
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-15);
    EXPECT_GT(n.dot(m - centre), 0.0);
  }
}

TEST(Primitives, IcosphereIsAClosedSolidOnItsSphere) {
  const Vec3 c(1e-3, -2e-3, 4e-3);
  const double r = 0.015;
  for (int level = 0; level <= 4; ++level) {
    const TriMesh s = makeIcosphere(c, r, level);
    const MeshDiagnosis d = diagnose(s);
    EXPECT_TRUE(d.closedSolid()) << d.problems();
    const long faces = 20L << (2 * level);
    EXPECT_EQ(long(s.triangleCount()), faces);
    EXPECT_EQ(long(s.vertexCount()), faces / 2 + 2);  // Euler: V - E + F = 2, E = 3F/2
    for (const Vec3& v : s.vertices) EXPECT_NEAR((v - c).norm(), r, kOnSphere_m);
    // Inscribed convex polyhedron: between the in-ball and the sphere.
    EXPECT_LE(d.signed_volume_m3, ballVolume(r) * (1 + kRelSum));
    EXPECT_GE(d.signed_volume_m3, ballVolume(testing::inRadius(s, c)) * (1 - kRelSum));
  }
}

TEST(Primitives, UvSphereIsAClosedSolidOnItsSphere) {
  const Vec3 c(0.0, 0.01, -0.02);
  const double r = 0.01;
  for (const auto& [rings, segments] : {std::pair{2, 3}, std::pair{8, 16}, std::pair{31, 64}}) {
    const TriMesh s = makeUvSphere(c, r, rings, segments);
    const MeshDiagnosis d = diagnose(s);
    EXPECT_TRUE(d.closedSolid()) << rings << "x" << segments << ": " << d.problems();
    EXPECT_EQ(long(s.vertexCount()), 2L + long(rings - 1) * segments);
    EXPECT_EQ(long(s.triangleCount()), 2L * segments * (rings - 1));
    for (const Vec3& v : s.vertices) EXPECT_NEAR((v - c).norm(), r, kOnSphere_m);
    EXPECT_LE(d.signed_volume_m3, ballVolume(r) * (1 + kRelSum));
    EXPECT_GE(d.signed_volume_m3, ballVolume(testing::inRadius(s, c)) * (1 - kRelSum));
  }
  // Fine enough, within 0.5 % of the ball (chordal error ~ (pi / rings)^2 / 2 for 31 x 64).
  EXPECT_THAT(diagnose(makeUvSphere(c, r, 31, 64)).signed_volume_m3,
              IsRelNear(ballVolume(r), 5e-3));
}

TEST(Primitives, ShellIsAClosedSolidWithAnInwardFacingSocket) {
  const Vec3 c(0.02, 0.0, -0.01);
  const double r_in = 0.006, r_out = 0.01;
  const TriMesh shell = makeSphericalShell(c, r_in, r_out, 3);
  const MeshDiagnosis d = diagnose(shell);
  EXPECT_TRUE(d.closedSolid()) << d.problems();
  int components = 0;
  const std::vector<int> component = triangleComponents(shell, &components);
  EXPECT_EQ(components, 2);
  // The outer sphere comes first and faces outward; the inner one faces the centre.
  const std::size_t outer_count = makeIcosphere(c, r_out, 3).triangleCount();
  for (std::size_t t = 0; t < shell.triangleCount(); ++t) {
    const Vec3 n = triangleNormal(shell, t);
    const Vec3 m = (shell.corner(t, 0) + shell.corner(t, 1) + shell.corner(t, 2)) / 3.0;
    const double radial = n.dot((m - c).normalized());
    // The facets are within 2 degrees of the sphere's tangent plane at level 3: cos > 0.99.
    if (t < outer_count) {
      EXPECT_GT(radial, 0.99) << "outer triangle " << t;
      EXPECT_EQ(component[t], 0);
    } else {
      EXPECT_LT(radial, -0.99) << "inner triangle " << t;
      EXPECT_EQ(component[t], 1);
    }
  }
  // Volume between the two balls' brackets.
  const TriMesh outer = makeIcosphere(c, r_out, 3), inner = makeIcosphere(c, r_in, 3);
  const double v_max = ballVolume(r_out) - ballVolume(testing::inRadius(inner, c));
  const double v_min = ballVolume(testing::inRadius(outer, c)) - ballVolume(r_in);
  EXPECT_LE(d.signed_volume_m3, v_max * (1 + kRelSum));
  EXPECT_GE(d.signed_volume_m3, v_min * (1 - kRelSum));
  // And the mass properties of a hollow ball: I = 2/5 m (R^5 - r^5) / (R^3 - r^3), within the
  // 2 % that the level-3 facets (in-radius 0.5 % short) allow.
  const MassProperties mp = massProperties(shell, 1000.0);
  const double expected = 0.4 * mp.mass_kg * (std::pow(r_out, 5) - std::pow(r_in, 5)) /
                          (std::pow(r_out, 3) - std::pow(r_in, 3));
  EXPECT_THAT(mp.inertia_com(1, 1), IsRelNear(expected, 2e-2));
}

}  // namespace
}  // namespace quern
