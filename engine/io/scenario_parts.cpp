// Readers of `geometry`, `parts` and `lower_jaw` (engine/io/scenario_readers.h).
#include <algorithm>

#include "engine/io/scenario_readers.h"

namespace quern::io {

namespace {

// The length of one mesh file unit, required: mesh files carry no unit, and a file in metres read
// as millimetres is a jaw a thousand times too small. The units are those of any length key.
double readMeshUnit(YamlMap& m) {
  const auto& lengths = unitsOf(Dimension::kLength);
  std::vector<std::string> names;
  std::string list;
  for (const auto& [name, size] : lengths) {
    names.push_back(name);
    list += (list.empty() ? "" : names.size() == lengths.size() ? " or " : ", ") + name;
  }
  if (!m.has("unit"))
    throw m.error("unit", "a mesh needs the length of one file unit: unit: " + list);
  const std::string unit = m.choice("unit", names, "mm");
  return std::find_if(lengths.begin(), lengths.end(),
                      [&](const auto& u) { return u.first == unit; })
      ->second;
}

// A list of non-negative whole numbers (component or vertex indices) under `key` of m.
std::vector<int> indexList(const YamlMap& m, const std::string& key, const YAML::Node& list) {
  std::vector<int> out;
  for (const YAML::Node& item : list) {
    const std::string text = item.IsScalar() ? item.Scalar() : "";
    const bool whole =
        !text.empty() && text.size() < 10 &&
        std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!whole)
      throw m.error(key, "expected a list of whole-number indices, got '" +
                             (text.empty() ? std::string("a non-scalar") : text) + "'");
    out.push_back(std::stoi(text));
  }
  return out;
}

SelectSettings::Components readComponents(YamlMap& sel, const YAML::Node& c,
                                          std::vector<int>& indices) {
  if (c.IsSequence()) {
    indices = indexList(sel, "components", c);
    return SelectSettings::Components::kAll;
  }
  const std::string v = c.IsScalar() ? c.Scalar() : "";
  if (v != "all" && v != "closed" && v != "open")
    throw sel.error("components", "expected all, closed, open or a list of indices");
  return v == "closed" ? SelectSettings::Components::kClosed
         : v == "open" ? SelectSettings::Components::kOpen
                       : SelectSettings::Components::kAll;
}

SelectSettings readSelect(YamlMap& sel) {
  SelectSettings q;
  if (auto c = sel.node("components")) q.components = readComponents(sel, *c, q.component_indices);
  if (auto box = sel.map("box")) {
    q.box_min = box->vector("min", Dimension::kLength);
    q.box_max = box->vector("max", Dimension::kLength);
    if (!q.box_min || !q.box_max) throw box->error("", "a box needs min_mm and max_mm");
    box->rejectUnknown();
  }
  for (YamlMap h : sel.mapList("half_spaces")) {
    const auto point = h.vector("point", Dimension::kLength);
    const auto normal = h.vector("normal", Dimension::kDimensionless);
    if (!point || !normal || normal->norm() == 0)
      throw h.error("", "a half-space needs point_mm and a non-zero normal");
    q.half_spaces.push_back({*point, normal->normalized()});
    h.rejectUnknown();
  }
  if (auto v = sel.node("vertices")) {
    if (!v->IsSequence()) throw sel.error("vertices", "expected a list of vertex indices");
    q.vertices = indexList(sel, "vertices", *v);
  }
  q.groups = sel.stringList("groups");
  sel.rejectUnknown();
  return q;
}

FdiSettings readFdi(YamlMap& f, const FdiSettings& defaults) {
  const Vec3 left = f.vector("left", Dimension::kDimensionless, defaults.left_W);
  const Vec3 anterior = f.vector("anterior", Dimension::kDimensionless, defaults.anterior_W);
  if (left.norm() == 0) throw f.error("left", "the direction must not be zero");
  if (anterior.norm() == 0) throw f.error("anterior", "the direction must not be zero");
  // Sides and order along the arch need two independent directions (1e-6: a tenth of a
  // milliradian from parallel).
  if (left.normalized().cross(anterior.normalized()).norm() < 1e-6)
    throw f.error("anterior", "the left and anterior directions must not be parallel");
  f.rejectUnknown();
  return {left.normalized(), anterior.normalized()};
}

}  // namespace

PartSettings readPart(YamlMap& p, const Scenario& s, const std::string& dir) {
  PartSettings part;
  part.file = s.file;
  part.line = p.line();
  part.name = p.requiredString("name");
  part.jaw = readJaw(p, "jaw", "lower");
  part.region = p.requiredString("region");
  part.mesh_path = readPath(p, "mesh", dir);
  part.unit_m = readMeshUnit(p);
  part.allow_unusual_size = p.boolean("allow_unusual_size", part.allow_unusual_size);
  return part;
}

void readGeometry(YamlMap& root, Scenario& s, const std::string& dir) {
  auto g = root.map("geometry");
  if (!g) return;
  GeneratorSettings gen;
  gen.name = g->requiredString("generator");
  gen.at = {g->file(), g->lineOf("generator")};
  gen.recipe_path = readPath(*g, "recipe", dir);
  if (auto o = g->node("recipe_overrides")) {
    gen.overrides = *o;
    gen.overrides_file = s.file;
  } else if (s.generator) {
    gen.overrides = s.generator->overrides;
    gen.overrides_file = s.generator->overrides_file;
  }
  g->rejectUnknown();
  s.generator = gen;
}

// A listed part is a part from a mesh (readPart) that may also select triangles, be one-sided or
// be numbered tooth by tooth.
void readParts(YamlMap& root, Scenario& s, const std::string& dir) {
  if (!root.has("parts")) return;
  s.parts.clear();
  for (YamlMap p : root.mapList("parts")) {
    PartSettings part = readPart(p, s, dir);
    part.closed = p.boolean("closed", part.closed);
    part.flip = p.choice("side", {"front", "back"}, "front") == "back";
    part.max_depth_m =
        p.quantity("max_depth", Dimension::kLength, part.max_depth_m, Range::positive());
    if (auto sel = p.map("select")) part.select = readSelect(*sel);
    if (auto f = p.map("fdi")) part.fdi = readFdi(*f, part.fdi);
    p.rejectUnknown();
    s.parts.push_back(part);
  }
}

void readLowerJaw(YamlMap& root, Scenario& s) {
  auto lj = root.map("lower_jaw");
  if (!lj) return;
  MassSettings& m = s.mass;
  const std::string from =
      lj->choice("mass_from", {"meshes", "given"}, m.from_meshes ? "meshes" : "given");
  m.from_meshes = from == "meshes";
  m.density_kg_per_m3 =
      lj->quantity("density", Dimension::kDensity, m.density_kg_per_m3, Range::positive());
  m.mass_kg = lj->quantity("mass", Dimension::kMass, m.mass_kg, Range::nonNegative());
  m.p_com_W = lj->vector("centre_of_mass", Dimension::kLength, m.p_com_W);
  if (auto inertia = lj->quantityList("inertia", Dimension::kInertia)) {
    if (inertia->size() != 6)
      throw lj->error("inertia_kg_mm2", "expected [Ixx, Iyy, Izz, Ixy, Iyz, Izx]");
    const auto& I = *inertia;
    m.inertia_kg_m2 << I[0], I[3], I[5], I[3], I[1], I[4], I[5], I[4], I[2];
  }
  if (!m.from_meshes && !(m.mass_kg > 0))
    throw lj->error("mass_kg", "mass_from: given needs mass_kg > 0");
  if (!m.from_meshes && m.inertia_kg_m2.determinant() <= 0)
    throw lj->error("inertia_kg_mm2", "mass_from: given needs a positive definite inertia");
  lj->rejectUnknown();
}

}  // namespace quern::io
