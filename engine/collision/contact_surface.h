// A region's surface compiled for contact queries, held in its body's frame: the mesh, its
// connectivity, pseudo-normals, per-node areas and thickness offsets, and a BVH.
//
// Signed distance. For a point p with closest point c on feature f of the mesh,
//   d(p) = sign((p - c) . N_f) |p - c|,
// where N_f is the angle-weighted pseudo-normal of f (the face normal, the mean of the two face
// normals at an edge, or the angle-weighted mean at a vertex). For a closed, outward-oriented
// surface this sign is exact (Baerentzen & Aanaes, IEEE TVCG 11(3), 2005). An open patch is
// one-sided: its front is the side its triangles face.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/collision/aabb_tree.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/tri_mesh.h"

namespace quern {

struct SurfacePoint {
  int triangle = -1;
  Vec3 point = Vec3::Zero();   // closest point on the surface
  Vec3 normal = Vec3::Zero();  // outward unit direction of the distance gradient at p
  double signed_distance = 0;  // > 0 outside / in front, < 0 inside / behind
  double offset_m = 0;         // the surface's thickness offset at the closest point
  bool on_boundary = false;    // the closest point is on an open surface's boundary edge or vertex
  bool found() const { return triangle >= 0; }
};

// How long the triangle t a walk ended on stays the closest of its neighbourhood, so that later
// queries after small motions need not search the neighbourhood again. For a neighbour n, with
// distances d_t <= d_n and unit gradients u_t, u_n at the query point: after the point moves by at
// most s,
//   d_n - d_t >= margin - 2 s                                   (each distance is 1-Lipschitz)
//   d_n - d_t >= margin - spread s - 2 s^2 / (d_t - s)          (u is 2/d-Lipschitz for convex
//   sets)
// with margin = d_n - d_t and spread = |u_n - u_t|, so n cannot be closer while either bound is
// positive (allowedTravel). Neighbours within kNear of d_t (ties at a shared edge or vertex, and
// near-ties) keep their own allowances and are re-tested when theirs runs out; the others share
// one. Travel is read off the candidate list's odometer. While every allowance holds the walk
// would stop at t at once, so evaluating t alone gives the walk's answer exactly.
struct NeighbourhoodBound {
  static constexpr int kNearCapacity = 8;
  static constexpr double kNear_m = 2e-6;  // speed only: any value keeps the search exact
  bool valid = false;
  double far_until_m = 0;  // odometer reading up to which no far neighbour can be closer
  int near_count = 0;
  std::array<int, kNearCapacity> near{};
  std::array<double, kNearCapacity> near_until_m{};
};

// The travel up to which one of the two bounds above stays positive.
double allowedTravel(double margin_m, double spread, double distance_m);

class ContactSurface {
 public:
  // mesh_B: vertices in the body frame B. vertex_offset_m: one thickness offset per vertex.
  // Labels (atom ids) per node and per triangle default to 0.
  ContactSurface(TriMesh mesh_B, std::vector<double> vertex_offset_m,
                 std::vector<int> node_label = {}, std::vector<int> triangle_label = {});

  int nodeLabel(std::size_t i) const { return node_label_[i]; }
  int triangleLabel(std::size_t t) const { return triangle_label_[t]; }
  // An open patch is one-sided: contact only in front of it (where its triangles face), not past
  // its boundary, and not deeper behind it than max_depth (beyond that a node is on the far side
  // of the bone, not in contact).
  bool open() const { return open_; }
  double maxDepth_m() const { return max_depth_m_; }
  void setOneSidedDepth(double max_depth_m) { max_depth_m_ = max_depth_m; }
  // Replaces the thickness offsets of the nodes for which `which` is true by `offset_m`.
  void setOffsets(const std::vector<char>& which, double offset_m);

  const TriMesh& mesh() const { return mesh_; }
  std::size_t nodeCount() const { return mesh_.vertexCount(); }
  const Vec3& node(std::size_t i) const { return mesh_.vertices[i]; }
  double nodeArea(std::size_t i) const { return node_area_m2_[i]; }
  // Vector area of the node's share of the surface: sum over incident triangles of A_t n_t / 3.
  // Its projection on a contact direction is the area the node presents to that contact (the
  // side walls of a punch present none to the plane it stands on).
  const Vec3& nodeVectorArea(std::size_t i) const { return node_vector_area_m2_[i]; }
  double nodeOffset(std::size_t i) const { return node_offset_m_[i]; }
  double maxOffset() const { return max_offset_m_; }
  const Adjacency& triangleNeighbours() const { return triangle_neighbours_; }
  const Adjacency& vertexTriangles() const { return vertex_triangles_; }
  const AabbTree& tree() const { return tree_; }
  // Bounding sphere of the nodes in frame B (centre, radius), for motion bounds.
  const Vec3& boundCentre() const { return bound_centre_; }
  double boundRadius_m() const { return bound_radius_m_; }

  // Exact closest point by the BVH, searching no farther than max_distance.
  SurfacePoint closestByTree(const Vec3& p_B, double max_distance) const;
  // Closest point by descent from triangle `start` over triangle neighbourhoods. Exact whenever
  // the true closest triangle is reached by steps that each reduce the distance; the contact
  // candidates restart it from the BVH result after every list rebuild.
  // With `bound`, also records how long the result stays the best of its neighbourhood, as
  // odometer readings from `odometer_m` on.
  SurfacePoint closestByWalk(const Vec3& p_B, int start, int max_steps = 64,
                             NeighbourhoodBound* bound = nullptr, double odometer_m = 0) const;
  // The closest point on one triangle, with its signed distance.
  SurfacePoint closestOnTriangle(const Vec3& p_B, int triangle) const;
  // Triangle `start` under a valid bound at odometer reading `odometer_m`: re-tests the near
  // neighbours whose allowance ran out. Sets *must_walk (and returns the closer neighbour) when
  // one of them is closer, or when the far allowance ran out.
  SurfacePoint closestUnderBound(const Vec3& p_B, int start, NeighbourhoodBound& bound,
                                 double odometer_m, bool* must_walk) const;

 private:
  SurfacePoint finish(const Vec3& p, int triangle, const ClosestOnTriangle& q) const;
  NeighbourhoodBound bound(const Vec3& p, const ClosestOnTriangle& best, double d_t,
                           const Vec3* points, const int* ids, int tested, int capacity,
                           double odometer_m) const;

  TriMesh mesh_;
  std::vector<PreparedTriangle> prepared_;  // each triangle prepared for the searches
  std::vector<double> node_area_m2_;
  std::vector<Vec3> node_vector_area_m2_;
  std::vector<double> node_offset_m_;
  std::vector<std::array<double, 3>> corner_offset_m_;  // node_offset_m_ at each triangle's corners
  std::vector<int> node_label_;
  std::vector<int> triangle_label_;
  std::vector<char> boundary_edge_;  // 3 per triangle: edge k (corners k, k+1) has one triangle
  std::vector<char> boundary_vertex_;
  bool open_ = false;
  double max_depth_m_ = std::numeric_limits<double>::infinity();
  double max_offset_m_ = 0;
  std::vector<Vec3> face_normal_;
  std::vector<std::array<Vec3, 3>> edge_normal_;  // edge k of triangle t joins corners k, k+1
  std::vector<Vec3> vertex_normal_;
  Adjacency vertex_triangles_;
  Adjacency triangle_neighbours_;
  AabbTree tree_;
  Vec3 bound_centre_ = Vec3::Zero();
  double bound_radius_m_ = 0;
};

}  // namespace quern
