// Exact closest point on a triangle to a point (closed form, Voronoi regions of the triangle).
//
// The point p projects into one of seven regions: the face, one of three edges or one of three
// vertices. Which one matters for the sign of the distance (angle-weighted pseudo-normals,
// Baerentzen & Aanaes 2005). Derivation: C. Ericson, Real-Time Collision Detection, 5.1.5.
#pragma once

#include <cstdint>

#include "engine/core/types.h"

namespace quern {

enum class TriangleFeature : std::uint8_t { kFace, kEdge01, kEdge12, kEdge20, kVertex0, kVertex1, kVertex2 };

struct ClosestOnTriangle {
  Vec3 point;
  double u = 0, v = 0, w = 0;  // barycentric weights of corners 0, 1, 2
  TriangleFeature feature = TriangleFeature::kFace;
};

ClosestOnTriangle closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Squared distance only: the hot path of the walk when only comparison is needed.
inline double squaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return (closestPointOnTriangle(p, a, b, c).point - p).squaredNorm();
}

}  // namespace quern
