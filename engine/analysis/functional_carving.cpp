#include "engine/analysis/functional_carving.h"

#include <algorithm>
#include <cmath>

#include "engine/core/parallel.h"
#include "engine/geometry/mass_properties.h"
#include "engine/geometry/mesh_topology.h"

namespace quern {

namespace {

Bound boundOf(const TriMesh& mesh) {
  const Aabb box = boundingBox(mesh);
  Bound b;
  b.centre_S = 0.5 * (box.min + box.max);
  for (const Vec3& v : mesh.vertices) b.radius_m = std::max(b.radius_m, (v - b.centre_S).norm());
  return b;
}

// The samples at which the antagonist comes within the crown's bounding sphere plus the
// clearance: the others cannot carve anything.
std::vector<int> nearSamples(const Bound& b, const ContactSurface& antagonist_W,
                             std::span<const Iso3> X_WS, double clearance_m) {
  std::vector<int> out;
  for (std::size_t k = 0; k < X_WS.size(); ++k) {
    const SurfacePoint q =
        antagonist_W.closestByTree(X_WS[k] * b.centre_S, b.radius_m + clearance_m);
    if (q.found() && q.signed_distance < b.radius_m + clearance_m)
      out.push_back(static_cast<int>(k));
  }
  return out;
}

int flippedTriangles(const TriMesh& before, const TriMesh& after) {
  int flipped = 0;
  for (std::size_t t = 0; t < before.triangleCount(); ++t)
    if (triangleNormal(before, t).dot(triangleNormal(after, t)) <= 0.0) ++flipped;
  return flipped;
}

}  // namespace

void antagonistNodeDepths(const TriMesh& crown_S, const ContactSurface& antagonist_W,
                          std::span<const Iso3> X_WS, std::span<const int> samples, const Bound& b,
                          const CarvingSettings& s, std::vector<double>& depth) {
  const ContactSurface crown(crown_S, {});
  const double min_cos = std::cos(kSteepestWall_rad);
  const double reach_m = 2.0 * b.radius_m + s.clearance_m;
  for (int k : samples) {
    const Iso3 X_SW = X_WS[k].inverse();
    for (std::size_t j = 0; j < antagonist_W.nodeCount(); ++j) {
      const Vec3 p_S = X_SW * antagonist_W.node(j);
      if ((p_S - b.centre_S).norm() > b.radius_m + s.clearance_m) continue;
      const SurfacePoint q = crown.closestByTree(p_S, reach_m);
      if (!q.found() || q.signed_distance >= s.clearance_m) continue;
      // Sinking a wall along the axis does not move it away from a node beside it.
      const double cos = std::abs(q.normal.dot(s.axis_S));
      if (cos < min_cos) continue;
      const double need = (s.clearance_m - q.signed_distance) / cos;
      for (int v : crown_S.triangles[static_cast<std::size_t>(q.triangle)])
        depth[static_cast<std::size_t>(v)] = std::max(depth[static_cast<std::size_t>(v)], need);
    }
  }
}

double sinkingToClear(const ContactSurface& antagonist_W, const Vec3& p_W, const Vec3& a_W,
                      double reach_m, const CarvingSettings& s) {
  double sink = 0;
  for (int step = 0; step < kMaxMarchSteps; ++step) {
    const SurfacePoint q = antagonist_W.closestByTree(p_W - sink * a_W, reach_m);
    if (!q.found() || q.signed_distance >= s.clearance_m) return sink;
    // 1-Lipschitz: the gap cannot reach c before the point has moved by c - g.
    sink += s.clearance_m - q.signed_distance + 0.5 * s.tolerance_m;
  }
  return sink;
}

std::vector<double> carvingDepths(const TriMesh& crown_S, const ContactSurface& antagonist_W,
                                  std::span<const Iso3> X_WS, const CarvingSettings& s) {
  const Bound b = boundOf(crown_S);
  const std::vector<int> samples = nearSamples(b, antagonist_W, X_WS, s.clearance_m);
  // No vertex of a crown lies deeper inside its antagonist than the crown is large.
  const double reach_m = 2.0 * b.radius_m + s.clearance_m;
  const int n = static_cast<int>(crown_S.vertexCount());
  std::vector<double> depth(crown_S.vertexCount(), 0.0);
  // Each vertex writes its own slot: the result does not depend on the thread count.
#pragma omp parallel for schedule(dynamic, kParallelChunk) if (n >= kParallelMinimum)
  for (int i = 0; i < n; ++i) {
    double need = 0;
    for (int k : samples) {
      const Vec3 p_W = X_WS[k] * crown_S.vertices[i];
      need = std::max(need,
                      sinkingToClear(antagonist_W, p_W, X_WS[k].linear() * s.axis_S, reach_m, s));
    }
    depth[i] = need;
  }
  if (s.antagonist_nodes) antagonistNodeDepths(crown_S, antagonist_W, X_WS, samples, b, s, depth);
  return depth;
}

CarvingResult carveAlongMotion(const TriMesh& crown_S, const ContactSurface& antagonist_W,
                               std::span<const Iso3> X_WS, const CarvingSettings& s) {
  CarvingResult r;
  r.carved_S = crown_S;
  r.removed_m.assign(crown_S.vertexCount(), 0.0);
  double base = std::numeric_limits<double>::infinity();
  for (const Vec3& v : crown_S.vertices) base = std::min(base, v.dot(s.axis_S));
  std::vector<char> clamped(crown_S.vertexCount(), 0);
  for (r.passes = 0; r.passes < s.max_passes; ++r.passes) {
    const std::vector<double> need = carvingDepths(r.carved_S, antagonist_W, X_WS, s);
    r.shortfall_m = 0;
    for (std::size_t i = 0; i < need.size(); ++i)
      if (!clamped[i]) r.shortfall_m = std::max(r.shortfall_m, need[i]);
    if (r.shortfall_m <= s.tolerance_m) break;
    for (std::size_t i = 0; i < need.size(); ++i) {
      if (clamped[i] || need[i] <= 0.0) continue;
      Vec3& v = r.carved_S.vertices[i];
      const double room = v.dot(s.axis_S) - (base + s.min_height_m);
      const double sink = std::min(need[i], std::max(room, 0.0));
      if (sink < need[i]) clamped[i] = 1;
      v -= sink * s.axis_S;
      r.removed_m[i] += sink;
    }
  }
  // Out of passes (or clamped vertices): measure what the last carving left, everywhere.
  r.shortfall_m = 0;
  for (double d : carvingDepths(r.carved_S, antagonist_W, X_WS, s))
    r.shortfall_m = std::max(r.shortfall_m, d);
  for (std::size_t i = 0; i < r.removed_m.size(); ++i) {
    r.clamped_vertices += clamped[i];
    if (r.removed_m[i] > 0) ++r.carved_vertices;
    if (r.removed_m[i] > r.max_removed_m) r.max_removed_m = r.removed_m[i], r.max_vertex = int(i);
  }
  const MeshDiagnosis d = diagnose(r.carved_S);
  r.closed_solid = d.closedSolid();
  r.flipped_triangles = flippedTriangles(crown_S, r.carved_S);
  r.volume_removed_m3 = diagnose(crown_S).signed_volume_m3 - d.signed_volume_m3;
  return r;
}

}  // namespace quern
