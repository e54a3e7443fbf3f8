// Exact closest point on a triangle to a point (closed form, Voronoi regions of the triangle).
//
// The point p projects into one of seven regions: the face, one of three edges or one of three
// vertices. Which one matters for the sign of the distance (angle-weighted pseudo-normals,
// Baerentzen & Aanaes 2005). Derivation: C. Ericson, Real-Time Collision Detection, 5.1.5.
#pragma once

#include <cstdint>

#include "engine/core/types.h"

namespace quern {

enum class TriangleFeature : std::uint8_t {
  kFace,
  kEdge01,
  kEdge12,
  kEdge20,
  kVertex0,
  kVertex1,
  kVertex2
};

struct ClosestOnTriangle {
  Vec3 point;
  double u = 0, v = 0, w = 0;  // barycentric weights of corners 0, 1, 2
  TriangleFeature feature = TriangleFeature::kFace;
};

// Ericson's region test for the whole boundary and face; PreparedTriangle::closest calls it when
// the projection falls outside the face.
ClosestOnTriangle closestPointByRegions(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// A triangle prepared for repeated closest-point queries: the projection onto its plane is
// tried first (most queries in contact land inside the face), the Voronoi regions of the
// boundary only when it falls outside.
struct PreparedTriangle {
  Vec3 a, ab, ac;
  double d00, d01, d11, inv_det;

  PreparedTriangle() = default;
  PreparedTriangle(const Vec3& a_, const Vec3& b, const Vec3& c)
      : a(a_), ab(b - a_), ac(c - a_), d00(ab.dot(ab)), d01(ab.dot(ac)), d11(ac.dot(ac)) {
    const double det = d00 * d11 - d01 * d01;
    inv_det = det > 0.0 ? 1.0 / det : 0.0;
  }
  ClosestOnTriangle closest(const Vec3& p) const {
    if (inv_det > 0.0) {
      const Vec3 ap = p - a;
      const double d20 = ap.dot(ab), d21 = ap.dot(ac);
      const double v = (d11 * d20 - d01 * d21) * inv_det;
      const double w = (d00 * d21 - d01 * d20) * inv_det;
      if (v > 0.0 && w > 0.0 && v + w < 1.0) {
        ClosestOnTriangle r;
        r.point = a + v * ab + w * ac;
        r.u = 1.0 - v - w, r.v = v, r.w = w, r.feature = TriangleFeature::kFace;
        return r;
      }
    }
    return closestPointByRegions(p, a, a + ab, a + ac);
  }
};

// The exact closest point, with the same arithmetic as a PreparedTriangle (so every search in the
// engine rounds alike).
inline ClosestOnTriangle closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                                const Vec3& c) {
  return PreparedTriangle(a, b, c).closest(p);
}

// Squared distance only: the hot path of the walk when only comparison is needed.
inline double squaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                        const Vec3& c) {
  return (closestPointOnTriangle(p, a, b, c).point - p).squaredNorm();
}

}  // namespace quern
