#include "engine/geometry/mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "engine/core/tolerances.h"

namespace quern {

Adjacency vertexTriangles(const TriMesh& mesh) {
  Adjacency adj;
  adj.offsets.assign(mesh.vertexCount() + 1, 0);
  for (const Tri& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++adj.offsets[t[k] + 1];
  std::partial_sum(adj.offsets.begin(), adj.offsets.end(), adj.offsets.begin());
  adj.items.resize(adj.offsets.back());
  std::vector<int> fill(adj.offsets.begin(), adj.offsets.end() - 1);
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i)
    for (int k = 0; k < 3; ++k) adj.items[fill[mesh.triangles[i][k]]++] = static_cast<int>(i);
  return adj;
}

Adjacency triangleNeighbourhood(const TriMesh& mesh, const Adjacency& vt) {
  Adjacency adj;
  adj.offsets.reserve(mesh.triangleCount() + 1);
  std::vector<int> ring;
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
    ring.clear();
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[i][k];
      for (const int* it = vt.begin(v); it != vt.end(v); ++it)
        if (*it != static_cast<int>(i)) ring.push_back(*it);
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    adj.items.insert(adj.items.end(), ring.begin(), ring.end());
    adj.offsets.push_back(static_cast<int>(adj.items.size()));
  }
  return adj;
}

std::vector<int> triangleComponents(const TriMesh& mesh, int* component_count) {
  // Union-find over vertices, then label triangles by their first vertex's root.
  std::vector<int> parent(mesh.vertexCount());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Tri& t : mesh.triangles) {
    const int a = find(t[0]);
    parent[find(t[1])] = a;
    parent[find(t[2])] = a;
  }
  std::vector<int> label(mesh.vertexCount(), -1);
  std::vector<int> component(mesh.triangleCount());
  int count = 0;
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
    const int root = find(mesh.triangles[i][0]);
    if (label[root] < 0) label[root] = count++;
    component[i] = label[root];
  }
  if (component_count) *component_count = count;
  return component;
}

MeshDiagnosis diagnose(const TriMesh& mesh) {
  MeshDiagnosis d;
  // Count each undirected edge's uses in each direction.
  struct Uses {
    int forward = 0;
    int backward = 0;
  };
  std::unordered_map<std::uint64_t, Uses> edges;
  edges.reserve(mesh.triangleCount() * 2);
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
    const Tri& t = mesh.triangles[i];
    if (triangleArea(mesh, i) <= tol::kDegenerateArea_m2) ++d.degenerate_triangles;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k];
      const std::uint32_t b = t[(k + 1) % 3];
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      Uses& u = edges[key];
      (a < b ? u.forward : u.backward)++;
    }
  }
  for (const auto& [key, u] : edges) {
    const int total = u.forward + u.backward;
    if (total == 1) ++d.boundary_edges;
    if (total > 2) ++d.nonmanifold_edges;
    if (total == 2 && u.forward != 1) ++d.misoriented_edges;
  }
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i)
    d.signed_volume_m3 += mesh.corner(i, 0).dot(mesh.corner(i, 1).cross(mesh.corner(i, 2))) / 6.0;
  return d;
}

std::string MeshDiagnosis::problems() const {
  std::ostringstream out;
  if (boundary_edges) out << "open surface (" << boundary_edges << " boundary edges); ";
  if (nonmanifold_edges)
    out << "non-manifold (" << nonmanifold_edges << " edges shared by 3+ triangles); ";
  if (misoriented_edges) out << "inconsistent orientation (" << misoriented_edges << " edges); ";
  if (!std::isfinite(signed_volume_m3))
    out << "a vertex that is not a finite number (the volume is " << signed_volume_m3 << "); ";
  else if (closed() && consistentlyOriented() && signed_volume_m3 <= 0.0)
    out << "inside out (negative volume); ";
  std::string s = out.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

}  // namespace quern
