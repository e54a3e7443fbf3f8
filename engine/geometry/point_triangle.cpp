#include "engine/geometry/point_triangle.h"

namespace quern {

ClosestOnTriangle closestPointByRegions(const Vec3& p, const Vec3& a, const Vec3& b,
                                        const Vec3& c) {
  ClosestOnTriangle r;
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    r.point = a, r.u = 1, r.feature = TriangleFeature::kVertex0;
    return r;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    r.point = b, r.v = 1, r.feature = TriangleFeature::kVertex1;
    return r;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double t = d1 / (d1 - d3);
    r.point = a + t * ab, r.u = 1 - t, r.v = t, r.feature = TriangleFeature::kEdge01;
    return r;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    r.point = c, r.w = 1, r.feature = TriangleFeature::kVertex2;
    return r;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double t = d2 / (d2 - d6);
    r.point = a + t * ac, r.u = 1 - t, r.w = t, r.feature = TriangleFeature::kEdge20;
    return r;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    r.point = b + t * (c - b), r.v = 1 - t, r.w = t, r.feature = TriangleFeature::kEdge12;
    return r;
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom;
  const double w = vc * denom;
  r.point = a + ab * v + ac * w;
  r.u = 1 - v - w, r.v = v, r.w = w, r.feature = TriangleFeature::kFace;
  return r;
}

}  // namespace quern
