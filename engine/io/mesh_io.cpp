#include "engine/io/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/core/error.h"
#include "engine/core/tolerances.h"
#include "engine/io/ply_header.h"

namespace quern::io {

namespace {

// Every mesh of the scene appended to one surface (vertices in metres), with each triangle's group.
void appendMeshes(const aiScene& scene, double unit_m, GroupedMesh& out,
                  std::vector<std::string>& group) {
  // The node that holds each mesh names it where the mesh has no name of its own.
  std::vector<std::string> node_name(scene.mNumMeshes);
  std::vector<const aiNode*> stack{scene.mRootNode};
  while (!stack.empty()) {
    const aiNode* node = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i)
      if (node_name[node->mMeshes[i]].empty()) node_name[node->mMeshes[i]] = node->mName.C_Str();
    for (unsigned c = 0; c < node->mNumChildren; ++c) stack.push_back(node->mChildren[c]);
  }
  TriMesh& mesh = out.mesh;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* am = scene.mMeshes[m];
    const std::string name = am->mName.length > 0 ? am->mName.C_Str() : node_name[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v)
      mesh.vertices.emplace_back(Vec3(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z) *
                                 unit_m);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      // Polygons split as fans from their first corner; points and lines (fewer corners) skipped.
      for (unsigned k = 2; k < face.mNumIndices; ++k) {
        mesh.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                    base + static_cast<int>(face.mIndices[k - 1]),
                                    base + static_cast<int>(face.mIndices[k]));
        group.push_back(name);
      }
    }
  }
}

// The diagonal of the box around the vertices that triangles use; a vertex that is not a finite
// number is an error naming it (its triangles would have no area, no normal and no volume).
double usedExtent_m(const TriMesh& mesh, const std::string& path) {
  Aabb box;
  for (const Tri& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.vertices[t[k]];
      if (!p.allFinite())
        throw InputError(path, "", -1,
                         "vertex " + std::to_string(t[k]) + " is not a finite number (" +
                             std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                             std::to_string(p.z()) + ")");
      box.grow(p);
    }
  return box.extent().norm();
}

}  // namespace

GroupedMesh loadGroupedMesh(const std::string& path, double unit_m,
                            const ExtentCheck& check_extent) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", -1, "mesh file not found");
  if (std::filesystem::is_directory(path))
    throw InputError(path, "", -1, "is a folder: expected a mesh file (STL, OBJ, PLY, ...)");
  checkPlyHeader(path);
  Assimp::Importer importer;
  // JoinIdenticalVertices: STL stores three separate vertices per triangle. ValidateDataStructure
  // runs first and refuses a scene with face indices past its vertices (a damaged binary PLY),
  // which the other steps would read out of bounds (found by tests/fuzz/mesh_ply_fuzz). Polygons
  // are split here, not by Assimp's Triangulate: on a damaged PLY's face list it trips its own
  // assertion and aborts (tests/fuzz/regressions/mesh_ply). A fan suits the convex polygons of
  // a scanner's quads; CT-derived jaws are triangles already.
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_JoinIdenticalVertices |
                                  aiProcess_DropNormals);
  if (!scene || !scene->mRootNode)
    throw InputError(path, "", -1, std::string("cannot read mesh: ") + importer.GetErrorString());
  GroupedMesh out;
  std::vector<std::string> group;
  appendMeshes(*scene, unit_m, out, group);
  if (out.mesh.triangles.empty()) throw InputError(path, "", -1, "the file holds no triangles");
  const double extent_m = usedExtent_m(out.mesh, path);
  if (check_extent) check_extent(extent_m);
  // Meshes split into groups repeat their seam vertices; join them (1 um in any sane unit).
  const std::size_t read = out.mesh.triangleCount();
  std::vector<std::string> kept_group;
  for (int t : weldVertices(out.mesh, tol::kWeld_m)) kept_group.push_back(group[t]);
  // Triangles whose corners the join made one are gone; so go those with three on a line.
  TriMesh& mesh = out.mesh;
  std::vector<Tri> triangles;
  for (std::size_t i = 0; i < mesh.triangleCount(); ++i)
    if (triangleArea(mesh, i) > tol::kDegenerateArea_m2) {
      triangles.push_back(mesh.triangles[i]);
      out.triangle_group.push_back(kept_group[i]);
    }
  out.degenerate_dropped = read - triangles.size();
  mesh.triangles = std::move(triangles);
  if (mesh.triangles.empty())
    throw InputError(path, "", -1, "every triangle of the file is degenerate (no area)");
  return out;
}

TriMesh loadMesh(const std::string& path, double unit_m) {
  return loadGroupedMesh(path, unit_m).mesh;
}

void saveMesh(const std::string& path, const TriMesh& mesh, double unit_m) {
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene.mNumMaterials = 1;
  scene.mMeshes = new aiMesh* [1] { new aiMesh() };
  scene.mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mRootNode->mNumMeshes = 1;
  aiMesh* am = scene.mMeshes[0];
  am->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  am->mNumVertices = static_cast<unsigned>(mesh.vertexCount());
  am->mVertices = new aiVector3D[am->mNumVertices];
  for (unsigned i = 0; i < am->mNumVertices; ++i) {
    const Vec3 p = mesh.vertices[i] / unit_m;
    am->mVertices[i] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()),
                                  static_cast<ai_real>(p.z()));
  }
  am->mNumFaces = static_cast<unsigned>(mesh.triangleCount());
  am->mFaces = new aiFace[am->mNumFaces];
  for (unsigned f = 0; f < am->mNumFaces; ++f) {
    am->mFaces[f].mNumIndices = 3;
    am->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k)
      am->mFaces[f].mIndices[k] = static_cast<unsigned>(mesh.triangles[f][k]);
  }
  const std::string ext = std::filesystem::path(path).extension().string();
  const std::string format = ext == ".stl"   ? "stlb"
                             : ext == ".ply" ? "plyb"
                             : ext == ".obj" ? "obj"
                                             : "";
  if (format.empty())
    throw InputError(path, "", -1, "unsupported mesh extension (use .stl, .obj or .ply)");
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, format, path) != AI_SUCCESS)
    throw InputError(path, "", -1, std::string("cannot write mesh: ") + exporter.GetErrorString());
}

}  // namespace quern::io
