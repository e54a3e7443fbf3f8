// The functionally generated path on a closed form. A crown block C (6 x 6 mm footprint, x and z
// in [-3, 3] mm) stands with its top at y = 0.3 mm, raised 0.3 mm into an upper block U whose
// bottom face lies at y = 0 over x in [-1.1, 1.1] mm. The crown slides along x by t in
// [-1, 1] mm, so U sweeps the band |x| <= 2.1 mm of the crown. Every crown vertex in the band
// (widened to the crown's next vertex, below) above y = -c must end at y = -c (the antagonist's
// face, less the clearance c), every other vertex must stay where it was, and the carved crown must
// be a valid solid that no longer comes within c of U anywhere along the motion.
#include "engine/analysis/functional_carving.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.h"
#include "engine/geometry/primitives.h"

namespace quern {
namespace {

using units::kMillimetre;

constexpr double kClearance_m = 0.02 * kMillimetre;
// U's edge sweeps to |x| = 2.1 mm: the crown's vertices up to 2.0 mm lie under U's face.
constexpr double kBand_m = 2.0 * kMillimetre;
// U's edge nodes at 2.1 mm lie inside the crown's top triangles between 2.0 and 2.25 mm, which
// sink by the depth above the triangle's plane: the vertices at 2.25 mm sink too, by no more than
// the band (the plane's estimate on a triangle already tilted by the band's carving, within 15
// um), or not at all where the triangle's diagonal leaves them out.
constexpr double kEdge_m = 2.25 * kMillimetre;

struct Case {
  // Rows of the crown's walls at y = 0.3, -0.05, ... mm: the row below the top is clear of U by
  // more than the clearance, so only the top is in the envelope.
  TriMesh crown = makeBox(Vec3(-3, -4.6, -3) * kMillimetre, Vec3(3, 0.3, 3) * kMillimetre,
                          Eigen::Vector3i(24, 14, 24));
  ContactSurface upper{makeBox(Vec3(-1.1, 0, -10) * kMillimetre, Vec3(1.1, 5, 10) * kMillimetre,
                               Eigen::Vector3i(11, 10, 40)),
                       {}};
  std::vector<Iso3> X_WS;
  CarvingSettings settings;
  Case() {
    for (int k = -10; k <= 10; ++k) {
      Iso3 X = Iso3::Identity();
      X.translation() = Vec3(0.1 * k * kMillimetre, 0, 0);
      X_WS.push_back(X);
    }
    settings.axis_S = Vec3::UnitY();
    settings.clearance_m = kClearance_m;
  }
};

TEST(FunctionalCarving, CarvesTheRaisedCrownByItsRiseWhereSweptAndNowhereElse) {
  Case c;
  // The vertices' own depths (exact against U's flat face). U's edge nodes entering the top's
  // triangles sink those by the plane estimate, up to 13 um more at the band's edge (the next
  // test carves with them).
  c.settings.antagonist_nodes = false;
  const CarvingResult r = carveAlongMotion(c.crown, c.upper, c.X_WS, c.settings);
  int in_band = 0;
  for (std::size_t i = 0; i < c.crown.vertexCount(); ++i) {
    const Vec3& before = c.crown.vertices[i];
    const bool top = before.y() > -kClearance_m;
    if (top && std::abs(std::abs(before.x()) - kEdge_m) < 1e-9) {
      EXPECT_GE(r.carved_S.vertices[i].y(), -kClearance_m - 15e-6);
      continue;
    }
    const bool swept = std::abs(before.x()) <= kBand_m + 1e-9 && top;
    const double want_y = swept ? -kClearance_m : before.y();
    in_band += swept;
    // A pass stops when no vertex needs more than the tolerance (1 um); against U's flat face
    // the depth along the axis is exact, so the carved height is within it (2 um: the
    // tolerance plus the last pass's rounding).
    EXPECT_NEAR(r.carved_S.vertices[i].y(), want_y, 2e-6)
        << "vertex " << i << " at x " << before.x() / kMillimetre << " mm";
    EXPECT_DOUBLE_EQ(r.carved_S.vertices[i].x(), before.x());
    EXPECT_DOUBLE_EQ(r.carved_S.vertices[i].z(), before.z());
  }
  // 17 columns (x = -2 ... 2 mm) of 25 top vertices, and some of the two edge columns'.
  EXPECT_EQ(in_band, 17 * 25);
  EXPECT_GE(r.carved_vertices, in_band);
  EXPECT_LE(r.carved_vertices, 19 * 25);
  EXPECT_NEAR(r.max_removed_m, 0.3 * kMillimetre + kClearance_m, 2e-6);
}

// U's bottom nodes at z = +-3 mm lie on the crown's side walls: sinking the walls would not clear
// them, so they must be left alone (they once dragged the wall rows down and turned 4 triangles
// over).
TEST(FunctionalCarving, CarvedCrownIsAValidSolidFreeOfTheEnvelope) {
  Case c;
  const CarvingResult r = carveAlongMotion(c.crown, c.upper, c.X_WS, c.settings);
  EXPECT_TRUE(r.closed_solid);
  EXPECT_EQ(r.flipped_triangles, 0);
  EXPECT_EQ(r.clamped_vertices, 0);
  EXPECT_LE(r.shortfall_m, c.settings.tolerance_m);
  // Measured again from scratch: nothing along the motion comes within the clearance.
  for (double d : carvingDepths(r.carved_S, c.upper, c.X_WS, c.settings))
    EXPECT_LE(d, c.settings.tolerance_m);
  // The removed volume: between the band's 4.25 mm (the vertices' 4 mm plus half of the sloped
  // cell on each side) and 4.75 mm (with the edge columns) x 6 mm x 0.32 mm.
  const double mm3 = std::pow(kMillimetre, 3);
  EXPECT_GE(r.volume_removed_m3, 4.25 * 6 * 0.32 * mm3 * 0.99);
  EXPECT_LE(r.volume_removed_m3, 4.75 * 6 * 0.32 * mm3 * 1.01);
}

TEST(FunctionalCarving, VerticesAloneLeaveAValidSolidFreeOfTheEnvelope) {
  Case c;
  c.settings.antagonist_nodes = false;
  const CarvingResult r = carveAlongMotion(c.crown, c.upper, c.X_WS, c.settings);
  EXPECT_TRUE(r.closed_solid);
  EXPECT_EQ(r.flipped_triangles, 0);
  EXPECT_LE(r.shortfall_m, c.settings.tolerance_m);
  // The band's 4.25 mm (the vertices' 4 mm plus half of the sloped cell on each side) x 6 mm x
  // 0.32 mm, and the wedges of the side walls' top cells at z = +-3 mm, whose top edge sinks with
  // the band (0.16 % more: 1 % bounds them).
  const double slab_m3 = 4.25 * 6 * 0.32 * std::pow(kMillimetre, 3);
  EXPECT_GE(r.volume_removed_m3, slab_m3);
  EXPECT_LE(r.volume_removed_m3, 1.01 * slab_m3);
}

TEST(FunctionalCarving, LeavesACrownClearOfTheMotionUntouched) {
  Case c;
  for (Iso3& X : c.X_WS) X.translation().y() -= 0.35 * kMillimetre;  // 0.05 mm below U's face
  const CarvingResult r = carveAlongMotion(c.crown, c.upper, c.X_WS, c.settings);
  EXPECT_EQ(r.carved_vertices, 0);
  EXPECT_EQ(r.volume_removed_m3, 0.0);
}

TEST(FunctionalCarving, HoldsTheCarvingAboveTheMinimumHeight) {
  Case c;
  c.settings.min_height_m = 4.85 * kMillimetre;  // the top may sink by 0.05 mm at most
  const CarvingResult r = carveAlongMotion(c.crown, c.upper, c.X_WS, c.settings);
  EXPECT_NEAR(r.max_removed_m, 0.05 * kMillimetre, 1e-9);
  EXPECT_GE(r.clamped_vertices, 17 * 25);
  EXPECT_NEAR(r.shortfall_m, 0.27 * kMillimetre, 2e-6);  // what is left: 0.32 - 0.05 mm
}

}  // namespace
}  // namespace quern
