// Indexed triangle surface. Vertices in metres; triangles counter-clockwise seen from outside.
#pragma once

#include <vector>

#include "engine/core/types.h"

namespace quern {

struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void grow(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void grow(const Aabb& b) {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  bool empty() const { return (min.array() > max.array()).any(); }
  Vec3 centre() const { return 0.5 * (min + max); }
  Vec3 extent() const { return max - min; }
  // Squared distance from p to the box (0 inside).
  double squaredDistance(const Vec3& p) const {
    return (min - p).cwiseMax(p - max).cwiseMax(0.0).squaredNorm();
  }
};

struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<Tri> triangles;

  std::size_t vertexCount() const { return vertices.size(); }
  std::size_t triangleCount() const { return triangles.size(); }
  const Vec3& corner(std::size_t t, int k) const { return vertices[triangles[t][k]]; }
};

// Unit normal of triangle t (zero for a degenerate triangle).
Vec3 triangleNormal(const TriMesh& mesh, std::size_t t);
double triangleArea(const TriMesh& mesh, std::size_t t);
Aabb boundingBox(const TriMesh& mesh);
// The part of the surface area that belongs to each vertex: a third of each incident triangle.
std::vector<double> vertexAreas(const TriMesh& mesh);
double surfaceArea(const TriMesh& mesh);

// Appends b to a (indices of b shifted).
void append(TriMesh& a, const TriMesh& b);
TriMesh transformed(const TriMesh& mesh, const Iso3& X_AB);
void scale(TriMesh& mesh, double factor);
// Reverses the winding of every triangle (turns the surface inside out).
void flipOrientation(TriMesh& mesh);
// Merges vertices closer than weld_m and drops triangles that become degenerate; returns the
// original indices of the triangles kept, in order.
std::vector<int> weldVertices(TriMesh& mesh, double weld_m);

}  // namespace quern
