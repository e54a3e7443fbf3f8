// Measuring the rest pose of generated parts: vertical gaps between occlusal surfaces, and the
// closest approach of two articular surfaces.
//
// The engine's contact is node to surface, both ways (docs/architecture.md), so both measures are
// taken at the nodes of each surface against the facets of the other:
// - vertical gap: z_upper - z_lower at every node of either surface that lies over (or under)
//   the other's functional surface, the other interpolated linearly on its facets;
// - closest approach: the exact distance (closed-form point-triangle) from every node of each
//   surface to the other's facets.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "engine/geometry/tri_mesh.h"

namespace quern::generators {

// The facets of a mesh among its first `functional_vertices` vertices (the functional grid of a
// height-field solid), indexed by a bucket grid over their plan (x, y) boxes.
class FacetPlan {
 public:
  FacetPlan(const TriMesh& mesh, std::size_t functional_vertices, double bucket_m);
  // Every facet of the mesh (for a closed surface that is not a height field).
  FacetPlan(const TriMesh& mesh, double bucket_m);

  // Height of the facets over (x, y): the highest (`top`) or lowest facet covering the point.
  std::optional<double> heightAt(double x, double y, bool top) const;
  // Facets whose plan boxes come within r of (x, y) (each at most once per query bucket).
  void near(double x, double y, double r, std::vector<std::size_t>& out) const;
  const TriMesh& mesh() const { return mesh_; }
  std::size_t functionalVertices() const { return functional_; }
  const Aabb& box() const { return box_; }

 private:
  void index(const std::vector<std::size_t>& facets, double bucket_m);
  int cellX(double x) const;
  int cellY(double y) const;
  const TriMesh& mesh_;
  std::size_t functional_;
  Aabb box_;
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::size_t>> buckets_;
};

struct VerticalGap {
  double gap_m = std::numeric_limits<double>::infinity();  // no overlap: infinity
  std::size_t samples = 0;
  Vec3 where = Vec3::Zero();  // the node where the gap is smallest
};

// Smallest z_upper - z_lower over the overlap of two functional surfaces (the lower faces up).
VerticalGap minimumVerticalGap(const FacetPlan& lower, const FacetPlan& upper);

struct Approach {
  double distance_m = std::numeric_limits<double>::infinity();
  Vec3 on_lower = Vec3::Zero();  // closest points: a node of one, a facet point of the other
  Vec3 on_upper = Vec3::Zero();
};

// Closest approach of a lower surface (all facets and nodes) and an upper functional surface
// within search_m of each other in plan.
Approach closestApproach(const FacetPlan& lower, const FacetPlan& upper, double search_m);

}  // namespace quern::generators
