#include "engine/io/model_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "engine/core/error.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/io/mesh_io.h"

namespace quern::io {

namespace {

std::map<std::string, GeneratorFunction>& registry() {
  static std::map<std::string, GeneratorFunction> generators;
  return generators;
}

// A jaw part smaller than this across was almost certainly read in the wrong unit.
constexpr double kSmallestPlausiblePart_m = 1e-3;
constexpr double kLargestPlausiblePart_m = 1.0;

PartSet gatherParts(const Scenario& s, std::vector<std::string>& warnings) {
  PartSet set;
  if (s.generator) {
    auto it = registry().find(s.generator->name);
    if (it == registry().end()) {
      std::string known;
      for (const auto& [name, fn] : registry()) known += (known.empty() ? "" : ", ") + name;
      throw InputError(s.file, "geometry.generator", -1, "unknown generator '" + s.generator->name + "' (known: " + known + ")");
    }
    set = it->second(*s.generator);
  }
  for (const PartSettings& ps : s.parts) {
    Part part;
    part.name = ps.name;
    part.jaw = ps.jaw;
    part.region = ps.region;
    part.closed = ps.closed;
    part.mesh_W = loadMesh(ps.mesh_path, ps.unit_m);
    const MeshDiagnosis d = diagnose(part.mesh_W);
    if (part.closed && !d.closedSolid())
      throw InputError(ps.mesh_path, "parts." + ps.name + ".mesh", -1,
                       "needs a closed, outward-facing solid: " + d.problems() + " (declare 'closed: false' for a one-sided patch)");
    const double size = boundingBox(part.mesh_W).extent().norm();
    if (size < kSmallestPlausiblePart_m || size > kLargestPlausiblePart_m)
      warnings.push_back("part '" + ps.name + "' is " + std::to_string(size * 1e3) + " mm across: is its unit right?");
    set.parts.push_back(std::move(part));
  }
  for (const Part& p : set.parts) {
    const MeshDiagnosis d = diagnose(p.mesh_W);
    if (p.closed && !d.closedSolid())
      throw InputError(s.file, "geometry", -1, "generated part '" + p.name + "' is not a closed solid: " + d.problems());
  }
  if (set.parts.empty()) throw InputError(s.file, "", -1, "the scenario has no geometry (give 'geometry' or 'parts')");
  return set;
}

const Landmark* findLandmark(const PartSet& set, const std::string& name) {
  for (const Landmark& l : set.landmarks)
    if (l.name == name) return &l;
  return nullptr;
}

// Landmarks every part set has: the centre of the lower jaw's bounding box (the seed's
// "geometrical centre of the lower jaw") and each part's box centre. A generator's own win.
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

void applyEdits(const Scenario& s, PartSet& set) {
  for (const EditSettings& e : s.edits) {
    const Eigen::AngleAxisd R(e.rotation_rad, e.rotation_axis);
    int moved = 0;
    for (Part& p : set.parts) {
      if (p.jaw != e.jaw || p.region != e.region) continue;
      for (Vec3& v : p.mesh_W.vertices) v = R * (v - e.rotation_centre_m) + e.rotation_centre_m + e.translation_m;
      ++moved;
    }
    if (moved == 0)
      throw InputError(e.file, "edits.move.region", e.line, std::string("no part in region '") + e.region + "' on the " + jawName(e.jaw) + " jaw");
  }
}

}  // namespace

void registerGenerator(const std::string& name, GeneratorFunction generator) { registry()[name] = std::move(generator); }
bool hasGenerator(const std::string& name) { return registry().count(name) > 0; }

BuiltModel buildModel(const Scenario& s) {
  BuiltModel out;
  Model& model = out.model;
  model.name = s.name;
  out.parts = gatherParts(s, out.warnings);
  addComputedLandmarks(out.parts);  // before edits: the muscles' nodes stay where anatomy puts them
  applyEdits(s, out.parts);

  // Lower jaw mass properties and body frame (centre of mass, principal axes).
  if (s.mass.from_meshes) {
    for (const Part& p : out.parts.parts)
      if (p.jaw == Jaw::kLower && p.closed) out.lower_mass = combine(out.lower_mass, massProperties(p.mesh_W, s.mass.density_kg_per_m3));
    if (!(out.lower_mass.mass_kg > 0)) throw InputError(s.file, "lower_jaw.mass_from", -1, "the lower jaw has no closed part to take its mass from");
  } else {
    out.lower_mass.mass_kg = s.mass.mass_kg;
    out.lower_mass.p_com = s.mass.p_Wcom;
    out.lower_mass.inertia_com = s.mass.inertia_kg_m2;
  }
  const PrincipalAxes axes = principalAxes(out.lower_mass.inertia_com);
  model.lower_body.mass_kg = out.lower_mass.mass_kg;
  model.lower_body.principal_inertia_kg_m2 = axes.moments;
  model.lower_body.X_WB0.linear() = axes.R_FP;
  model.lower_body.X_WB0.translation() = out.lower_mass.p_com;
  model.X_LW0 = model.lower_body.X_WB0.inverse();

  // One contact surface per jaw and region.
  std::map<std::pair<int, std::string>, int> surface_of;
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    std::set<std::string> regions;
    for (const Part& p : out.parts.parts)
      if (p.jaw == jaw) regions.insert(p.region);
    for (const std::string& region : regions) {
      TriMesh mesh;
      std::vector<std::string> names;
      for (const Part& p : out.parts.parts)
        if (p.jaw == jaw && p.region == region) {
          append(mesh, p.mesh_W);
          names.push_back(p.name);
        }
      double offset = 0;
      for (const RegionSettings& r : s.regions)
        if (r.name == region) offset = jaw == Jaw::kUpper ? r.offset_upper_m : r.offset_lower_m;
      if (jaw == Jaw::kLower) mesh = transformed(mesh, model.X_LW0);
      std::vector<double> offsets(mesh.vertexCount(), offset);
      surface_of[{static_cast<int>(jaw), region}] = static_cast<int>(model.surfaces.size());
      model.surfaces.push_back({region, jaw, ContactSurface(std::move(mesh), std::move(offsets)), names});
    }
  }
  for (const RegionSettings& r : s.regions)
    if (!surface_of.count({0, r.name}) && !surface_of.count({1, r.name}))
      throw InputError(s.file, "regions." + r.name, -1, "no part belongs to region '" + r.name + "'");

  // Contact pairs: by default every region present on both jaws.
  std::vector<PairSettings> pairs = s.pairs;
  if (pairs.empty())
    for (const auto& [key, index] : surface_of)
      if (key.first == 0 && surface_of.count({1, key.second})) pairs.push_back({key.second, s.default_law, s.default_mode, {}, s.file});
  for (const PairSettings& ps : pairs) {
    const auto upper = surface_of.find({0, ps.region});
    const auto lower = surface_of.find({1, ps.region});
    if (upper == surface_of.end() || lower == surface_of.end())
      throw InputError(s.file, "contact.pairs", -1, "region '" + ps.region + "' needs parts on both jaws to make a contact pair");
    ContactPairModel pair;
    pair.region = ps.region;
    pair.upper_surface = upper->second;
    pair.lower_surface = lower->second;
    pair.law = ps.law;
    const int region = static_cast<int>(model.pairs.size());
    const double share = ps.mode == ContactMode::kTwoWay ? 0.5 : 1.0;
    if (ps.mode != ContactMode::kUpperNodes) pair.passes.push_back({lower->second, upper->second, Jaw::kLower, region, share});
    if (ps.mode != ContactMode::kLowerNodes) pair.passes.push_back({upper->second, lower->second, Jaw::kUpper, region, share});
    model.pairs.push_back(pair);
  }

  // Auxiliary nodes, springs, loads.
  for (const NodeSettings& n : s.nodes) {
    Vec3 p_W;
    if (n.p_W) {
      p_W = *n.p_W;
    } else {
      const Landmark* l = findLandmark(out.parts, n.landmark);
      if (!l) {
        std::string known;
        for (const Landmark& k : out.parts.landmarks) known += (known.empty() ? "" : ", ") + k.name;
        throw InputError(s.file, "nodes." + n.name + ".at", -1, "unknown landmark '" + n.landmark + "' (known: " + known + ")");
      }
      p_W = l->p_W;
    }
    model.nodes.push_back({n.name, model.X_LW0 * p_W});
  }
  auto nodeWorld = [&](const std::string& name, const std::string& key) {
    const NamedNode* n = model.findNode(name);
    if (!n) throw InputError(s.file, key, -1, "unknown node '" + name + "' (define it under 'nodes')");
    return Vec3(model.lower_body.X_WB0 * n->p_LN);
  };
  for (const SpringSettings& sp : s.springs) {
    ClenchSpringSettings cs;
    cs.name = sp.node;
    cs.p_WN0 = nodeWorld(sp.node, "clench.springs.node");
    cs.axis_W = s.clench_axis_W;
    cs.stiffness_N_per_m = sp.stiffness_N_per_m;
    cs.prestrain_m = sp.prestrain_m;
    model.springs.emplace_back(cs, model.X_LW0);
  }
  model.vertical_W = s.clench_axis_W;
  for (const LoadSettings& ls : s.loads) {
    PointLoad load;
    load.node = ls.node;
    load.p_LN = model.X_LW0 * nodeWorld(ls.node, "loads.node");
    for (int k = 0; k < 3; ++k) load.force_N[k] = ls.force[k].resolve(s.time.duration_s);
    model.loads.push_back(load);
  }

  // Time stepping.
  IntegratorSettings& in = model.integrator;
  in.duration_s = s.time.duration_s;
  in.output_interval_s = s.time.output_interval_s;
  in.mass_damping_per_s = s.time.mass_damping_per_s;
  in.gravity_W = s.time.gravity_m_per_s2;
  in.skin_m = s.skin_m;
  out.initial_stable_step = estimateInitialStableStep(model);
  const double critical = out.initial_stable_step.critical_dt_s;
  if (s.time.dt_s) {
    in.dt_s = *s.time.dt_s;
    if (in.dt_s > critical)
      out.warnings.push_back("time.dt_s = " + std::to_string(in.dt_s) + " s exceeds the estimated critical step " +
                             std::to_string(critical) + " s: the run may become unstable");
  } else {
    if (!std::isfinite(critical)) throw InputError(s.file, "time.dt", -1, "dt: auto needs contact or springs to estimate the critical step");
    // A whole number of steps per output interval, so output times are exact.
    const double steps = std::ceil(in.output_interval_s / (s.time.dt_safety * critical));
    in.dt_s = in.output_interval_s / steps;
  }
  for (const PhaseSettings& p : s.phases) model.phases.push_back({p.name, p.end.seconds(s.time.duration_s)});
  return out;
}

}  // namespace quern::io
