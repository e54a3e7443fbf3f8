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

#include <string>
#include <vector>

#include "engine/collision/aabb_tree.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/tri_mesh.h"

namespace quern {

struct SurfacePoint {
  int triangle = -1;
  Vec3 point = Vec3::Zero();    // closest point on the surface
  Vec3 normal = Vec3::Zero();   // outward unit direction of the distance gradient at p
  double signed_distance = 0;   // > 0 outside / in front, < 0 inside / behind
  double offset_m = 0;          // the surface's thickness offset at the closest point
  bool found() const { return triangle >= 0; }
};

class ContactSurface {
 public:
  // mesh_B: vertices in the body frame B. vertex_offset_m: one thickness offset per vertex.
  ContactSurface(TriMesh mesh_B, std::vector<double> vertex_offset_m);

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
  double boundRadius() const { return bound_radius_; }

  // Exact closest point by the BVH, searching no farther than max_distance.
  SurfacePoint closestByTree(const Vec3& p_B, double max_distance) const;
  // Closest point by descent from triangle `start` over triangle neighbourhoods. Exact whenever
  // the true closest triangle is reached by steps that each reduce the distance; the contact
  // candidates restart it from the BVH result after every list rebuild.
  SurfacePoint closestByWalk(const Vec3& p_B, int start, int max_steps = 64) const;

 private:
  SurfacePoint finish(const Vec3& p, int triangle, const ClosestOnTriangle& q) const;

  TriMesh mesh_;
  std::vector<double> node_area_m2_;
  std::vector<Vec3> node_vector_area_m2_;
  std::vector<double> node_offset_m_;
  double max_offset_m_ = 0;
  std::vector<Vec3> face_normal_;
  std::vector<std::array<Vec3, 3>> edge_normal_;  // edge k of triangle t joins corners k, k+1
  std::vector<Vec3> vertex_normal_;
  Adjacency vertex_triangles_;
  Adjacency triangle_neighbours_;
  AabbTree tree_;
  Vec3 bound_centre_ = Vec3::Zero();
  double bound_radius_ = 0;
};

}  // namespace quern
