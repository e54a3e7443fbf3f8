// The rest-pose measures of tools/generators/human_occlusion.h against closed forms: two planar
// patches, the upper one tilted, whose smallest vertical gap and closest approach are known.
#include "tools/generators/human_occlusion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.h"

namespace quern::generators {
namespace {

using units::kMillimetre;
constexpr double mm = kMillimetre;

// A planar patch z = z0 + slope * x over [x0, x0 + size] x [0, size], n x n cells, triangles
// facing up (counter-clockwise seen from +z) or down.
TriMesh patch(double x0, double size, double z0, double slope, int n, bool up) {
  TriMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + size * i / n, y = size * j / n;
      m.vertices.push_back(Vec3(x, y, z0 + slope * (x - x0)));
    }
  auto at = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Tri a(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      const Tri b(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      m.triangles.push_back(up ? a : Tri(a[0], a[2], a[1]));
      m.triangles.push_back(up ? b : Tri(b[0], b[2], b[1]));
    }
  return m;
}

TEST(HumanOcclusion, HeightAtInterpolatesThePatchExactly) {
  const TriMesh m = patch(0, 4 * mm, 1 * mm, 0.25, 8, true);
  const FacetPlan plan(m, m.vertexCount(), 1 * mm);
  const auto z = plan.heightAt(1.3 * mm, 2.1 * mm, true);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(*z, 1 * mm + 0.25 * 1.3 * mm, 1e-15);               // a plane is its own interpolant
  EXPECT_FALSE(plan.heightAt(5 * mm, 1 * mm, true).has_value());  // outside its plan
}

TEST(HumanOcclusion, SmallestVerticalGapIsAtTheLowEdgeOfTheTiltedPatch) {
  // Lower z = 0 over x in [0, 4] mm; upper z = 0.3 mm + 0.1 x over x in [1, 5] mm: the overlap
  // is x in [1, 4] mm and the gap is smallest, 0.3 mm, at the upper patch's edge x = 1 mm.
  const TriMesh lower = patch(0, 4 * mm, 0, 0.0, 8, true);
  const TriMesh upper = patch(1 * mm, 4 * mm, 0.3 * mm, 0.1, 8, false);
  const VerticalGap g = minimumVerticalGap(FacetPlan(lower, lower.vertexCount(), 1 * mm),
                                           FacetPlan(upper, upper.vertexCount(), 1 * mm));
  EXPECT_NEAR(g.gap_m, 0.3 * mm, 1e-12);
  EXPECT_NEAR(g.where.x(), 1 * mm, 1e-12);
  EXPECT_GT(g.samples, 0u);
}

TEST(HumanOcclusion, PatchesThatDoNotOverlapInPlanHaveNoGap) {
  const TriMesh lower = patch(0, 1 * mm, 0, 0.0, 2, true);
  const TriMesh upper = patch(3 * mm, 1 * mm, 0.5 * mm, 0.0, 2, false);
  const VerticalGap g = minimumVerticalGap(FacetPlan(lower, lower.vertexCount(), 1 * mm),
                                           FacetPlan(upper, upper.vertexCount(), 1 * mm));
  EXPECT_TRUE(std::isinf(g.gap_m));
}

TEST(HumanOcclusion, ClosestApproachOfParallelPatchesIsTheirSeparation) {
  // Parallel planes 0.7 mm apart along z, overlapping in plan: the closest approach is exactly
  // 0.7 mm (point-to-triangle distance of a node above a facet), between points one above the
  // other.
  const TriMesh lower = patch(0, 2 * mm, 0, 0.0, 4, true);
  const TriMesh upper = patch(0.5 * mm, 2 * mm, 0.7 * mm, 0.0, 4, false);
  const Approach a = closestApproach(FacetPlan(lower, 1 * mm),
                                     FacetPlan(upper, upper.vertexCount(), 1 * mm), 2 * mm);
  EXPECT_NEAR(a.distance_m, 0.7 * mm, 1e-12);
  EXPECT_NEAR((a.on_upper - a.on_lower).norm(), a.distance_m, 1e-12);
  EXPECT_NEAR(std::abs(a.on_upper.z() - a.on_lower.z()), 0.7 * mm, 1e-12);
}

}  // namespace
}  // namespace quern::generators
