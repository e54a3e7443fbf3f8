#include "engine/io/part_selection.h"

#include <fnmatch.h>

#include <algorithm>
#include <functional>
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

namespace {

bool inGroups(const SelectSettings& q, const std::string& group) {
  for (const std::string& pattern : q.groups)
    if (fnmatch(pattern.c_str(), group.c_str(), 0) == 0) return true;
  return false;
}

// A selection by group needs the file's group names, and one of them must match.
void checkGroups(const TriMesh& mesh, const PartSettings& ps,
                 const std::vector<std::string>& triangle_group) {
  if (ps.select.groups.empty()) return;
  if (triangle_group.size() != mesh.triangleCount())
    throw InputError(ps.file, "parts." + ps.name, ps.line,
                     "selecting by group needs the file's group names");
  for (const std::string& group : triangle_group)
    if (inGroups(ps.select, group)) return;
  const std::set<std::string> names(triangle_group.begin(), triangle_group.end());
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + ("'" + n + "'");
  throw InputError(ps.file, "parts." + ps.name + ".select.groups", ps.line,
                   "no group of " + ps.mesh_path +
                       " matches (its groups: " + (known.empty() ? "none" : known) + ")");
}

// Connected components, in order of first appearance, and whether each is a closed solid.
struct Components {
  int count = 0;
  std::vector<int> of_triangle;
  std::vector<std::vector<int>> members;
  std::vector<char> closed;
};

Components components(const TriMesh& mesh, const PartSettings& ps) {
  Components c;
  c.of_triangle = triangleComponents(mesh, &c.count);
  c.members.resize(c.count);
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    c.members[c.of_triangle[t]].push_back(static_cast<int>(t));
  for (int i : ps.select.component_indices)
    if (i < 0 || i >= c.count)
      throw InputError(ps.file, "parts." + ps.name + ".select.components", ps.line,
                       "component " + std::to_string(i) + " does not exist: " + ps.mesh_path +
                           " has " + std::to_string(c.count) + " (0 to " +
                           std::to_string(c.count - 1) + ")");
  c.closed.assign(c.count, 0);
  for (int i = 0; i < c.count; ++i)
    c.closed[i] = diagnose(subMesh(mesh, c.members[i])).closedSolid();
  return c;
}

// Whether triangle t meets every criterion of the selection.
bool keep(const TriMesh& mesh, const SelectSettings& q, const Components& c,
          const std::set<int>& vertex_set, const std::vector<std::string>& triangle_group, int t) {
  const int component = c.of_triangle[t];
  if (!q.component_indices.empty() &&
      std::find(q.component_indices.begin(), q.component_indices.end(), component) ==
          q.component_indices.end())
    return false;
  if (q.components == SelectSettings::Components::kClosed && !c.closed[component]) return false;
  if (q.components == SelectSettings::Components::kOpen && c.closed[component]) return false;
  const Vec3 centroid = (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
  if (q.box_min && ((centroid.array() < q.box_min->array()).any() ||
                    (centroid.array() > q.box_max->array()).any()))
    return false;
  for (const auto& [point, normal] : q.half_spaces)
    if ((centroid - point).dot(normal) < 0.0) return false;
  if (!vertex_set.empty())
    for (int k = 0; k < 3; ++k)
      if (!vertex_set.count(mesh.triangles[t][k])) return false;
  if (!q.groups.empty() && !inGroups(q, triangle_group[t])) return false;
  return true;
}

Part makePart(const TriMesh& mesh, const PartSettings& ps, std::string name, std::string label,
              const std::vector<int>& triangles) {
  Part part;
  part.name = std::move(name);
  part.jaw = ps.jaw;
  part.region = std::move(label);
  part.mesh_W = subMesh(mesh, triangles);
  if (ps.flip) flipOrientation(part.mesh_W);
  part.closed = ps.closed;
  if (!ps.closed) part.max_depth_m = ps.max_depth_m;
  return part;
}

// One part per component with selected triangles, numbered by its place in the arch, in FDI
// order (11 ... 48) whatever order the file keeps its components in.
std::vector<Part> numberedTeeth(const TriMesh& mesh, const PartSettings& ps, const Components& c,
                                const std::function<bool(int)>& selected) {
  std::vector<std::vector<int>> teeth;
  std::vector<Vec3> centroids;
  for (int i = 0; i < c.count; ++i) {
    std::vector<int> triangles;
    for (int t : c.members[i])
      if (selected(t)) triangles.push_back(t);
    if (triangles.empty()) continue;
    Vec3 centroid = Vec3::Zero();
    const TriMesh tooth = subMesh(mesh, triangles);
    for (const Vec3& v : tooth.vertices) centroid += v;
    centroids.push_back(centroid / static_cast<double>(tooth.vertexCount()));
    teeth.push_back(std::move(triangles));
  }
  if (teeth.empty())
    throw InputError(ps.file, "parts." + ps.name, ps.line,
                     "the selection takes no component of " + ps.mesh_path);
  // One piece would be numbered as one tooth (a whole mandible labelled T41): FDI numbering
  // needs each tooth as a component of its own.
  if (teeth.size() == 1)
    throw InputError(ps.file, "parts." + ps.name + ".region", ps.line,
                     "region: fdi numbers separate tooth components, but the selection of " +
                         ps.mesh_path +
                         " is one connected piece: give each tooth as a separate closed "
                         "component, or name the part's region (e.g. region: LDA)");
  std::vector<int> fdi;
  try {
    fdi = numberTeethFdi(centroids, ps.jaw, ps.fdi.left_W, ps.fdi.anterior_W);
  } catch (const std::invalid_argument& e) {
    throw InputError(
        ps.file, "parts." + ps.name, ps.line,
        std::string(e.what()) + " (select only the teeth, e.g. select: {components: closed})");
  }
  std::vector<std::size_t> order(teeth.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return fdi[a] < fdi[b]; });
  std::vector<Part> parts;
  for (std::size_t i : order) {
    const std::string label = "T" + std::to_string(fdi[i]);
    parts.push_back(makePart(mesh, ps, ps.name + "_" + label, label, teeth[i]));
  }
  return parts;
}

}  // namespace

std::vector<Part> selectParts(const TriMesh& mesh, const PartSettings& ps,
                              const std::vector<std::string>& triangle_group) {
  checkGroups(mesh, ps, triangle_group);
  const Components c = components(mesh, ps);
  const std::set<int> vertex_set(ps.select.vertices.begin(), ps.select.vertices.end());
  auto selected = [&](int t) { return keep(mesh, ps.select, c, vertex_set, triangle_group, t); };
  if (ps.region == "fdi") return numberedTeeth(mesh, ps, c, selected);
  std::vector<int> triangles;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    if (selected(static_cast<int>(t))) triangles.push_back(static_cast<int>(t));
  if (triangles.empty())
    throw InputError(ps.file, "parts." + ps.name, ps.line,
                     "the selection takes no triangle of " + ps.mesh_path);
  return {makePart(mesh, ps, ps.name, ps.region, triangles)};
}

}  // namespace quern::io
