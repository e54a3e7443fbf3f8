// Reading and writing triangle meshes in any format assimp handles (STL, OBJ, PLY, OFF, ...).
// Files carry no reliable unit (STL has none), so the caller states it: unit_m is the length of
// one file unit in metres (1e-3 for millimetres).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/geometry/tri_mesh.h"

namespace quern::io {

// Loads every mesh in the file as one surface, polygons split into fans from their first corner
// (convex polygons), identical vertices joined.
// Throws InputError naming the file when it cannot be read or holds no triangles.
TriMesh loadMesh(const std::string& path, double unit_m);

// The same, with each triangle's named group: the name of the file's mesh it came from (an OBJ
// `o` object or `g` group, a PLY/STL solid name), else of the scene node that holds that mesh.
// Degenerate triangles (two corners joined, or all three on a line: area under
// tol::kDegenerateArea_m2) carry no normal and no area; they are dropped and counted.
struct GroupedMesh {
  TriMesh mesh;
  std::vector<std::string> triangle_group;
  std::size_t degenerate_dropped = 0;
};
// `check_extent` (if given) sees the diagonal of the file's bounding box, in metres, before
// anything is done to the vertices: a file in the wrong unit is refused before the 1 um vertex
// join mangles it (part_sources.cpp).
using ExtentCheck = std::function<void(double extent_m)>;
GroupedMesh loadGroupedMesh(const std::string& path, double unit_m,
                            const ExtentCheck& check_extent = {});

// Writes the mesh; the format follows the extension (.stl binary, .obj, .ply).
void saveMesh(const std::string& path, const TriMesh& mesh, double unit_m);

}  // namespace quern::io
