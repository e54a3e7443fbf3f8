#include "engine/io/part_selection.h"

#include <fnmatch.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "engine/core/error.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/tooth_numbering.h"

namespace quern::io {

TriMesh subMesh(const TriMesh& mesh, const std::vector<int>& triangles) {
  TriMesh out;
  std::vector<int> index(mesh.vertexCount(), -1);
  for (int t : triangles) {
    Tri tri;
    for (int k = 0; k < 3; ++k) {
      int& i = index[mesh.triangles[t][k]];
      if (i < 0) {
        i = static_cast<int>(out.vertices.size());
        out.vertices.push_back(mesh.vertices[mesh.triangles[t][k]]);
      }
      tri[k] = i;
    }
    out.triangles.push_back(tri);
  }
  return out;
}

std::vector<Part> selectParts(const TriMesh& mesh, const PartSettings& ps,
                              const std::vector<std::string>& triangle_group) {
  const SelectSettings& q = ps.select;
  const bool by_tooth = ps.region == "fdi";
  auto fail = [&](const std::string& message) {
    return InputError(ps.file, "parts." + ps.name, ps.line, message);
  };
  auto inGroups = [&](int t) {
    for (const std::string& pattern : q.groups)
      if (fnmatch(pattern.c_str(), triangle_group[t].c_str(), 0) == 0) return true;
    return false;
  };
  if (!q.groups.empty()) {
    if (triangle_group.size() != mesh.triangleCount())
      throw fail("selecting by group needs the file's group names");
    bool any = false;
    for (std::size_t t = 0; t < triangle_group.size() && !any; ++t)
      any = inGroups(static_cast<int>(t));
    if (!any) {
      const std::set<std::string> names(triangle_group.begin(), triangle_group.end());
      std::string known;
      for (const std::string& n : names) known += (known.empty() ? "" : ", ") + ("'" + n + "'");
      throw InputError(ps.file, "parts." + ps.name + ".select.groups", ps.line,
                       "no group of " + ps.mesh_path +
                           " matches (its groups: " + (known.empty() ? "none" : known) + ")");
    }
  }

  // Connected components, in order of first appearance, and whether each is a closed solid.
  int count = 0;
  const std::vector<int> component = triangleComponents(mesh, &count);
  std::vector<std::vector<int>> members(count);
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    members[component[t]].push_back(static_cast<int>(t));
  for (int c : q.component_indices)
    if (c < 0 || c >= count)
      throw InputError(ps.file, "parts." + ps.name + ".select.components", ps.line,
                       "component " + std::to_string(c) + " does not exist: " + ps.mesh_path +
                           " has " + std::to_string(count) + " (0 to " + std::to_string(count - 1) +
                           ")");
  std::vector<char> closed(count, 0);
  for (int c = 0; c < count; ++c) closed[c] = diagnose(subMesh(mesh, members[c])).closedSolid();

  const std::set<int> vertex_set(q.vertices.begin(), q.vertices.end());
  auto keep = [&](int t) {
    const int c = component[t];
    if (!q.component_indices.empty() &&
        std::find(q.component_indices.begin(), q.component_indices.end(), c) ==
            q.component_indices.end())
      return false;
    if (q.components == SelectSettings::Components::kClosed && !closed[c]) return false;
    if (q.components == SelectSettings::Components::kOpen && closed[c]) return false;
    const Vec3 centroid = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
    if (q.box_min && ((centroid.array() < q.box_min->array()).any() ||
                      (centroid.array() > q.box_max->array()).any()))
      return false;
    for (const auto& [point, normal] : q.half_spaces)
      if ((centroid - point).dot(normal) < 0.0) return false;
    if (!vertex_set.empty())
      for (int k = 0; k < 3; ++k)
        if (!vertex_set.count(mesh.triangles[t][k])) return false;
    if (!q.groups.empty() && !inGroups(t)) return false;
    return true;
  };

  auto makePart = [&](std::string name, std::string label, const std::vector<int>& triangles) {
    Part part;
    part.name = std::move(name);
    part.jaw = ps.jaw;
    part.region = std::move(label);
    part.mesh_W = subMesh(mesh, triangles);
    if (ps.flip) flipOrientation(part.mesh_W);
    part.closed = ps.closed;
    if (!ps.closed) part.max_depth_m = ps.max_depth_m;
    return part;
  };

  std::vector<Part> parts;
  if (!by_tooth) {
    std::vector<int> selected;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
      if (keep(static_cast<int>(t))) selected.push_back(static_cast<int>(t));
    if (selected.empty()) throw fail("the selection takes no triangle of " + ps.mesh_path);
    parts.push_back(makePart(ps.name, ps.region, selected));
    return parts;
  }
  // One part per selected component, numbered by its place in the arch.
  std::vector<std::vector<int>> teeth;
  std::vector<Vec3> centroids;
  for (int c = 0; c < count; ++c) {
    std::vector<int> selected;
    for (int t : members[c])
      if (keep(t)) selected.push_back(t);
    if (selected.empty()) continue;
    Vec3 centroid = Vec3::Zero();
    const TriMesh tooth = subMesh(mesh, selected);
    for (const Vec3& v : tooth.vertices) centroid += v;
    centroids.push_back(centroid / static_cast<double>(tooth.vertexCount()));
    teeth.push_back(std::move(selected));
  }
  if (teeth.empty()) throw fail("the selection takes no component of " + ps.mesh_path);
  std::vector<int> fdi;
  try {
    fdi = numberTeethFdi(centroids, ps.jaw, ps.fdi.left_W, ps.fdi.anterior_W);
  } catch (const std::invalid_argument& e) {
    throw fail(std::string(e.what()) +
               " (select only the teeth, e.g. select: {components: closed})");
  }
  // In FDI order (11 ... 48), whatever order the file keeps its components in.
  std::vector<std::size_t> order(teeth.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return fdi[a] < fdi[b]; });
  for (std::size_t i : order) {
    const std::string label = "T" + std::to_string(fdi[i]);
    parts.push_back(makePart(ps.name + "_" + label, label, teeth[i]));
  }
  return parts;
}

}  // namespace quern::io
