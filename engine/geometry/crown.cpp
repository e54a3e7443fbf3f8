#include "engine/geometry/crown.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quern {

namespace {

using Vec2 = Eigen::Vector2d;

// Andrew's monotone chain, counter-clockwise.
std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); };
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// Distance from c along direction d to the boundary of a convex polygon containing c.
double reach(const std::vector<Vec2>& hull, const Vec2& c, const Vec2& d) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const Vec2 e = b - a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-30) continue;
    const Vec2 w = a - c;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den;
    const double s = (w.x() * d.y() - w.y() * d.x()) / den;
    if (t > 0 && s >= -1e-12 && s <= 1 + 1e-12) best = std::min(best, t);
  }
  return best;
}

}  // namespace

double toothHeight(const TriMesh& tooth, const Vec3& a) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& v : tooth.vertices) lo = std::min(lo, v.dot(a)), hi = std::max(hi, v.dot(a));
  return hi - lo;
}

TriMesh makeCrown(const TriMesh& tooth, double top_height_m, const CrownSettings& s) {
  const Vec3 a = s.occlusal_dir.normalized();
  const Vec3 u = a.unitOrthogonal(), w = a.cross(u);
  double base = std::numeric_limits<double>::infinity();
  std::vector<Vec2> projected;
  for (const Vec3& v : tooth.vertices) {
    base = std::min(base, v.dot(a));
    projected.emplace_back(v.dot(u), v.dot(w));
  }
  const std::vector<Vec2> hull = convexHull(projected);
  if (hull.size() < 3) throw std::invalid_argument("the tooth has no footprint");
  Vec2 c = Vec2::Zero();
  for (const Vec2& h : hull) c += h;
  c /= static_cast<double>(hull.size());
  const double top = base + top_height_m;
  const double pi = 3.14159265358979323846;
  auto point = [&](const Vec2& q, double height) { return Vec3(q.x() * u + q.y() * w + height * a); };

  TriMesh m;
  // Occlusal table: centre vertex, rings 1..R; wall: the rim down to the base; base: centre + rim.
  m.vertices.push_back(point(c, top));
  std::vector<double> rim_reach(s.segments);
  for (int j = 0; j < s.segments; ++j) {
    const double theta = 2.0 * pi * j / s.segments;
    const Vec2 d(std::cos(theta), std::sin(theta));
    rim_reach[j] = std::max(0.0, reach(hull, c, d) - s.inset_m);
  }
  for (int i = 1; i <= s.rings; ++i) {
    const double r = static_cast<double>(i) / s.rings;
    for (int j = 0; j < s.segments; ++j) {
      const double theta = 2.0 * pi * j / s.segments;
      const Vec2 q = c + r * rim_reach[j] * Vec2(std::cos(theta), std::sin(theta));
      m.vertices.push_back(point(q, top - s.dome_depth_m * r * r));
    }
  }
  const int rim = 1 + (s.rings - 1) * s.segments;  // first vertex of the outer ring
  const int bottom_rim = static_cast<int>(m.vertices.size());
  for (int j = 0; j < s.segments; ++j) {
    const Vec3& v = m.vertices[rim + j];
    m.vertices.push_back(v - (v.dot(a) - base) * a);
  }
  const int bottom_centre = static_cast<int>(m.vertices.size());
  m.vertices.push_back(point(c, base));
  auto ring = [&](int i, int j) { return 1 + (i - 1) * s.segments + ((j % s.segments) + s.segments) % s.segments; };
  // (u, w, a) is right-handed, so counter-clockwise in (u, w) faces +a.
  for (int j = 0; j < s.segments; ++j) m.triangles.emplace_back(0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i < s.rings; ++i)
    for (int j = 0; j < s.segments; ++j) {
      m.triangles.emplace_back(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      m.triangles.emplace_back(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  for (int j = 0; j < s.segments; ++j) {
    const int t0 = rim + j, t1 = rim + (j + 1) % s.segments;
    const int b0 = bottom_rim + j, b1 = bottom_rim + (j + 1) % s.segments;
    m.triangles.emplace_back(t0, b0, b1);
    m.triangles.emplace_back(t0, b1, t1);
    m.triangles.emplace_back(bottom_centre, b1, b0);
  }
  return m;
}

}  // namespace quern
