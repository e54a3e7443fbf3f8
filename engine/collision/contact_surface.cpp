#include "engine/collision/contact_surface.h"

#include "engine/core/tolerances.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace quern {

ContactSurface::ContactSurface(TriMesh mesh_B, std::vector<double> vertex_offset_m,
                               std::vector<int> node_label, std::vector<int> triangle_label)
    : mesh_(std::move(mesh_B)),
      node_offset_m_(std::move(vertex_offset_m)),
      node_label_(std::move(node_label)),
      triangle_label_(std::move(triangle_label)) {
  node_label_.resize(mesh_.vertexCount(), 0);
  triangle_label_.resize(mesh_.triangleCount(), 0);
  node_offset_m_.resize(mesh_.vertexCount(), 0.0);
  max_offset_m_ = node_offset_m_.empty()
                      ? 0.0
                      : *std::max_element(node_offset_m_.begin(), node_offset_m_.end());
  node_area_m2_ = vertexAreas(mesh_);
  vertex_triangles_ = quern::vertexTriangles(mesh_);
  triangle_neighbours_ = triangleNeighbourhood(mesh_, vertex_triangles_);
  tree_ = AabbTree(mesh_);

  const std::size_t nt = mesh_.triangleCount();
  corner_offset_m_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) corner_offset_m_[t][k] = node_offset_m_[mesh_.triangles[t][k]];
  prepared_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
    prepared_[t] = PreparedTriangle(mesh_.corner(t, 0), mesh_.corner(t, 1), mesh_.corner(t, 2));
  face_normal_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) face_normal_[t] = triangleNormal(mesh_, t);
  node_vector_area_m2_.assign(mesh_.vertexCount(), Vec3::Zero());
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      node_vector_area_m2_[mesh_.triangles[t][k]] += triangleArea(mesh_, t) / 3.0 * face_normal_[t];

  // Edge pseudo-normals: the sum of the normals of the triangles sharing the edge.
  std::unordered_map<std::uint64_t, Vec3> edge_sum;
  edge_sum.reserve(nt * 2);
  auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
  };
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = edge_sum.try_emplace(
          key(mesh_.triangles[t][k], mesh_.triangles[t][(k + 1) % 3]), Vec3::Zero());
      it->second += face_normal_[t];
    }
  edge_normal_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      edge_normal_[t][k] =
          edge_sum[key(mesh_.triangles[t][k], mesh_.triangles[t][(k + 1) % 3])].normalized();
  // Boundary edges (used by one triangle) make the surface open.
  std::unordered_map<std::uint64_t, int> edge_uses;
  edge_uses.reserve(nt * 2);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      ++edge_uses[key(mesh_.triangles[t][k], mesh_.triangles[t][(k + 1) % 3])];
  boundary_edge_.assign(3 * nt, 0);
  boundary_vertex_.assign(mesh_.vertexCount(), 0);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k)
      if (edge_uses[key(mesh_.triangles[t][k], mesh_.triangles[t][(k + 1) % 3])] == 1) {
        boundary_edge_[3 * t + k] = 1;
        boundary_vertex_[mesh_.triangles[t][k]] =
            boundary_vertex_[mesh_.triangles[t][(k + 1) % 3]] = 1;
        open_ = true;
      }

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
  for (const Vec3& v : mesh_.vertices)
    bound_radius_m_ = std::max(bound_radius_m_, (v - bound_centre_).norm());
}

void ContactSurface::setOffsets(const std::vector<char>& which, double offset_m) {
  for (std::size_t i = 0; i < node_offset_m_.size(); ++i)
    if (which[i]) node_offset_m_[i] = offset_m;
  max_offset_m_ = node_offset_m_.empty()
                      ? 0.0
                      : *std::max_element(node_offset_m_.begin(), node_offset_m_.end());
  for (std::size_t t = 0; t < mesh_.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) corner_offset_m_[t][k] = node_offset_m_[mesh_.triangles[t][k]];
}

SurfacePoint ContactSurface::finish(const Vec3& p, int t, const ClosestOnTriangle& q) const {
  SurfacePoint sp;
  sp.triangle = t;
  sp.point = q.point;
  const std::array<double, 3>& offset = corner_offset_m_[t];
  sp.offset_m = q.u * offset[0] + q.v * offset[1] + q.w * offset[2];
  const Vec3 d = p - q.point;
  if (q.feature == TriangleFeature::kFace) {
    // Over the face the gradient of the signed distance is the face normal, on either side: exact,
    // and free of the rounding of p - q.
    sp.normal = face_normal_[t];
    sp.signed_distance = d.dot(sp.normal);
    return sp;
  }
  const Tri& tri = mesh_.triangles[t];
  Vec3 pseudo;
  switch (q.feature) {
    case TriangleFeature::kEdge01:
      pseudo = edge_normal_[t][0], sp.on_boundary = boundary_edge_[3 * t];
      break;
    case TriangleFeature::kEdge12:
      pseudo = edge_normal_[t][1], sp.on_boundary = boundary_edge_[3 * t + 1];
      break;
    case TriangleFeature::kEdge20:
      pseudo = edge_normal_[t][2], sp.on_boundary = boundary_edge_[3 * t + 2];
      break;
    case TriangleFeature::kVertex0:
      pseudo = vertex_normal_[tri[0]], sp.on_boundary = boundary_vertex_[tri[0]];
      break;
    case TriangleFeature::kVertex1:
      pseudo = vertex_normal_[tri[1]], sp.on_boundary = boundary_vertex_[tri[1]];
      break;
    default:
      pseudo = vertex_normal_[tri[2]], sp.on_boundary = boundary_vertex_[tri[2]];
      break;
  }
  const double len = d.norm();
  const double sign = d.dot(pseudo) >= 0.0 ? 1.0 : -1.0;
  sp.signed_distance = sign * len;
  // The gradient of the signed distance; closer than the coincidence length to an edge or vertex
  // the direction of p - q is rounding noise, and the pseudo-normal stands for it.
  sp.normal = len > tol::kCoincident_m ? Vec3(sign * d / len) : pseudo;
  return sp;
}

SurfacePoint ContactSurface::closestByTree(const Vec3& p_B, double max_distance) const {
  const AabbTree::Hit hit = tree_.closest(p_B, max_distance);
  if (!hit.found()) return SurfacePoint{};
  return finish(p_B, hit.triangle, hit.closest);
}

SurfacePoint ContactSurface::closestOnTriangle(const Vec3& p_B, int t) const {
  return finish(p_B, t, prepared_[t].closest(p_B));
}

double allowedTravel(double margin, double spread, double d) {
  if (!(margin > 0.0)) return 0.0;
  const double lipschitz = 0.5 * margin;
  if (!(d > 0.0)) return lipschitz;
  // margin - g s - 2 s^2 / (d - s) = 0  <=>  (2 - g) s^2 + (margin + g d) s - margin d = 0.
  const double a = 2.0 - spread, b = margin + spread * d, c = margin * d;
  const double root = a > 0.0 ? (-b + std::sqrt(b * b + 4.0 * a * c)) / (2.0 * a) : c / b;
  return std::max(lipschitz, root);
}

SurfacePoint ContactSurface::closestUnderBound(const Vec3& p_B, int start,
                                               NeighbourhoodBound& bound, double odometer,
                                               bool* must_walk) const {
  const ClosestOnTriangle best = prepared_[start].closest(p_B);
  const double d2_t = (best.point - p_B).squaredNorm();
  *must_walk = !bound.valid || odometer >= bound.far_until_m;
  if (*must_walk) return finish(p_B, start, best);
  for (int i = 0; i < bound.near_count; ++i) {
    if (odometer < bound.near_until_m[i]) continue;
    const int n = bound.near[i];
    const ClosestOnTriangle q = prepared_[n].closest(p_B);
    const double d2_n = (q.point - p_B).squaredNorm();
    if (d2_n < d2_t || (d2_n == d2_t && n < start)) {
      *must_walk = true;
      return finish(p_B, n, q);
    }
    const double d_t = std::sqrt(d2_t), d_n = std::sqrt(d2_n);
    const double spread =
        d_t > 0.0 && d_n > 0.0 ? ((p_B - q.point) / d_n - (p_B - best.point) / d_t).norm() : 2.0;
    bound.near_until_m[i] = odometer + allowedTravel(d_n - d_t, spread, d_t);
  }
  return finish(p_B, start, best);
}

SurfacePoint ContactSurface::closestByWalk(const Vec3& p_B, int start, int max_steps,
                                           NeighbourhoodBound* bound, double odometer) const {
  // The neighbours of the current triangle as last tested, for the bound.
  constexpr int kRingCapacity = 48;
  std::array<Vec3, kRingCapacity> ring_points;
  std::array<int, kRingCapacity> ring_ids;
  int current = start;
  ClosestOnTriangle best = prepared_[current].closest(p_B);
  double best_d2 = (best.point - p_B).squaredNorm();
  for (int step = 0; step < max_steps; ++step) {
    int best_index = current;
    int tested = 0;
    for (const int* it = triangle_neighbours_.begin(current);
         it != triangle_neighbours_.end(current); ++it) {
      const ClosestOnTriangle q = prepared_[*it].closest(p_B);
      const double d2 = (q.point - p_B).squaredNorm();
      if (tested < kRingCapacity) ring_points[tested] = q.point, ring_ids[tested] = *it;
      ++tested;
      // Ties go to the lower index, so the result does not depend on the starting triangle.
      if (d2 < best_d2 || (d2 == best_d2 && *it < best_index)) {
        best_d2 = d2;
        best = q;
        best_index = *it;
      }
    }
    if (best_index == current) {
      if (bound)
        *bound = this->bound(p_B, best, std::sqrt(best_d2), ring_points.data(), ring_ids.data(),
                             tested, kRingCapacity, odometer);
      return finish(p_B, current, best);
    }
    current = best_index;
  }
  if (bound) *bound = NeighbourhoodBound{};
  return SurfacePoint{};  // did not settle: the caller falls back to the tree
}

NeighbourhoodBound ContactSurface::bound(const Vec3& p, const ClosestOnTriangle& best, double d_t,
                                         const Vec3* points, const int* ids, int tested,
                                         int capacity, double odometer) const {
  NeighbourhoodBound b;
  if (tested > capacity || d_t == 0.0) return b;  // no bound: search every time
  const Vec3 u_t = (p - best.point) / d_t;
  double far_travel = std::numeric_limits<double>::infinity();
  for (int i = 0; i < tested; ++i) {
    const Vec3 d = p - points[i];
    const double d_n = d.norm();
    const double travel = allowedTravel(d_n - d_t, (d / d_n - u_t).norm(), d_t);
    if (d_n - d_t < NeighbourhoodBound::kNear_m) {
      if (b.near_count == NeighbourhoodBound::kNearCapacity) return NeighbourhoodBound{};
      b.near[b.near_count] = ids[i];
      b.near_until_m[b.near_count] = odometer + travel;
      ++b.near_count;
    } else {
      far_travel = std::min(far_travel, travel);
    }
  }
  b.far_until_m = odometer + far_travel;
  b.valid = true;
  return b;
}

}  // namespace quern
