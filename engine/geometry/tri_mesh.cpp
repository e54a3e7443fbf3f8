#include "engine/geometry/tri_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace quern {

Vec3 triangleNormal(const TriMesh& mesh, std::size_t t) {
  const Vec3 n =
      (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0));
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

double triangleArea(const TriMesh& mesh, std::size_t t) {
  return 0.5 * (mesh.corner(t, 1) - mesh.corner(t, 0))
                   .cross(mesh.corner(t, 2) - mesh.corner(t, 0))
                   .norm();
}

Aabb boundingBox(const TriMesh& mesh) {
  Aabb box;
  for (const Vec3& v : mesh.vertices) box.grow(v);
  return box;
}

std::vector<double> vertexAreas(const TriMesh& mesh) {
  std::vector<double> area(mesh.vertexCount(), 0.0);
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const double a = triangleArea(mesh, t) / 3.0;
    for (int k = 0; k < 3; ++k) area[mesh.triangles[t][k]] += a;
  }
  return area;
}

double surfaceArea(const TriMesh& mesh) {
  double a = 0.0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) a += triangleArea(mesh, t);
  return a;
}

void append(TriMesh& a, const TriMesh& b) {
  const int offset = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  a.triangles.reserve(a.triangles.size() + b.triangles.size());
  for (const Tri& t : b.triangles) a.triangles.push_back(t.array() + offset);
}

TriMesh transformed(const TriMesh& mesh, const Iso3& X_AB) {
  TriMesh out = mesh;
  for (Vec3& v : out.vertices) v = X_AB * v;
  return out;
}

void scale(TriMesh& mesh, double factor) {
  for (Vec3& v : mesh.vertices) v *= factor;
}

void flipOrientation(TriMesh& mesh) {
  for (Tri& t : mesh.triangles) std::swap(t[1], t[2]);
}

std::vector<int> weldVertices(TriMesh& mesh, double weld_m) {
  // Sort vertices along x and merge within weld_m; exact for the clusters a mesh importer leaves.
  const std::size_t n = mesh.vertexCount();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Vec3& pa = mesh.vertices[a];
    const Vec3& pb = mesh.vertices[b];
    if (pa.x() != pb.x()) return pa.x() < pb.x();
    if (pa.y() != pb.y()) return pa.y() < pb.y();
    if (pa.z() != pb.z()) return pa.z() < pb.z();
    return a < b;
  });
  std::vector<int> representative(n, -1);
  const double w2 = weld_m * weld_m;
  for (std::size_t i = 0; i < n; ++i) {
    const int a = order[i];
    if (representative[a] >= 0) continue;
    representative[a] = a;
    for (std::size_t j = i + 1; j < n; ++j) {
      const int b = order[j];
      if (mesh.vertices[b].x() - mesh.vertices[a].x() > weld_m) break;
      if (representative[b] < 0 && (mesh.vertices[b] - mesh.vertices[a]).squaredNorm() <= w2)
        representative[b] = a;
    }
  }
  std::vector<int> new_index(n, -1);
  std::vector<Vec3> vertices;
  for (std::size_t i = 0; i < n; ++i) {
    if (representative[i] == static_cast<int>(i)) {
      new_index[i] = static_cast<int>(vertices.size());
      vertices.push_back(mesh.vertices[i]);
    }
  }
  std::vector<Tri> triangles;
  std::vector<int> kept;
  triangles.reserve(mesh.triangleCount());
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
    const Tri& t = mesh.triangles[i];
    const Tri r(new_index[representative[t[0]]], new_index[representative[t[1]]],
                new_index[representative[t[2]]]);
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2])
      triangles.push_back(r), kept.push_back(static_cast<int>(i));
  }
  mesh.vertices = std::move(vertices);
  mesh.triangles = std::move(triangles);
  return kept;
}

}  // namespace quern
