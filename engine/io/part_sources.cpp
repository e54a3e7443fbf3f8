#include "engine/io/part_sources.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "engine/core/error.h"
#include "engine/core/units.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/io/model_builder.h"
#include "engine/io/part_selection.h"
#include "engine/io/yaml_fields.h"

namespace quern::io {

namespace {

std::map<std::string, GeneratorFunction>& registry() {
  static std::map<std::string, GeneratorFunction> generators;
  return generators;
}

// The sizes this engine is for, as the diagonal of a part's bounding box: a tooth crown is a few
// millimetres, a mandible about 100 mm and a whole skull about 300 mm. A file read in the wrong
// unit (metres as millimetres, or the reverse) is a factor of 1000 off, and falls outside.
constexpr double kSmallestPlausiblePart_m = 1e-3;
constexpr double kLargestPlausiblePart_m = 1.0;

std::string unitName(double unit_m) {
  for (const auto& [name, size] : unitsOf(Dimension::kLength))
    if (size == unit_m) return name;
  return std::to_string(unit_m) + " m";
}

// The file unit that would make the part a jaw's size, the commonest first (scans and CAD
// exports are in mm, then m); empty if none.
std::string likelyUnit(double extent_m, double unit_m) {
  const auto& lengths = unitsOf(Dimension::kLength);
  for (const char* name : {"mm", "m", "um", "cm"}) {
    const auto u = std::find_if(lengths.begin(), lengths.end(),
                                [&](const auto& l) { return l.first == name; });
    if (u == lengths.end() || u->second == unit_m) continue;
    const double e = extent_m / unit_m * u->second;
    if (e >= kSmallestPlausiblePart_m && e <= kLargestPlausiblePart_m) return name;
  }
  return "";
}

// Refuses a part whose size says its unit is wrong, naming the size in the unit declared.
void checkPartSize(const PartSettings& ps, const std::string& key, double extent_m) {
  if (ps.allow_unusual_size ||
      (extent_m >= kSmallestPlausiblePart_m && extent_m <= kLargestPlausiblePart_m))
    return;
  std::ostringstream m;
  m << "part '" << ps.name << "' (" << ps.mesh_path << ") is " << extent_m / ps.unit_m << " "
    << unitName(ps.unit_m) << " across in the unit declared (unit: " << unitName(ps.unit_m)
    << "), outside the 1 mm to 1 m of teeth and jaws";
  const std::string likely = likelyUnit(extent_m, ps.unit_m);
  if (!likely.empty())
    m << ": the file is likely in " << likely << " (write unit: " << likely << ")";
  m << "; write allow_unusual_size: true if this size is meant";
  throw InputError(ps.file, key, ps.line, m.str());
}

// The parts one listed mesh gives: selected (or numbered tooth by tooth), or the whole mesh.
std::vector<Part> partsOfMesh(const PartSettings& ps, const GroupedMesh& file) {
  if (ps.select.any() || ps.region == "fdi") return selectParts(file.mesh, ps, file.triangle_group);
  Part part;
  part.name = ps.name;
  part.jaw = ps.jaw;
  part.region = ps.region;
  part.closed = ps.closed;
  part.mesh_W = file.mesh;
  if (ps.flip) flipOrientation(part.mesh_W);
  if (!ps.closed) part.max_depth_m = ps.max_depth_m;
  return {std::move(part)};
}

}  // namespace

void registerGenerator(const std::string& name, GeneratorFunction generator) {
  registry()[name] = std::move(generator);
}
bool hasGenerator(const std::string& name) {
  return registry().count(name) > 0;
}

PartSet runGenerator(const GeneratorSettings& settings, const std::string& file) {
  const std::string& where = settings.at.file.empty() ? file : settings.at.file;
  auto it = registry().find(settings.name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& [name, f] : registry()) known += (known.empty() ? "" : ", ") + name;
    throw InputError(where, "geometry.generator", settings.at.line,
                     "unknown generator '" + settings.name + "' (known: " + known + ")");
  }
  return it->second(settings);
}

GroupedMesh loadPartMesh(const PartSettings& ps, const std::string& key) {
  const auto check = [&](double extent_m) { checkPartSize(ps, key, extent_m); };
  try {
    return loadGroupedMesh(ps.mesh_path, ps.unit_m, check);
  } catch (const InputError& e) {
    if (e.file() == ps.file && e.key() == key) throw;
    throw InputError(ps.file, key, ps.line, e.what());
  }
}

std::string degenerateWarning(const std::string& part, const GroupedMesh& mesh) {
  return "part '" + part + "': " + std::to_string(mesh.degenerate_dropped) +
         " degenerate triangle" + (mesh.degenerate_dropped == 1 ? "" : "s") +
         " (two corners joined, or three on a line) dropped";
}

PartSet gatherParts(const Scenario& s, std::vector<std::string>& warnings) {
  PartSet set;
  if (s.generator) set = runGenerator(*s.generator, s.file);
  for (const PartSettings& ps : s.parts) {
    const GroupedMesh file = loadPartMesh(ps, "parts." + ps.name + ".mesh");
    if (file.degenerate_dropped > 0) warnings.push_back(degenerateWarning(ps.name, file));
    for (Part& part : partsOfMesh(ps, file)) {
      const MeshDiagnosis d = diagnose(part.mesh_W);
      if (part.closed && !d.closedSolid())
        throw InputError(ps.file, "parts." + ps.name + ".mesh", ps.line,
                         ps.mesh_path + (part.name == ps.name ? "" : " (" + part.name + ")") +
                             " needs a closed, outward-facing solid: " + d.problems() +
                             " (declare 'closed: false' for a one-sided patch)");
      set.parts.push_back(std::move(part));
    }
  }
  for (const Part& p : set.parts) {
    const MeshDiagnosis d = diagnose(p.mesh_W);
    if (p.closed && !d.closedSolid())
      throw InputError(s.file, "geometry", -1,
                       "generated part '" + p.name + "' is not a closed solid: " + d.problems());
  }
  if (set.parts.empty())
    throw InputError(s.file, "", -1, "the scenario has no geometry (give 'geometry' or 'parts')");
  return set;
}

const Landmark* findLandmark(const PartSet& set, const std::string& name) {
  for (const Landmark& l : set.landmarks)
    if (l.name == name) return &l;
  return nullptr;
}

void addComputedLandmarks(PartSet& set) {
  auto add = [&](const std::string& name, const Vec3& p_W) {
    if (!findLandmark(set, name)) set.landmarks.push_back({name, p_W});
  };
  Aabb lower;
  for (const Part& p : set.parts)
    if (p.jaw == Jaw::kLower) lower.grow(boundingBox(p.mesh_W));
  if (!lower.empty()) add("lower_centre", lower.centre());
  for (const Part& p : set.parts) add(p.name + "_centre", boundingBox(p.mesh_W).centre());
}

}  // namespace quern::io
