#include "engine/collision/aabb_tree.h"

#include <algorithm>
#include <numeric>

#include "engine/core/tolerances.h"

namespace quern {

AabbTree::AabbTree(const TriMesh& mesh, int leaf_size) {
  const int n = static_cast<int>(mesh.triangleCount());
  if (n == 0) return;
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Vec3> centroids(n);
  corners_.resize(n);
  for (int t = 0; t < n; ++t) {
    corners_[t] = {mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)};
    centroids[t] = (corners_[t][0] + corners_[t][1] + corners_[t][2]) / 3.0;
  }
  nodes_.reserve(2 * (n / leaf_size + 1));
  nodes_.push_back({});
  build(0, 0, n, centroids, leaf_size);
  std::vector<std::array<Vec3, 3>> ordered(n);
  for (int i = 0; i < n; ++i) ordered[i] = corners_[order_[i]];
  corners_ = std::move(ordered);
  prepared_.resize(n);
  for (int i = 0; i < n; ++i)
    prepared_[i] = PreparedTriangle(corners_[i][0], corners_[i][1], corners_[i][2]);
}

void AabbTree::build(int node, int begin, int end, const std::vector<Vec3>& centroids,
                     int leaf_size) {
  Aabb box, centre_box;
  for (int i = begin; i < end; ++i) {
    for (const Vec3& c : corners_[order_[i]]) box.grow(c);
    centre_box.grow(centroids[order_[i]]);
  }
  nodes_[node].box = box;
  if (end - begin <= leaf_size) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  int axis;
  centre_box.extent().maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  const int left = static_cast<int>(nodes_.size());
  nodes_[node].first = left;
  nodes_[node].count = 0;
  nodes_.push_back({});
  nodes_.push_back({});
  build(left, begin, mid, centroids, leaf_size);
  build(left + 1, mid, end, centroids, leaf_size);
}

AabbTree::Hit AabbTree::closest(const Vec3& p, double max_distance) const {
  Hit best;
  if (nodes_.empty()) return best;
  best.distance_sq = max_distance * max_distance;
  if (!(nodes_[0].box.squaredDistance(p) < best.distance_sq)) return Hit{};
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.box.squaredDistance(p) >= best.distance_sq) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const ClosestOnTriangle q = prepared_[i].closest(p);
        const double d2 = (q.point - p).squaredNorm();
        if (d2 < best.distance_sq) {
          best.distance_sq = d2;
          best.triangle = order_[i];
          best.closest = q;
        }
      }
      continue;
    }
    // Visit the nearer child first so the bound tightens early.
    const int l = node.first;
    const double dl = nodes_[l].box.squaredDistance(p);
    const double dr = nodes_[l + 1].box.squaredDistance(p);
    if (dl < dr) {
      if (dr < best.distance_sq) stack[top++] = l + 1;
      if (dl < best.distance_sq) stack[top++] = l;
    } else {
      if (dl < best.distance_sq) stack[top++] = l;
      if (dr < best.distance_sq) stack[top++] = l + 1;
    }
  }
  if (best.triangle < 0) return Hit{};
  return best;
}

namespace {

// Slab test of the infinite line against a box.
bool lineHitsBox(const Aabb& box, const Vec3& p0, const Vec3& d) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (p0[i] < box.min[i] || p0[i] > box.max[i]) return false;
      continue;
    }
    double a = (box.min[i] - p0[i]) / d[i];
    double b = (box.max[i] - p0[i]) / d[i];
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
    if (lo > hi) return false;
  }
  return true;
}

}  // namespace

std::vector<AabbTree::LineHit> AabbTree::intersectLine(const Vec3& p0, const Vec3& d) const {
  std::vector<LineHit> hits;
  if (nodes_.empty()) return hits;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!lineHitsBox(node.box, p0, d)) continue;
    if (node.count == 0) {
      stack.push_back(node.first);
      stack.push_back(node.first + 1);
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      // Moeller-Trumbore without the s >= 0 restriction.
      const auto& c = corners_[i];
      const Vec3 e1 = c[1] - c[0];
      const Vec3 e2 = c[2] - c[0];
      const Vec3 h = d.cross(e2);
      const double det = e1.dot(h);
      if (det == 0.0) continue;
      const Vec3 s0 = p0 - c[0];
      const double u = s0.dot(h) / det;
      if (u < 0.0 || u > 1.0) continue;
      const Vec3 q = s0.cross(e1);
      const double v = d.dot(q) / det;
      if (v < 0.0 || u + v > 1.0) continue;
      hits.push_back({e2.dot(q) / det, order_[i]});
    }
  }
  std::sort(hits.begin(), hits.end(), [](const LineHit& a, const LineHit& b) { return a.s < b.s; });
  // A line through an edge or a vertex hits every triangle sharing it at the same point: that is
  // one crossing. Hits closer than the coincidence length along the line are merged.
  const double merge_s = tol::kCoincident_m / d.norm();
  std::size_t kept = 0;
  for (const LineHit& h : hits)
    if (kept == 0 || h.s - hits[kept - 1].s > merge_s) hits[kept++] = h;
  hits.resize(kept);
  return hits;
}

}  // namespace quern
