#include "tools/generators/human_occlusion.h"

#include <algorithm>
#include <cmath>

#include "engine/geometry/point_triangle.h"

namespace quern::generators {

namespace {

// Barycentric round-off: query nodes lie on the other surface's edges and vertices where the
// grids happen to coincide, and must count as inside.
constexpr double kBarycentricSlack = 1e-9;

}  // namespace

FacetPlan::FacetPlan(const TriMesh& mesh, std::size_t functional_vertices, double bucket_m)
    : mesh_(mesh), functional_(functional_vertices) {
  std::vector<std::size_t> facets;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Tri& f = mesh.triangles[t];
    if (static_cast<std::size_t>(f.maxCoeff()) < functional_vertices) facets.push_back(t);
  }
  index(facets, bucket_m);
}

FacetPlan::FacetPlan(const TriMesh& mesh, double bucket_m)
    : mesh_(mesh), functional_(mesh.vertexCount()) {
  std::vector<std::size_t> facets(mesh.triangleCount());
  for (std::size_t t = 0; t < facets.size(); ++t) facets[t] = t;
  index(facets, bucket_m);
}

void FacetPlan::index(const std::vector<std::size_t>& facets, double bucket_m) {
  for (std::size_t v = 0; v < functional_; ++v) box_.grow(mesh_.vertices[v]);
  cell_ = bucket_m;
  nx_ = static_cast<int>(box_.extent().x() / cell_) + 1;
  ny_ = static_cast<int>(box_.extent().y() / cell_) + 1;
  buckets_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
  for (std::size_t t : facets) {
    Aabb b;
    for (int k = 0; k < 3; ++k) b.grow(mesh_.corner(t, k));
    for (int i = cellX(b.min.x()); i <= cellX(b.max.x()); ++i)
      for (int j = cellY(b.min.y()); j <= cellY(b.max.y()); ++j)
        buckets_[static_cast<std::size_t>(i * ny_ + j)].push_back(t);
  }
}

int FacetPlan::cellX(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - box_.min.x()) / cell_)), 0, nx_ - 1);
}
int FacetPlan::cellY(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - box_.min.y()) / cell_)), 0, ny_ - 1);
}

std::optional<double> FacetPlan::heightAt(double x, double y, bool top) const {
  if (x < box_.min.x() || x > box_.max.x() || y < box_.min.y() || y > box_.max.y())
    return std::nullopt;
  std::optional<double> best;
  for (std::size_t t : buckets_[static_cast<std::size_t>(cellX(x) * ny_ + cellY(y))]) {
    const Vec3& a = mesh_.corner(t, 0);
    const Vec3& b = mesh_.corner(t, 1);
    const Vec3& c = mesh_.corner(t, 2);
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (det == 0.0) continue;  // a vertical facet has no height over a point
    const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
    const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
    if (u < -kBarycentricSlack || v < -kBarycentricSlack || u + v > 1.0 + kBarycentricSlack)
      continue;
    const double z = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
    if (!best || (top ? z > *best : z < *best)) best = z;
  }
  return best;
}

void FacetPlan::near(double x, double y, double r, std::vector<std::size_t>& out) const {
  out.clear();
  if (x + r < box_.min.x() || x - r > box_.max.x() || y + r < box_.min.y() || y - r > box_.max.y())
    return;
  for (int i = cellX(x - r); i <= cellX(x + r); ++i)
    for (int j = cellY(y - r); j <= cellY(y + r); ++j) {
      const auto& b = buckets_[static_cast<std::size_t>(i * ny_ + j)];
      out.insert(out.end(), b.begin(), b.end());
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

VerticalGap minimumVerticalGap(const FacetPlan& lower, const FacetPlan& upper) {
  VerticalGap g;
  auto consider = [&g](double gap, const Vec3& where) {
    ++g.samples;
    if (gap < g.gap_m) g.gap_m = gap, g.where = where;
  };
  for (std::size_t v = 0; v < lower.functionalVertices(); ++v) {
    const Vec3& p = lower.mesh().vertices[v];
    if (const auto z = upper.heightAt(p.x(), p.y(), false)) consider(*z - p.z(), p);
  }
  for (std::size_t v = 0; v < upper.functionalVertices(); ++v) {
    const Vec3& p = upper.mesh().vertices[v];
    if (const auto z = lower.heightAt(p.x(), p.y(), true)) consider(p.z() - *z, p);
  }
  return g;
}

Approach closestApproach(const FacetPlan& lower, const FacetPlan& upper, double search_m) {
  Approach best;
  std::vector<std::size_t> facets;
  auto scan = [&](const FacetPlan& nodes, const FacetPlan& target, bool nodes_lower) {
    for (std::size_t v = 0; v < nodes.functionalVertices(); ++v) {
      const Vec3& p = nodes.mesh().vertices[v];
      target.near(p.x(), p.y(), search_m, facets);
      for (std::size_t t : facets) {
        const Vec3 q =
            closestPointOnTriangle(p, target.mesh().corner(t, 0), target.mesh().corner(t, 1),
                                   target.mesh().corner(t, 2))
                .point;
        const double d = (q - p).norm();
        if (d < best.distance_m) {
          best.distance_m = d;
          best.on_lower = nodes_lower ? p : q;
          best.on_upper = nodes_lower ? q : p;
        }
      }
    }
  };
  scan(lower, upper, true);
  scan(upper, lower, false);
  return best;
}

}  // namespace quern::generators
