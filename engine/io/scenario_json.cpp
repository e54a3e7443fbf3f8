#include "engine/io/scenario_json.h"

#include <map>

#include "engine/core/units.h"

namespace quern::io {

using namespace units;

namespace {

std::map<std::string, RecipeJsonFunction>& recipeRegistry() {
  static std::map<std::string, RecipeJsonFunction> registry;
  return registry;
}

// The inline overrides as the scenario gives them: numbers as numbers, lists and maps kept.
nlohmann::json yamlJson(const YAML::Node& n) {
  if (n.IsSequence()) {
    nlohmann::json list = nlohmann::json::array();
    for (const YAML::Node& item : n) list.push_back(yamlJson(item));
    return list;
  }
  if (n.IsMap()) {
    nlohmann::json map = nlohmann::json::object();
    for (const auto& kv : n) map[kv.first.as<std::string>()] = yamlJson(kv.second);
    return map;
  }
  if (!n.IsScalar()) return nullptr;
  double number = 0;
  if (YAML::convert<double>::decode(n, number)) return number;
  return n.as<std::string>();
}

nlohmann::json lawJson(const ContactLaw& law) {
  return {
      {"law", law.penalty.law == StiffnessLaw::kPerNode ? "per_node" : "pressure"},
      {"stiffness_N_per_m", law.penalty.stiffness_N_per_m},
      {"pressure_N_per_m3", law.penalty.pressure_N_per_m3},
      {"damping_s", law.penalty.damping_s},
      {"friction",
       {{"mu", law.friction.mu}, {"stick_stiffness_ratio", law.friction.stick_stiffness_ratio}}}};
}

const char* modeName(ContactMode m) {
  return m == ContactMode::kTwoWay       ? "two_way"
         : m == ContactMode::kLowerNodes ? "lower_nodes"
                                         : "upper_nodes";
}

nlohmann::json timeJson(const TimeValue& t) {
  return t.dimless ? nlohmann::json{{"t_dimless", t.value}} : nlohmann::json{{"s", t.value}};
}

}  // namespace

nlohmann::json loadLawJson(const LawSettings& l, const std::string& unit,
                           const std::string& table_values) {
  switch (l.kind) {
    case LoadLaw::Kind::kZero:
      return {{"law", "zero"}};
    case LoadLaw::Kind::kConstant:
      return {{"law", "constant"}, {"value" + unit, l.value_N}, {"start", timeJson(l.start)}};
    case LoadLaw::Kind::kRamp:
      return {{"law", "ramp"},
              {"from" + unit, l.from_N},
              {"to" + unit, l.to_N},
              {"t0", timeJson(l.t0)},
              {"t1", timeJson(l.t1)}};
    case LoadLaw::Kind::kSinusoid:
      return {{"law", "sinusoid"},
              {"amplitude" + unit, l.amplitude_N},
              {"frequency_Hz", l.frequency_Hz},
              {"phase_rad", l.phase_rad},
              {"offset" + unit, l.offset_N},
              {"start", timeJson(l.start)}};
    case LoadLaw::Kind::kTable:
      return {{"law", "table"},
              {l.table_dimless ? "t_dimless" : "t_s", l.table_t},
              {table_values, l.table_F_N}};
  }
  return {};
}

namespace {

nlohmann::json partJson(const PartSettings& p) {
  return {{"name", p.name},
          {"jaw", jawName(p.jaw)},
          {"region", p.region},
          {"mesh", p.mesh_path},
          {"unit_m", p.unit_m},
          {"allow_unusual_size", p.allow_unusual_size},
          {"closed", p.closed},
          {"side", p.flip ? "back" : "front"},
          {"max_depth_mm", p.max_depth_m * kMmPerM}};
}

nlohmann::json editJson(const EditSettings& e) {
  switch (e.kind) {
    case EditSettings::Kind::kMove:
      return {{"move",
               {{"jaw", jawName(e.jaw)},
                {"region", e.region},
                {"translate_mm", jsonMm(e.translation_m)},
                {"rotate_deg", degrees(e.rotation_rad)},
                {"axis", jsonVec(e.rotation_axis)},
                {"about_mm", jsonMm(e.rotation_centre_m)}}}};
    case EditSettings::Kind::kRemove:
      return {{"remove", {{"jaw", jawName(e.jaw)}, {"region", e.region}}}};
    case EditSettings::Kind::kAddPart:
      return {{"add_part", partJson(*e.part)}};
    case EditSettings::Kind::kCrown:
      return {{e.implant ? "implant" : "crown",
               {{"jaw", jawName(e.jaw)},
                {"tooth", e.region},
                {"height_offset_mm", e.crown_height_offset_m * kMmPerM},
                {"height_from", e.crown_from_touch ? "touch" : "original"},
                {"shape", e.crown_mirror ? "mirror" : "generic"},
                {"fossa_depth_mm", e.crown_fossa_depth_m * kMmPerM},
                {"inset_mm", e.crown_inset_m * kMmPerM}}}};
  }
  return {};
}

// The time block, with the integrator and its settings.
nlohmann::json timeSettingsJson(const TimeSettings& ts) {
  nlohmann::json t = {{"duration_s", ts.duration_s},
                      {"dt_safety", ts.dt_safety},
                      {"output_interval_s", ts.output_interval_s},
                      {"mass_damping_per_s", ts.mass_damping_per_s},
                      {"gravity_m_per_s2", jsonVec(ts.gravity_W)},
                      {"integrator", kIntegratorNames[static_cast<int>(ts.integrator)]}};
  const ImplicitSettings& im = ts.implicit;
  t["implicit"] = {{"dt_min_s", im.dt_min_s},
                   {"dt_max_s", im.dt_max_s},
                   {"dt_initial_s", im.dt_initial_s},
                   {"tolerance_m", im.tolerance_m}};
  const QuasiStaticSettings& qs = ts.quasi_static;
  t["quasi_static"] = {{"load_steps", qs.load_steps},
                       {"ramp_clench", qs.ramp_clench},
                       {"stabilization_per_s", qs.stabilization_per_s},
                       {"max_bisections", qs.max_bisections}};
  const NewtonSettings& nw = ts.newton;
  t["newton"] = {{"force_tolerance_N", nw.force_tolerance_N},
                 {"relative_tolerance", nw.relative_tolerance},
                 {"stall_tolerance", nw.stall_tolerance},
                 {"max_iterations", nw.max_iterations},
                 {"max_step_m", nw.max_step_m}};
  // As a scenario writes it: the step with its unit, or the word auto under the bare key.
  if (ts.dt_s)
    t["dt_s"] = *ts.dt_s;
  else
    t["dt"] = "auto";
  return t;
}

}  // namespace

void registerRecipeJson(const std::string& generator, RecipeJsonFunction resolve) {
  recipeRegistry()[generator] = std::move(resolve);
}

nlohmann::json toJson(const Scenario& s) {
  nlohmann::json j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["file"] = s.file;
  j["bases"] = s.bases;
  if (s.generator) {
    j["geometry"] = {{"generator", s.generator->name}, {"recipe", s.generator->recipe_path}};
    if (s.generator->overrides)
      j["geometry"]["recipe_overrides"] = yamlJson(s.generator->overrides);
    auto resolve = recipeRegistry().find(s.generator->name);
    if (resolve != recipeRegistry().end())
      j["geometry"]["recipe_resolved"] = resolve->second(*s.generator);
  }
  for (const PartSettings& p : s.parts) j["parts"].push_back(partJson(p));
  j["lower_jaw"] = {{"mass_from", s.mass.from_meshes ? "meshes" : "given"},
                    {"density_kg_per_m3", s.mass.density_kg_per_m3}};
  if (!s.mass.from_meshes) {
    j["lower_jaw"]["mass_kg"] = s.mass.mass_kg;
    j["lower_jaw"]["centre_of_mass_mm"] = jsonMm(s.mass.p_com_W);
    // In the reader's order [Ixx, Iyy, Izz, Ixy, Iyz, Izx].
    const Mat3& I = s.mass.inertia_kg_m2;
    j["lower_jaw"]["inertia_kg_m2"] = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(1, 2), I(2, 0)};
  }
  for (const RegionSettings& r : s.regions)
    j["regions"][r.name] = {{"offset_upper_mm", r.offset_upper_m * kMmPerM},
                            {"offset_lower_mm", r.offset_lower_m * kMmPerM},
                            {"seat", r.seat},
                            {"seat_upper_fraction", r.seat_upper_fraction}};
  j["contact"] = lawJson(s.default_law);
  j["contact"]["mode"] = modeName(s.default_mode);
  j["contact"]["skin_mm"] = s.skin_m * kMmPerM;
  for (const PairSettings& p : s.pairs) {
    nlohmann::json pj = lawJson(p.law);
    pj["name"] = p.name;
    pj["upper"] = p.upper;
    pj["lower"] = p.lower;
    pj["mode"] = modeName(p.mode);
    j["contact"]["pairs"].push_back(pj);
  }
  for (const ReportRegionSettings& r : s.report_regions) j["report_regions"][r.name] = r.labels;
  {
    const auto& q = s.initial_penetration;
    j["initial_penetration"] = {
        {"action", InitialPenetrationSettings::kActionNames[static_cast<int>(q.action)]},
        {"open_mm", q.open_m * kMmPerM},
        {"tolerance_mm", q.tolerance_m * kMmPerM}};
  }
  for (const NodeSettings& n : s.nodes)
    j["nodes"][n.name] =
        n.p_W ? nlohmann::json{{"point_mm", jsonMm(*n.p_W)}} : nlohmann::json{{"at", n.landmark}};
  j["clench"]["axis"] = jsonVec(s.clench_axis_W);
  for (const SpringSettings& sp : s.springs)
    j["clench"]["springs"].push_back({{"node", sp.node},
                                      {"stiffness_N_per_m", sp.stiffness_N_per_m},
                                      {"prestrain_mm", sp.prestrain_m * kMmPerM}});
  for (const LoadSettings& l : s.loads)
    j["loads"].push_back({{"node", l.node},
                          {"Fx", loadLawJson(l.force[0])},
                          {"Fy", loadLawJson(l.force[1])},
                          {"Fz", loadLawJson(l.force[2])}});
  for (const EditSettings& e : s.edits) j["edits"].push_back(editJson(e));
  j["time"] = timeSettingsJson(s.time);
  for (const PhaseSettings& p : s.phases)
    j["phases"].push_back({{"name", p.name}, {"end", timeJson(p.end)}});
  addMuscleJson(s, j);
  addMotionJson(s, j);
  addBitePlateJson(s, j);
  if (s.teeth.any())  // mobile teeth, in the key's own form (scenario_teeth.cpp)
    j["teeth"] = {
        {"mobile", s.teeth.all_mobile ? nlohmann::json("all") : nlohmann::json(s.teeth.mobile)},
        {"pdl",
         {{"ogden_mu_Pa", s.teeth.pdl.ogden_mu_Pa},
          {"ogden_alpha", s.teeth.pdl.ogden_alpha},
          {"thickness_um", s.teeth.pdl.thickness_m * 1e6}}}};
  j["output"] = {{"vtk_frames", s.output.vtk_frames}};
  return j;
}

}  // namespace quern::io
