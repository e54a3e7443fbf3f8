// Unit tests of engine/geometry/mass_properties: boxes and spheres against closed forms, the
// parallel-axis theorem, rotation of the tensor, combine(), principal axes.
#include "engine/geometry/mass_properties.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.h"
#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"
#include "tests/support/reference_geometry.h"

namespace quern {
namespace {

using testing::IsNearVec;
using testing::IsRelNear;

constexpr double kDensity_kg_per_m3 = 1900.0;  // bone, the scenario default
// A box mesh is exact, so only rounding remains: sums of < 10^4 products of coordinates, each
// term within a few ulps. The shift to the centre of mass subtracts m |c|^2 from the origin's
// inertia, which loses (|c| / size)^2 digits: for the boxes below |c| / size < 10, so 1e-12
// relative (with 1e-16 x 100 of cancellation) holds.
constexpr double kRelExact = 1e-11;

double maxAbs(const Mat3& m) {
  return m.cwiseAbs().maxCoeff();
}

Mat3 boxInertia(double mass, const Vec3& e) {
  return (mass / 12.0 *
          Vec3(e.y() * e.y() + e.z() * e.z(), e.z() * e.z() + e.x() * e.x(),
               e.x() * e.x() + e.y() * e.y()))
      .asDiagonal();
}

TEST(MassProperties, BoxMatchesClosedForm) {
  const Vec3 lo(-0.01, -0.005, 0.002), hi(0.03, 0.01, 0.008);
  const Vec3 e = hi - lo;
  const MassProperties mp =
      massProperties(makeBox(lo, hi, Eigen::Vector3i(3, 2, 4)), kDensity_kg_per_m3);
  EXPECT_THAT(mp.volume_m3, IsRelNear(e.prod(), kRelExact));
  EXPECT_THAT(mp.mass_kg, IsRelNear(kDensity_kg_per_m3 * e.prod(), kRelExact));
  EXPECT_THAT(mp.p_com_M, IsNearVec(0.5 * (lo + hi), kRelExact * e.norm()));
  const Mat3 expected = boxInertia(mp.mass_kg, e);
  EXPECT_LE(maxAbs(mp.inertia_com - expected), kRelExact * maxAbs(expected)) << mp.inertia_com;
}

TEST(MassProperties, TranslationLeavesInertiaAboutCentreOfMassUnchanged) {
  // Parallel-axis theorem: the tensor about the centre of mass does not depend on where the box is.
  const TriMesh box = makeBox(Vec3::Zero(), Vec3(0.02, 0.01, 0.005), Eigen::Vector3i(2, 2, 2));
  const MassProperties at_origin = massProperties(box, kDensity_kg_per_m3);
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(0.05, -0.08, 0.11);
  const MassProperties moved = massProperties(transformed(box, X), kDensity_kg_per_m3);
  EXPECT_THAT(moved.p_com_M, IsNearVec(at_origin.p_com_M + X.translation(), 1e-15));
  EXPECT_THAT(moved.mass_kg, IsRelNear(at_origin.mass_kg, kRelExact));
  EXPECT_LE(maxAbs(moved.inertia_com - at_origin.inertia_com),
            kRelExact * maxAbs(at_origin.inertia_com));
}

TEST(MassProperties, RotationRotatesTheTensor) {
  testing::Random rng(3);
  const Vec3 e(0.03, 0.012, 0.007);
  const TriMesh box = makeBox(-0.5 * e, 0.5 * e, Eigen::Vector3i(3, 2, 1));
  for (int i = 0; i < 10; ++i) {
    const Iso3 X = rng.transform(0.05);
    const MassProperties mp = massProperties(transformed(box, X), kDensity_kg_per_m3);
    const Mat3 expected =
        X.linear() * boxInertia(kDensity_kg_per_m3 * e.prod(), e) * X.linear().transpose();
    EXPECT_THAT(mp.p_com_M, IsNearVec(X.translation(), 1e-15));
    EXPECT_LE(maxAbs(mp.inertia_com - expected), kRelExact * maxAbs(expected))
        << mp.inertia_com << "\n"
        << expected;
    EXPECT_LE(maxAbs(mp.inertia_com - mp.inertia_com.transpose()), 1e-15 * maxAbs(expected));
  }
}

TEST(MassProperties, IcosphereIsBracketedByItsInsphereAndCircumsphere) {
  // Every vertex lies on the sphere of radius r and the mesh is convex, so it contains the ball
  // of its in-radius r_in (nearest facet plane) and lies inside the ball of radius r. Volume and
  // the moment about any axis through the centre are monotone under inclusion, hence
  //   4/3 pi r_in^3 <= V <= 4/3 pi r^3,  8/15 pi rho r_in^5 <= I <= 8/15 pi rho r^5.
  // By icosahedral symmetry the tensor is isotropic and the centre of mass is the centre.
  const Vec3 c(0.01, -0.02, 0.005);
  const double r = 0.02;
  double previous_error = std::numeric_limits<double>::infinity();
  for (int level = 1; level <= 5; ++level) {
    const TriMesh mesh = makeIcosphere(c, r, level);
    const double r_in = testing::inRadius(mesh, c);
    const MassProperties mp = massProperties(mesh, kDensity_kg_per_m3);
    const double v_out = 4.0 / 3.0 * units::kPi * std::pow(r, 3),
                 v_in = 4.0 / 3.0 * units::kPi * std::pow(r_in, 3);
    // 1e-12 relative of rounding in the sums on either side of the bracket.
    EXPECT_LE(mp.volume_m3, v_out * (1 + 1e-12)) << "level " << level;
    EXPECT_GE(mp.volume_m3, v_in * (1 - 1e-12)) << "level " << level;
    const double i_out = 8.0 / 15.0 * units::kPi * kDensity_kg_per_m3 * std::pow(r, 5);
    const double i_in = 8.0 / 15.0 * units::kPi * kDensity_kg_per_m3 * std::pow(r_in, 5);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(mp.inertia_com(k, k), i_out * (1 + 1e-12)) << "level " << level;
      EXPECT_GE(mp.inertia_com(k, k), i_in * (1 - 1e-12)) << "level " << level;
    }
    // Symmetry: off-diagonals vanish and the com is the centre, up to rounding at the size scale.
    const Mat3 off = mp.inertia_com - Mat3(mp.inertia_com.diagonal().asDiagonal());
    EXPECT_LE(maxAbs(off), 1e-12 * i_out) << "level " << level;
    EXPECT_THAT(mp.p_com_M, IsNearVec(c, 1e-14)) << "level " << level;
    // Convergence: the chordal error is O(h^2), a quarter per level (allow a third).
    const double error = v_out - mp.volume_m3;
    EXPECT_LT(error, previous_error / 3.0) << "level " << level;
    previous_error = error;
    if (level == 5) {
      // At level 5 the in-radius is within 0.1 % of r: V to 0.3 %, I / (m r^2) to 2/5 within 0.2 %.
      EXPECT_GT(r_in / r, 0.999);
      EXPECT_THAT(mp.volume_m3, IsRelNear(v_out, 3e-3));
      EXPECT_THAT(mp.inertia_com(0, 0) / (mp.mass_kg * r * r), IsRelNear(0.4, 2e-3));
    }
  }
}

TEST(MassProperties, CombineTwoHalfBoxesEqualsWholeBox) {
  const Vec3 lo(0.01, 0.0, -0.01), mid(0.025, 0.02, 0.005), hi(0.04, 0.02, 0.005);
  const MassProperties a = massProperties(
      makeBox(lo, Vec3(mid.x(), hi.y(), hi.z()), Eigen::Vector3i(1, 1, 1)), kDensity_kg_per_m3);
  const MassProperties b = massProperties(
      makeBox(Vec3(mid.x(), lo.y(), lo.z()), hi, Eigen::Vector3i(1, 1, 1)), kDensity_kg_per_m3);
  const MassProperties whole =
      massProperties(makeBox(lo, hi, Eigen::Vector3i(2, 1, 1)), kDensity_kg_per_m3);
  const MassProperties sum = combine(a, b);
  EXPECT_THAT(sum.mass_kg, IsRelNear(whole.mass_kg, kRelExact));
  EXPECT_THAT(sum.volume_m3, IsRelNear(whole.volume_m3, kRelExact));
  EXPECT_THAT(sum.p_com_M, IsNearVec(whole.p_com_M, 1e-15));
  EXPECT_LE(maxAbs(sum.inertia_com - whole.inertia_com), kRelExact * maxAbs(whole.inertia_com));
  // And the closed form of the whole box.
  EXPECT_LE(maxAbs(sum.inertia_com - boxInertia(whole.mass_kg, hi - lo)),
            kRelExact * maxAbs(whole.inertia_com));
}

TEST(MassProperties, CombineWithNothingIsIdentity) {
  const MassProperties a =
      massProperties(makeBox(Vec3::Zero(), Vec3(1, 2, 3), Eigen::Vector3i(1, 1, 1)), 2.0);
  const MassProperties sum = combine(a, MassProperties{});
  EXPECT_DOUBLE_EQ(sum.mass_kg, a.mass_kg);
  EXPECT_THAT(sum.p_com_M, IsNearVec(a.p_com_M, 0.0));
  EXPECT_LE(maxAbs(sum.inertia_com - a.inertia_com), 0.0);
  const MassProperties none = combine(MassProperties{}, MassProperties{});
  EXPECT_EQ(none.mass_kg, 0.0);
  EXPECT_TRUE(none.p_com_M.allFinite());
}

TEST(MassProperties, InsideOutMeshHasNegativeVolume) {
  TriMesh box = makeBox(Vec3::Zero(), Vec3(1, 1, 2), Eigen::Vector3i(1, 1, 1));
  flipOrientation(box);
  EXPECT_THAT(massProperties(box, 1.0).volume_m3, IsRelNear(-2.0, kRelExact));
}

TEST(MassProperties, PrincipalAxesAreARotationThatDiagonalises) {
  testing::Random rng(17);
  for (int i = 0; i < 50; ++i) {
    const Mat3 R = rng.rotation();
    const Vec3 moments(rng.uniform(1, 2), rng.uniform(2, 3), rng.uniform(3, 4));
    const Mat3 I = R * moments.asDiagonal() * R.transpose();
    const PrincipalAxes pa = principalAxes(I);
    // Eigen's solver is backward stable: residuals of a few ulps of ||I|| (<= 4 here).
    constexpr double kTol = 1e-13;
    EXPECT_NEAR(pa.R_FP.determinant(), 1.0, kTol);
    EXPECT_LE(maxAbs(pa.R_FP.transpose() * pa.R_FP - Mat3::Identity()), kTol);
    const Mat3 D = pa.R_FP.transpose() * I * pa.R_FP;
    EXPECT_LE(maxAbs(D - Mat3(pa.moments.asDiagonal())), 4 * kTol) << D;
    EXPECT_THAT(pa.moments, IsNearVec(moments, 4 * kTol));  // ascending, as drawn
  }
}

TEST(MassProperties, PrincipalAxesOfABoxAreItsEdges) {
  const Vec3 e(0.01, 0.03, 0.02);
  const MassProperties mp =
      massProperties(makeBox(Vec3::Zero(), e, Eigen::Vector3i(1, 1, 1)), kDensity_kg_per_m3);
  const PrincipalAxes pa = principalAxes(mp.inertia_com);
  EXPECT_NEAR(pa.R_FP.determinant(), 1.0, 1e-13);
  // The longest edge (y) has the smallest moment, the shortest (x) the largest.
  EXPECT_NEAR(std::abs(pa.R_FP.col(0).dot(Vec3::UnitY())), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(pa.R_FP.col(1).dot(Vec3::UnitZ())), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(pa.R_FP.col(2).dot(Vec3::UnitX())), 1.0, 1e-12);
  EXPECT_LE(pa.moments[0], pa.moments[1]);
  EXPECT_LE(pa.moments[1], pa.moments[2]);
}

}  // namespace
}  // namespace quern
