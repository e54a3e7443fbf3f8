// Bounding-volume hierarchy over the triangles of a static mesh (in its own body frame, so a rigid
// body never needs a refit). Serves the exact closest-point query that seeds the contact
// candidates, and line casts for the analysis.
//
// Bullet's btBvhTriangleMeshShape inflates every triangle box to at least 2 mm (measured:
// ../shared/notes/contact-kernel-findings.md), which at 0.2 mm spacing means 100+ triangles per
// query; this tree keeps exact boxes.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "engine/geometry/point_triangle.h"
#include "engine/geometry/tri_mesh.h"

namespace quern {

class AabbTree {
 public:
  AabbTree() = default;
  explicit AabbTree(const TriMesh& mesh, int leaf_size = 4);

  struct Hit {
    int triangle = -1;
    double distance_sq = std::numeric_limits<double>::infinity();
    ClosestOnTriangle closest;
    bool found() const { return triangle >= 0; }
  };
  // The closest triangle to p among those closer than max_distance (triangle = -1 if none).
  Hit closest(const Vec3& p, double max_distance = std::numeric_limits<double>::infinity()) const;

  struct LineHit {
    double s;  // p0 + s * d
    int triangle;
  };
  // Every crossing of the infinite line p0 + s d with the surface, sorted by s.
  std::vector<LineHit> intersectLine(const Vec3& p0, const Vec3& d) const;

  const Aabb& bounds() const { return nodes_.front().box; }
  bool empty() const { return nodes_.empty(); }

 private:
  struct Node {
    Aabb box;
    int first;  // leaf: first index into order_; inner: index of the left child (right = first+1)
    int count;  // > 0 for a leaf
  };
  void build(int node, int begin, int end, const std::vector<Vec3>& centroids, int leaf_size);

  std::vector<Node> nodes_;
  std::vector<int> order_;                    // triangle ids in leaf order
  std::vector<std::array<Vec3, 3>> corners_;  // corners in leaf order, for locality
  std::vector<PreparedTriangle> prepared_;  // the same triangles prepared for closest-point queries
};

}  // namespace quern
