#include "engine/collision/contact_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace quern {

ContactSurface::ContactSurface(TriMesh mesh_B, std::vector<double> vertex_offset_m)
    : mesh_(std::move(mesh_B)), node_offset_m_(std::move(vertex_offset_m)) {
  node_offset_m_.resize(mesh_.vertexCount(), 0.0);
  max_offset_m_ = node_offset_m_.empty() ? 0.0 : *std::max_element(node_offset_m_.begin(), node_offset_m_.end());
  node_area_m2_ = vertexAreas(mesh_);
  vertex_triangles_ = quern::vertexTriangles(mesh_);
  triangle_neighbours_ = triangleNeighbourhood(mesh_, vertex_triangles_);
  tree_ = AabbTree(mesh_);

  const std::size_t nt = mesh_.triangleCount();
  face_normal_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) face_normal_[t] = triangleNormal(mesh_, t);
  node_vector_area_m2_.assign(mesh_.vertexCount(), Vec3::Zero());
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) node_vector_area_m2_[mesh_.triangles[t][k]] += triangleArea(mesh_, t) / 3.0 * face_normal_[t];

  // Edge pseudo-normals: the sum of the normals of the triangles sharing the edge.
  std::unordered_map<std::uint64_t, Vec3> edge_sum;
  edge_sum.reserve(nt * 2);
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = edge_sum.try_emplace(key(mesh_.triangles[t][k], mesh_.triangles[t][(k + 1) % 3]), Vec3::Zero());
      it->second += face_normal_[t];
    }
  edge_normal_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      edge_normal_[t][k] = edge_sum[key(mesh_.triangles[t][k], mesh_.triangles[t][(k + 1) % 3])].normalized();

  // Vertex pseudo-normals, weighted by the incident angle.
  vertex_normal_.assign(mesh_.vertexCount(), Vec3::Zero());
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = mesh_.corner(t, (k + 1) % 3) - mesh_.corner(t, k);
      const Vec3 e2 = mesh_.corner(t, (k + 2) % 3) - mesh_.corner(t, k);
      const double n1 = e1.norm(), n2 = e2.norm();
      if (n1 == 0.0 || n2 == 0.0) continue;
      const double angle = std::acos(std::clamp(e1.dot(e2) / (n1 * n2), -1.0, 1.0));
      vertex_normal_[mesh_.triangles[t][k]] += angle * face_normal_[t];
    }
  for (Vec3& n : vertex_normal_) n.normalize();

  // Bounding sphere about the box centre.
  const Aabb box = boundingBox(mesh_);
  bound_centre_ = box.empty() ? Vec3::Zero() : box.centre();
  for (const Vec3& v : mesh_.vertices) bound_radius_ = std::max(bound_radius_, (v - bound_centre_).norm());
}

SurfacePoint ContactSurface::finish(const Vec3& p, int t, const ClosestOnTriangle& q) const {
  SurfacePoint sp;
  sp.triangle = t;
  sp.point = q.point;
  const Tri& tri = mesh_.triangles[t];
  Vec3 pseudo;
  switch (q.feature) {
    case TriangleFeature::kFace: pseudo = face_normal_[t]; break;
    case TriangleFeature::kEdge01: pseudo = edge_normal_[t][0]; break;
    case TriangleFeature::kEdge12: pseudo = edge_normal_[t][1]; break;
    case TriangleFeature::kEdge20: pseudo = edge_normal_[t][2]; break;
    case TriangleFeature::kVertex0: pseudo = vertex_normal_[tri[0]]; break;
    case TriangleFeature::kVertex1: pseudo = vertex_normal_[tri[1]]; break;
    case TriangleFeature::kVertex2: pseudo = vertex_normal_[tri[2]]; break;
  }
  const Vec3 d = p - q.point;
  const double len = d.norm();
  const double sign = d.dot(pseudo) >= 0.0 ? 1.0 : -1.0;
  sp.signed_distance = sign * len;
  // The gradient of the signed distance; on the surface itself it is the pseudo-normal.
  sp.normal = len > 0.0 ? Vec3(sign * d / len) : pseudo;
  sp.offset_m = q.u * node_offset_m_[tri[0]] + q.v * node_offset_m_[tri[1]] + q.w * node_offset_m_[tri[2]];
  return sp;
}

SurfacePoint ContactSurface::closestByTree(const Vec3& p_B, double max_distance) const {
  const AabbTree::Hit hit = tree_.closest(p_B, max_distance);
  if (!hit.found()) return SurfacePoint{};
  return finish(p_B, hit.triangle, hit.closest);
}

SurfacePoint ContactSurface::closestByWalk(const Vec3& p_B, int start, int max_steps) const {
  int current = start;
  ClosestOnTriangle best = closestPointOnTriangle(p_B, mesh_.corner(current, 0), mesh_.corner(current, 1), mesh_.corner(current, 2));
  double best_d2 = (best.point - p_B).squaredNorm();
  for (int step = 0; step < max_steps; ++step) {
    int best_index = current;
    for (const int* it = triangle_neighbours_.begin(current); it != triangle_neighbours_.end(current); ++it) {
      const ClosestOnTriangle q = closestPointOnTriangle(p_B, mesh_.corner(*it, 0), mesh_.corner(*it, 1), mesh_.corner(*it, 2));
      const double d2 = (q.point - p_B).squaredNorm();
      // Ties go to the lower index, so the result does not depend on the starting triangle.
      if (d2 < best_d2 || (d2 == best_d2 && *it < best_index)) {
        best_d2 = d2;
        best = q;
        best_index = *it;
      }
    }
    if (best_index == current) return finish(p_B, current, best);
    current = best_index;
  }
  return SurfacePoint{};  // did not settle: the caller falls back to the tree
}

}  // namespace quern
