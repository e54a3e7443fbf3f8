// Unit tests of engine/contact/penalty.h: the normal force law with damping and no tension, and
// the per-node and pressure stiffness laws.
#include "engine/contact/penalty.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/geometry/primitives.h"
#include "engine/geometry/tri_mesh.h"
#include "tests/support/matchers.h"

namespace quern {
namespace {

using testing::IsRelNear;

// One multiply-add per force: a few ulps.
constexpr double kRelFp = 1e-14;
constexpr double kSeedStiffness_N_per_m = 60000.0;

TEST(Penalty, ElasticForceIsStiffnessTimesPenetration) {
  for (const double delta : {1e-6, 1e-5, 5e-5}) {
    EXPECT_THAT(normalForce(kSeedStiffness_N_per_m, 0.0, delta, 0.0),
                IsRelNear(kSeedStiffness_N_per_m * delta, kRelFp));
    // Without damping the speed does not matter.
    EXPECT_THAT(normalForce(kSeedStiffness_N_per_m, 0.0, delta, 0.3),
                IsRelNear(kSeedStiffness_N_per_m * delta, kRelFp));
  }
  EXPECT_EQ(normalForce(kSeedStiffness_N_per_m, 0.0, 0.0, 0.0), 0.0);
}

TEST(Penalty, DampingAddsWhenApproachingAndSubtractsWhenSeparating) {
  const double k = kSeedStiffness_N_per_m, beta = 1e-3, delta = 2e-5;
  // v_n < 0: approaching, the force grows by beta k |v_n|.
  EXPECT_THAT(normalForce(k, beta, delta, -0.01), IsRelNear(k * (delta + beta * 0.01), kRelFp));
  // v_n > 0 but slower than delta / beta = 0.02 m/s: reduced, still pushing.
  EXPECT_THAT(normalForce(k, beta, delta, 0.01), IsRelNear(k * (delta - beta * 0.01), kRelFp));
}

TEST(Penalty, NoTensionWhenDampingWouldPull) {
  const double k = kSeedStiffness_N_per_m, beta = 1e-3, delta = 2e-5;
  // Separating faster than delta / beta: k (delta - beta v) < 0 is clamped to zero.
  EXPECT_EQ(normalForce(k, beta, delta, 0.05), 0.0);
  EXPECT_EQ(normalForce(k, beta, delta, 1.0), 0.0);
  // Exactly at the threshold the force vanishes (up to rounding) and is never negative.
  EXPECT_GE(normalForce(k, beta, delta, delta / beta), 0.0);
  EXPECT_LE(normalForce(k, beta, delta, delta / beta), k * delta * 1e-12);
}

TEST(Penalty, PerNodeStiffnessIgnoresAreaAndShare) {
  PenaltySettings s;
  s.stiffness_N_per_m = kSeedStiffness_N_per_m;
  s.pressure_N_per_m3 = 1e12;  // present but unused
  EXPECT_EQ(nodeStiffness(s, 1e-6, 1.0), kSeedStiffness_N_per_m);
  EXPECT_EQ(nodeStiffness(s, 1e-9, 0.5), kSeedStiffness_N_per_m);
}

TEST(Penalty, PressureStiffnessIsKappaTimesAreaShare) {
  PenaltySettings s;
  s.law = StiffnessLaw::kPressure;
  s.pressure_N_per_m3 = 3e12;  // 3 MPa per mm of penetration
  EXPECT_THAT(nodeStiffness(s, 4e-8, 1.0), IsRelNear(3e12 * 4e-8, kRelFp));
  EXPECT_THAT(nodeStiffness(s, 4e-8, 0.5), IsRelNear(0.5 * 3e12 * 4e-8, kRelFp));
}

TEST(Penalty, PressureLawGivesKappaDeltaWhateverTheMeshDensity) {
  // Patch test: a flat grid pressed uniformly by delta. The force per unit area is kappa delta
  // for any grid, because the node areas partition the patch.
  PenaltySettings s;
  s.law = StiffnessLaw::kPressure;
  s.pressure_N_per_m3 = 2e12;
  const double delta = 3e-5, side = 0.01;
  for (const int cells : {1, 3, 10, 40}) {
    // The top face of a thin box is the patch: take its triangles only.
    const TriMesh box =
        makeBox(Vec3(0, -1e-3, 0), Vec3(side, 0, side), Eigen::Vector3i(cells, 1, cells));
    TriMesh patch;
    patch.vertices = box.vertices;
    for (std::size_t t = 0; t < box.triangleCount(); ++t)
      if (triangleNormal(box, t).y() > 0.5) patch.triangles.push_back(box.triangles[t]);
    double force = 0;
    const std::vector<double> areas = vertexAreas(patch);
    for (double a : areas) force += normalForce(nodeStiffness(s, a, 1.0), 0.0, delta, 0.0);
    // Sums of (cells + 1)^2 terms: 1e-12 relative.
    EXPECT_THAT(force / (side * side), IsRelNear(s.pressure_N_per_m3 * delta, 1e-12))
        << cells << " cells";
  }
}

}  // namespace
}  // namespace quern
