// Reference computations the unit tests compare against: analytic signed distances, brute-force
// closest points, and the in-radius of a faceted sphere (which bounds its discretisation error).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/types.h"
#include "engine/geometry/point_triangle.h"
#include "engine/geometry/tri_mesh.h"

namespace quern::testing {

// Exact signed distance to the solid box [lo, hi] (negative inside).
inline double boxSignedDistance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  const Vec3 q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Outward gradient of the box signed distance (unique away from the medial axis and the box
// edges' normal cones are handled by the outside branch).
inline Vec3 boxGradient(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  const Vec3 d = p - c;
  const Vec3 q = d.cwiseAbs() - h;
  if (q.maxCoeff() > 0.0) {
    Vec3 g = q.cwiseMax(0.0);
    for (int i = 0; i < 3; ++i) g[i] = d[i] < 0 ? -g[i] : g[i];
    return g.normalized();
  }
  int axis;
  q.maxCoeff(&axis);
  Vec3 g = Vec3::Zero();
  g[axis] = d[axis] < 0 ? -1.0 : 1.0;
  return g;
}

// Smallest distance from `centre` to the plane of any triangle. For a convex mesh with every
// vertex on the sphere (centre, r), the ball of this radius lies inside the mesh, which lies inside
// the sphere: volume, inertia and signed distance of the mesh are bracketed by those two balls.
inline double inRadius(const TriMesh& mesh, const Vec3& centre) {
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Vec3 n = (mesh.corner(t, 1) - mesh.corner(t, 0))
                       .cross(mesh.corner(t, 2) - mesh.corner(t, 0))
                       .normalized();
    r = std::min(r, std::abs(n.dot(mesh.corner(t, 0) - centre)));
  }
  return r;
}

// Brute-force closest squared distance over every triangle.
inline double bruteForceDistanceSq(const TriMesh& mesh, const Vec3& p, int* triangle = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const double d2 =
        squaredDistanceToTriangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
    if (d2 < best) {
      best = d2;
      if (triangle) *triangle = static_cast<int>(t);
    }
  }
  return best;
}

}  // namespace quern::testing
