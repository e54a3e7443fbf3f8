// Connectivity of a triangle mesh: vertex-triangle incidence, triangle neighbourhoods,
// connected components, and the checks a closed solid must pass.
#pragma once

#include <string>
#include <vector>

#include "engine/geometry/tri_mesh.h"

namespace quern {

// Compressed row storage of integer lists: row i is items[offsets[i] .. offsets[i+1]).
struct Adjacency {
  std::vector<int> offsets{0};
  std::vector<int> items;
  std::size_t rows() const { return offsets.size() - 1; }
  const int* begin(std::size_t i) const { return items.data() + offsets[i]; }
  const int* end(std::size_t i) const { return items.data() + offsets[i + 1]; }
  std::size_t size(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
};

// Triangles incident to each vertex.
Adjacency vertexTriangles(const TriMesh& mesh);
// For each triangle, every triangle sharing at least one vertex with it (itself excluded).
Adjacency triangleNeighbourhood(const TriMesh& mesh, const Adjacency& vertex_triangles);
// Connected components over shared vertices; returns the component id of each triangle.
std::vector<int> triangleComponents(const TriMesh& mesh, int* component_count = nullptr);

struct MeshDiagnosis {
  std::size_t boundary_edges = 0;     // edges used by one triangle: the surface is open
  std::size_t nonmanifold_edges = 0;  // edges used by three or more triangles
  std::size_t misoriented_edges = 0;  // edges traversed twice in the same direction
  std::size_t degenerate_triangles = 0;
  double signed_volume_m3 = 0.0;  // negative for an inside-out closed surface

  bool closed() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
  bool consistentlyOriented() const { return misoriented_edges == 0; }
  bool closedSolid() const { return closed() && consistentlyOriented() && signed_volume_m3 > 0.0; }
  // Empty when the mesh is a closed, consistently oriented, outward-facing solid.
  std::string problems() const;
};

MeshDiagnosis diagnose(const TriMesh& mesh);

}  // namespace quern
