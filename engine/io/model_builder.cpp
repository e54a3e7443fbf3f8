#include "engine/io/model_builder.h"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/io/geometry_edits.h"
#include "engine/io/model_bite_plate.h"
#include "engine/io/model_mobile_teeth.h"
#include "engine/io/model_muscles.h"
#include "engine/io/motion_builder.h"
#include "engine/io/part_sources.h"
#include "engine/io/run_length.h"

namespace quern::io {

namespace {

bool matches(const std::vector<std::string>& patterns, const std::string& label) {
  for (const std::string& p : patterns)
    if (fnmatch(p.c_str(), label.c_str(), 0) == 0) return true;
  return false;
}

// The label's id in model.labels, added at the end if new.
int labelId(Model& model, const std::string& label) {
  std::vector<std::string>& labels = model.labels;
  auto it = std::find(labels.begin(), labels.end(), label);
  if (it != labels.end()) return static_cast<int>(it - labels.begin());
  labels.push_back(label);
  return static_cast<int>(labels.size()) - 1;
}

// The pairs a build assembles and which pair took each part (empty: none).
struct PairPlan {
  std::vector<PairSettings> pairs;
  std::vector<std::string> taken_by;  // parallel to the parts
  std::vector<std::string> mobile;    // mobile teeth's labels: each a lower surface of its own
};

// Lower jaw mass properties and body frame (centre of mass, principal axes).
void placeLowerBody(const Scenario& s, BuiltModel& out) {
  if (s.mass.from_meshes) {
    for (const Part& p : out.parts.parts)
      if (p.jaw == Jaw::kLower && p.closed)
        out.lower_mass =
            combine(out.lower_mass, massProperties(p.mesh_W, s.mass.density_kg_per_m3));
    if (!(out.lower_mass.mass_kg > 0))
      throw InputError(s.file, "lower_jaw.mass_from", -1,
                       "the lower jaw has no closed part to take its mass from");
  } else {
    out.lower_mass.mass_kg = s.mass.mass_kg;
    out.lower_mass.p_com_M = s.mass.p_com_W;
    out.lower_mass.inertia_com = s.mass.inertia_kg_m2;
  }
  const PrincipalAxes axes = principalAxes(out.lower_mass.inertia_com);
  Model& model = out.model;
  model.lower_body.mass_kg = out.lower_mass.mass_kg;
  model.lower_body.principal_inertia_kg_m2 = axes.moments;
  model.lower_body.X_WL0.linear() = axes.R_FP;
  model.lower_body.X_WL0.translation() = out.lower_mass.p_com_M;
  model.X_LW0 = model.lower_body.X_WL0.inverse();
}

// The scenario's pairs, or by default one pair per label present on both jaws; the bolus' last.
std::vector<PairSettings> effectivePairs(const Scenario& s, const PartSet& parts) {
  std::vector<PairSettings> pairs = s.pairs;
  if (s.bolus.present) pairs.push_back(bolusPair(s));
  if (!s.pairs.empty()) return pairs;
  std::vector<std::string> seen;
  for (const Part& p : parts.parts)
    if (std::find(seen.begin(), seen.end(), p.region) == seen.end()) seen.push_back(p.region);
  for (const std::string& label : seen) {
    bool upper = false, lower = false;
    for (const Part& p : parts.parts)
      if (p.region == label) (p.jaw == Jaw::kUpper ? upper : lower) = true;
    if (upper && lower)
      pairs.insert(pairs.end() - (s.bolus.present ? 1 : 0),
                   {label, {label}, {label}, s.default_law, s.default_mode, {}, {s.file}});
  }
  return pairs;
}

// Labels in order of first use by a pair, then the rest; atoms are labels on a jaw.
void assignLabels(const PartSet& parts, const PairPlan& plan, Model& model) {
  for (const PairSettings& ps : plan.pairs)
    for (const Part& p : parts.parts)
      if (matches(p.jaw == Jaw::kUpper ? ps.upper : ps.lower, p.region)) labelId(model, p.region);
  for (const Part& p : parts.parts) labelId(model, p.region);
}

// One side of a pair: the union of the jaw's parts whose labels match (a part serves one pair),
// with the regions' offsets, in W (upper) or L (lower). Returns its index in model.surfaces.
// `only` (a mobile tooth's label) takes that lower part alone; otherwise the mobile teeth are left
// out of a lower side (not of a bolus pair's, whose parts are shared). With allow_empty a side
// without parts gives -1 instead of an error.
int assembleSurface(const Scenario& s, const PairSettings& ps, Jaw jaw, const PartSet& parts,
                    PairPlan& plan, Model& model, const std::string& only = "",
                    bool allow_empty = false) {
  TriMesh mesh;
  std::vector<int> node_label, triangle_label;
  std::vector<std::string> names;
  std::vector<double> offsets;
  double max_depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < parts.parts.size(); ++i) {
    const Part& p = parts.parts[i];
    if (p.jaw != jaw || !matches(jaw == Jaw::kUpper ? ps.upper : ps.lower, p.region)) continue;
    if (jaw == Jaw::kLower && !ps.shares_parts &&
        (only.empty() ? std::count(plan.mobile.begin(), plan.mobile.end(), p.region) > 0
                      : p.region != only))
      continue;
    if (!plan.taken_by[i].empty() && !ps.shares_parts)
      throw InputError(ps.written.file, "contact.pairs", ps.written.line,
                       "part '" + p.name + "' would serve both pairs '" + plan.taken_by[i] +
                           "' and '" + ps.name + "'");
    if (plan.taken_by[i].empty()) plan.taken_by[i] = ps.name;
    double offset = 0;
    for (const RegionSettings& r : s.regions)
      if (r.name == p.region) offset = jaw == Jaw::kUpper ? r.offset_upper_m : r.offset_lower_m;
    const int atom = atomId(labelId(model, p.region), jaw);
    append(mesh, p.mesh_W);
    node_label.resize(mesh.vertexCount(), atom);
    triangle_label.resize(mesh.triangleCount(), atom);
    offsets.resize(mesh.vertexCount(), offset);
    if (!p.closed) max_depth = std::min(max_depth, p.max_depth_m);
    names.push_back(p.name);
  }
  if (mesh.triangles.empty() && allow_empty) return -1;
  if (mesh.triangles.empty())
    throw InputError(ps.written.file, "contact.pairs", ps.written.line,
                     "pair '" + ps.name + "' has no part on the " + jawName(jaw) + " jaw");
  if (jaw == Jaw::kLower) mesh = transformed(mesh, model.X_LW0);
  ContactSurface surface(std::move(mesh), std::move(offsets), std::move(node_label),
                         std::move(triangle_label));
  if (std::isfinite(max_depth)) surface.setOneSidedDepth(max_depth);
  model.surfaces.push_back({ps.name, jaw, std::move(surface), names});
  return static_cast<int>(model.surfaces.size()) - 1;
}

// A pair's passes between its two surfaces (two-way: both sides' nodes), and the pair.
void addPair(const PairSettings& ps, ContactPairModel pair, Model& model) {
  const int index = static_cast<int>(model.pairs.size());
  const double share = ps.mode == ContactMode::kTwoWay ? 0.5 : 1.0;
  if (ps.mode != ContactMode::kUpperNodes)
    pair.passes.push_back({pair.lower_surface, pair.upper_surface, Jaw::kLower, index, share});
  if (ps.mode != ContactMode::kLowerNodes)
    pair.passes.push_back({pair.upper_surface, pair.lower_surface, Jaw::kUpper, index, share});
  model.pairs.push_back(pair);
}

// Each pair's two surfaces, its law and its passes; a mobile tooth the pair takes gets a pair of
// its own against the same upper surface, named pair.tooth (teeth.T46).
void assemblePairs(const Scenario& s, const PartSet& parts, PairPlan& plan, Model& model) {
  for (const PairSettings& ps : plan.pairs) {
    ContactPairModel pair;
    pair.name = ps.name;
    pair.law = ps.law;
    pair.upper_surface = assembleSurface(s, ps, Jaw::kUpper, parts, plan, model);
    std::vector<std::string> teeth;
    if (!ps.shares_parts)
      for (const std::string& label : plan.mobile)
        if (matches(ps.lower, label)) teeth.push_back(label);
    pair.lower_surface =
        assembleSurface(s, ps, Jaw::kLower, parts, plan, model, "", !teeth.empty());
    if (ps.shares_parts)  // the bolus pair (model_muscles.h)
      model.boluses.push_back({"bolus", static_cast<int>(model.pairs.size()),
                               ps.law.penalty.foundation, s.bolus.upper_tooth,
                               s.bolus.lower_tooth});
    if (pair.lower_surface >= 0) addPair(ps, pair, model);
    for (const std::string& label : teeth) {
      ContactPairModel own = pair;
      own.name = ps.name + "." + label;
      own.lower_surface = assembleSurface(s, ps, Jaw::kLower, parts, plan, model, label);
      model.mobile_teeth.push_back(
          mobileToothModel(s, parts, label, own.lower_surface, model.X_LW0));
      addPair(ps, own, model);
    }
  }
  for (const RegionSettings& r : s.regions)
    if (std::find(model.labels.begin(), model.labels.end(), r.name) == model.labels.end())
      throw InputError(r.written.file, "regions." + r.name, r.written.line,
                       "no part carries the label '" + r.name + "'");
}

// The region of both jaws' atoms of every label that matches the patterns.
RegionModel regionOf(const Model& model, const std::string& name,
                     const std::vector<std::string>& patterns) {
  RegionModel r;
  r.name = name;
  r.has_atom.assign(2 * model.labels.size(), 0);
  for (std::size_t l = 0; l < model.labels.size(); ++l)
    if (matches(patterns, model.labels[l]))
      r.has_atom[atomId(static_cast<int>(l), Jaw::kUpper)] =
          r.has_atom[atomId(static_cast<int>(l), Jaw::kLower)] = 1;
  return r;
}

// Reported regions: every label in contact (both jaws' atoms of it), then the scenario's unions.
void addReportedRegions(const Scenario& s, const PartSet& parts, const PairPlan& plan,
                        Model& model) {
  for (const std::string& label : model.labels) {
    bool in_contact = false;
    for (std::size_t i = 0; i < parts.parts.size(); ++i)
      in_contact |= parts.parts[i].region == label && !plan.taken_by[i].empty();
    if (in_contact) model.regions.push_back(regionOf(model, label, {label}));
  }
  for (const ReportRegionSettings& rr : s.report_regions) {
    RegionModel r = regionOf(model, rr.name, rr.labels);
    if (std::find(r.has_atom.begin(), r.has_atom.end(), 1) == r.has_atom.end())
      throw InputError(rr.written.file, "report_regions." + rr.name, rr.written.line,
                       "no label matches its patterns");
    std::erase_if(model.regions, [&](const RegionModel& e) { return e.name == rr.name; });
    model.regions.push_back(std::move(r));
  }
}

// Auxiliary nodes: at a point or a landmark, fixed to the lower jaw.
void placeNodes(const Scenario& s, const PartSet& parts, Model& model) {
  for (const NodeSettings& n : s.nodes) {
    Vec3 p_W;
    if (n.p_W) {
      p_W = *n.p_W;
    } else {
      const Landmark* l = findLandmark(parts, n.landmark);
      if (!l) {
        std::string known;
        for (const Landmark& k : parts.landmarks) known += (known.empty() ? "" : ", ") + k.name;
        throw InputError(n.written.file, "nodes." + n.name + ".at", n.written.line,
                         "unknown landmark '" + n.landmark + "' (known: " + known + ")");
      }
      p_W = l->p_W;
    }
    model.nodes.push_back({n.name, model.X_LW0 * p_W});
  }
}

// Overlap at rest: report it, and open the jaw along the clench axis if the scenario says so
// (the body-frame geometry and nodes move with the jaw).
void resolveInitialOverlap(const Scenario& s, BuiltModel& out) {
  Model& model = out.model;
  out.penetration_at_rest = initialPenetration(model, model.lower_body.X_WL0);
  const InitialPenetrationSettings& ip = s.initial_penetration;
  if (ip.action == InitialPenetrationSettings::Action::kError &&
      out.penetration_at_rest.deepest_m > ip.tolerance_m)
    throw InputError(ip.written.file.empty() ? s.file : ip.written.file,
                     "initial_penetration.action", ip.written.line,
                     describe(out.penetration_at_rest) +
                         " at the start; open the jaw (action: open or separate) or fix the "
                         "geometry");
  if (ip.action == InitialPenetrationSettings::Action::kOpen) out.opened_m = ip.open_m;
  if (ip.action == InitialPenetrationSettings::Action::kSeparate)
    out.opened_m = separationDistance(model, model.lower_body.X_WL0, ip.tolerance_m);
  if (out.opened_m > 0) {
    model.lower_body.X_WL0.translation() -= out.opened_m * model.vertical_W;
    model.X_LW0 = model.lower_body.X_WL0.inverse();
  }
}

// Seated regions: the offsets take up the joint space at the start pose.
void seatRegions(const Scenario& s, BuiltModel& out) {
  Model& model = out.model;
  for (const RegionSettings& r : s.regions) {
    if (!r.seat) continue;
    const int label = static_cast<int>(std::find(model.labels.begin(), model.labels.end(), r.name) -
                                       model.labels.begin());
    constexpr double kSeatSearch_m = 10e-3;  // a joint space is a few millimetres
    const double gap = minimumGap(model, model.lower_body.X_WL0, label, kSeatSearch_m);
    if (!std::isfinite(gap))
      throw InputError(
          r.written.file, "regions." + r.name + ".seat", r.written.line,
          "the two surfaces labelled '" + r.name + "' do not face each other within 10 mm");
    out.seated.push_back({r.name, gap});
    for (SurfaceModel& sm : model.surfaces) {
      std::vector<char> which(sm.surface.nodeCount(), 0);
      for (std::size_t i = 0; i < which.size(); ++i)
        which[i] = labelOfAtom(sm.surface.nodeLabel(i)) == label;
      sm.surface.setOffsets(
          which, std::max(0.0, gap) *
                     (sm.jaw == Jaw::kUpper ? r.seat_upper_fraction : 1.0 - r.seat_upper_fraction));
    }
  }
  out.penetration_at_start = initialPenetration(model, model.lower_body.X_WL0);
  if (out.penetration_at_start.deepest_m > s.initial_penetration.tolerance_m)
    out.warnings.push_back(describe(out.penetration_at_start) +
                           " at the start: expect a force spike (initial_penetration: {action: "
                           "open | separate | error} in the scenario)");
}

// Clench springs and point loads at their nodes, where the jaw is at the start.
void addSpringsAndLoads(const Scenario& s, Model& model) {
  auto nodeWorld = [&](const std::string& name, const std::string& key, const WrittenAt& at) {
    const NamedNode* n = model.findNode(name);
    if (!n)
      throw InputError(at.file.empty() ? s.file : at.file, key, at.line,
                       "unknown node '" + name + "' (define it under 'nodes')");
    return Vec3(model.lower_body.X_WL0 * n->p_LN);
  };
  for (const SpringSettings& sp : s.springs) {
    ClenchSpringSettings cs;
    cs.name = sp.node;
    cs.p_WN0 = nodeWorld(sp.node, "clench.springs.node", sp.at);
    cs.axis_W = s.clench_axis_W;
    cs.stiffness_N_per_m = sp.stiffness_N_per_m;
    cs.prestrain_m = sp.prestrain_m;
    model.springs.emplace_back(cs, model.X_LW0);
  }
  for (const LoadSettings& ls : s.loads) {
    PointLoad load;
    load.node = ls.node;
    load.p_LN = model.X_LW0 * nodeWorld(ls.node, "loads.node", ls.at);
    for (int k = 0; k < 3; ++k) load.force_N[k] = ls.force[k].resolve(s.time.duration_s);
    model.loads.push_back(load);
  }
}

// The time step (given, or automatic: a whole number of steps per output interval under the
// critical step) and the phases.
void chooseTimeStep(const Scenario& s, BuiltModel& out) {
  Model& model = out.model;
  IntegratorSettings& in = model.integrator;
  in.kind = s.time.integrator;
  in.implicit = s.time.implicit;
  in.quasi_static = s.time.quasi_static;
  in.newton = s.time.newton;
  in.duration_s = s.time.duration_s;
  in.output_interval_s = s.time.output_interval_s;
  in.mass_damping_per_s = s.time.mass_damping_per_s;
  in.gravity_W = s.time.gravity_W;
  in.skin_m = s.skin_m;
  out.initial_stable_step = estimateInitialStableStep(model);
  const double critical = out.initial_stable_step.critical_dt_s;
  if (model.motion.mode == MotionModel::Mode::kKinematic) {
    // The pose follows the motion: nothing is integrated, one contact evaluation per output.
    if (s.time.dt_s && std::abs(*s.time.dt_s - in.output_interval_s) > 1e-12 * in.output_interval_s)
      throw InputError(s.file, "time.dt_s", -1,
                       "the kinematic mode steps once per output: leave dt out or make it the "
                       "output interval");
    in.dt_s = in.output_interval_s;
  } else if (in.kind != IntegratorKind::kExplicit) {
    // The implicit integrators choose their own steps; dt_s waits for a switch to explicit.
    if (s.time.dt_s) in.dt_s = *s.time.dt_s;
  } else if (s.time.dt_s) {
    in.dt_s = *s.time.dt_s;
    if (in.dt_s > critical)
      out.warnings.push_back("time.dt_s = " + std::to_string(in.dt_s) +
                             " s exceeds the estimated critical step " + std::to_string(critical) +
                             " s: the run may become unstable");
  } else {
    if (!std::isfinite(critical))
      throw InputError(s.file, "time.dt", -1,
                       "dt: auto needs contact or springs to estimate the critical step");
    // A whole number of steps per output interval, so output times are exact.
    const double steps = std::ceil(in.output_interval_s / (s.time.dt_safety * critical));
    in.dt_s = in.output_interval_s / steps;
  }
  for (const PhaseSettings& p : s.phases)
    model.phases.push_back({p.name, p.end.seconds(s.time.duration_s)});
}

}  // namespace

BuiltModel buildModel(const Scenario& s) {
  BuiltModel out;
  out.model.name = s.name;
  out.model.vertical_W = s.clench_axis_W;
  out.parts = gatherParts(s, out.warnings);
  addComputedLandmarks(out.parts);  // before edits: the muscles' nodes stay where anatomy puts them
  applyEdits(s, out.parts, s.clench_axis_W);
  addBolusPart(s, out.parts, s.clench_axis_W);
  addBitePlatePart(s, out.parts);
  placeLowerBody(s, out);
  PairPlan plan{effectivePairs(s, out.parts), std::vector<std::string>(out.parts.parts.size()),
                mobileToothLabels(s, out.parts, out.warnings)};
  if (s.bite_plate.present) plan.pairs.push_back(bitePlatePair(s));
  assignLabels(out.parts, plan, out.model);
  assemblePairs(s, out.parts, plan, out.model);
  addReportedRegions(s, out.parts, plan, out.model);
  placeNodes(s, out.parts, out.model);
  resolveInitialOverlap(s, out);
  openToBitePlate(s, out);
  seatRegions(s, out);
  addMuscles(s, out);
  addSpringsAndLoads(s, out.model);
  buildMotion(s, out.opened_m, out.model);
  chooseTimeStep(s, out);
  checkRunLength(s, out);
  return out;
}

}  // namespace quern::io
