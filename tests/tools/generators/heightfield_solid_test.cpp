// Height-field solids: closed and outward for every footprint orientation and facing, and
// enclosing exactly the prism between the sampled surface and the back face.
#include "tools/generators/heightfield_solid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/core/tolerances.h"
#include "engine/core/units.h"
#include "engine/geometry/mesh_topology.h"

namespace quern::generators {
namespace {

using units::kMillimetre;
constexpr double mm = kMillimetre;

HeightFieldSolidSpec slab(double top_y, double back_y, HeightFieldSolidSpec::Facing facing) {
  HeightFieldSolidSpec s;
  s.origin_xz = Eigen::Vector2d(1.0 * mm, -2.0 * mm);
  s.edge_u_xz = Eigen::Vector2d(10.0 * mm, 0.0);
  s.edge_v_xz = Eigen::Vector2d(0.0, 6.0 * mm);
  s.cells_u = 20;
  s.cells_v = 12;
  s.back_spacing_m = 1.0 * mm;
  s.facing = facing;
  s.surface_y = [top_y](double, double) { return top_y; };
  s.back_y = [back_y](double, double) { return back_y; };
  return s;
}

void expectClosed(const TriMesh& m) {
  const MeshDiagnosis d = diagnose(m);
  EXPECT_TRUE(d.closedSolid()) << d.problems();
  EXPECT_EQ(d.degenerate_triangles, 0u);
  // Genus 0: a deformed box.
  EXPECT_EQ(m.triangleCount() + 4, 2 * m.vertexCount());
}

// Exact volume under the piecewise-linear surface on the functional grid (same diagonals as the
// mesh): each triangle's area times the mean of its corner heights above the back plane.
double gridVolume(const HeightFieldSolidSpec& s, double back_y) {
  double v = 0.0;
  const Eigen::Vector2d du = s.edge_u_xz / s.cells_u;
  const Eigen::Vector2d dv = s.edge_v_xz / s.cells_v;
  const double cell = std::abs(du.x() * dv.y() - du.y() * dv.x());
  auto h = [&](int i, int j) {
    const Eigen::Vector2d p = s.origin_xz + i * du + j * dv;
    return std::abs(s.surface_y(p.x(), p.y()) - back_y);
  };
  for (int i = 0; i < s.cells_u; ++i)
    for (int j = 0; j < s.cells_v; ++j)
      v += 0.5 * cell * (h(i, j) + h(i + 1, j + 1) + h(i + 1, j)) / 3.0 +
           0.5 * cell * (h(i, j) + h(i, j + 1) + h(i + 1, j + 1)) / 3.0;
  return v;
}

TEST(HeightFieldSolid, FlatSlabUpHasExactVolumeAndFunctionalGridFirst) {
  const HeightFieldSolidSpec s = slab(2.0 * mm, -3.0 * mm, HeightFieldSolidSpec::Facing::kUp);
  const TriMesh m = heightFieldSolid(s);
  expectClosed(m);
  // Planar faces: the divergence-theorem volume is exact up to round-off (relative 1e-12).
  EXPECT_NEAR(diagnose(m).signed_volume_m3, 10.0 * 6.0 * 5.0 * mm * mm * mm,
              1e-12 * 300.0 * mm * mm * mm);
  // Node (i, j) of the functional grid at index i (cells_v + 1) + j.
  const Vec3& p = m.vertices[3 * (s.cells_v + 1) + 5];
  EXPECT_NEAR(p.x(), 1.0 * mm + 3 * 0.5 * mm, tol::kCoincident_m);
  EXPECT_NEAR(p.z(), -2.0 * mm + 5 * 0.5 * mm, tol::kCoincident_m);
  EXPECT_EQ(p.y(), 2.0 * mm);
  // The back and walls are coarser than the functional grid.
  HeightFieldSolidSpec fine = s;
  fine.back_spacing_m = 0.0;
  const TriMesh f = heightFieldSolid(fine);
  expectClosed(f);
  EXPECT_LT(m.vertexCount() + functionalVertexCount(s) / 2, f.vertexCount());
}

TEST(HeightFieldSolid, FacingDownPutsTheSurfaceUnderneath) {
  const HeightFieldSolidSpec s = slab(2.0 * mm, 7.0 * mm, HeightFieldSolidSpec::Facing::kDown);
  const TriMesh m = heightFieldSolid(s);
  expectClosed(m);
  EXPECT_NEAR(diagnose(m).signed_volume_m3, 300.0 * mm * mm * mm, 1e-12 * 300.0 * mm * mm * mm);
  for (std::size_t v = 0; v < functionalVertexCount(s); ++v) EXPECT_EQ(m.vertices[v].y(), 2.0 * mm);
  // Triangles among the functional nodes face down.
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    const Tri& tri = m.triangles[t];
    if (static_cast<std::size_t>(tri.maxCoeff()) < functionalVertexCount(s)) {
      EXPECT_LT(triangleNormal(m, t).y(), 0.0);
    }
  }
}

TEST(HeightFieldSolid, MirroredAndShearedFootprintsAreClosed) {
  for (const auto facing :
       {HeightFieldSolidSpec::Facing::kUp, HeightFieldSolidSpec::Facing::kDown}) {
    HeightFieldSolidSpec s =
        slab(0.0, facing == HeightFieldSolidSpec::Facing::kUp ? -4.0 * mm : 4.0 * mm, facing);
    // Negative orientation: s runs along z, t along x.
    s.edge_u_xz = Eigen::Vector2d(0.0, 6.0 * mm);
    s.edge_v_xz = Eigen::Vector2d(10.0 * mm, 0.0);
    expectClosed(heightFieldSolid(s));
    // Sheared (a diverging tooth row).
    s.edge_u_xz = Eigen::Vector2d(10.0 * mm, -1.0 * mm);
    s.edge_v_xz = Eigen::Vector2d(0.0, 6.0 * mm);
    expectClosed(heightFieldSolid(s));
  }
}

TEST(HeightFieldSolid, SteepWavySurfaceEnclosesExactlyThePrism) {
  // Slopes up to 2 along the edges (steeper than any occlusal slope), coarse back and walls.
  HeightFieldSolidSpec s = slab(0.0, -5.0 * mm, HeightFieldSolidSpec::Facing::kUp);
  s.back_spacing_m = 3.0 * mm;
  s.surface_y = [](double x, double z) {
    return 1.0 * mm * std::sin(x / (0.5 * mm)) * std::cos(z / (0.7 * mm));
  };
  const TriMesh m = heightFieldSolid(s);
  expectClosed(m);
  // Vertical walls and a flat back: the enclosed volume is that under the sampled surface.
  const double expected = gridVolume(s, -5.0 * mm);
  EXPECT_NEAR(diagnose(m).signed_volume_m3, expected, 1e-10 * expected);
}

TEST(HeightFieldSolid, SmallFootprintFallsBackToAFineBack) {
  HeightFieldSolidSpec s = slab(1.0 * mm, 0.0, HeightFieldSolidSpec::Facing::kUp);
  s.cells_u = 1;
  s.cells_v = 2;
  s.back_spacing_m = 5.0 * mm;
  const TriMesh m = heightFieldSolid(s);
  expectClosed(m);
  EXPECT_NEAR(diagnose(m).signed_volume_m3, 60.0 * mm * mm * mm, 1e-12 * 60.0 * mm * mm * mm);
}

TEST(HeightFieldSolid, RejectsABackFaceInFrontOfTheSurface) {
  EXPECT_THROW(heightFieldSolid(slab(0.0, 1.0 * mm, HeightFieldSolidSpec::Facing::kUp)),
               std::invalid_argument);
  EXPECT_THROW(heightFieldSolid(slab(0.0, -1.0 * mm, HeightFieldSolidSpec::Facing::kDown)),
               std::invalid_argument);
  HeightFieldSolidSpec s = slab(0.0, -1.0 * mm, HeightFieldSolidSpec::Facing::kUp);
  s.edge_v_xz = s.edge_u_xz;
  EXPECT_THROW(heightFieldSolid(s), std::invalid_argument);
}

}  // namespace
}  // namespace quern::generators
