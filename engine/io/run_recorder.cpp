#include "engine/io/run_recorder.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "engine/analysis/contact_pressure.h"
#include "engine/core/error.h"
#include "engine/core/units.h"
#include "engine/dynamics/stop_times.h"
#include "engine/io/atomic_file.h"
#include "engine/io/bite_plate_csv.h"
#include "engine/io/findings_json.h"
#include "engine/io/guidance_csv.h"
#include "engine/io/muscle_vtk.h"
#include "engine/io/output_folder.h"
#include "engine/io/scenario_json.h"

namespace quern::io {

namespace fs = std::filesystem;
using namespace units;

namespace {

const char* kindName(ResultantKind k) {
  return k == ResultantKind::kForce ? "force" : k == ResultantKind::kCouple ? "couple" : "none";
}

// The node whose motion pose.csv follows: the first loaded node, else the first auxiliary node.
Vec3 controlNode_L(const Model& model) {
  if (!model.loads.empty()) return model.loads.front().p_LN;
  if (!model.nodes.empty()) return model.nodes.front().p_LN;
  return Vec3::Zero();
}

// The total contact force along the clench axis, on the upper jaw (as the regions' forces).
double contactVertical_N(const Simulation& sim) {
  return -sim.forces().contact_F_W.dot(sim.model().vertical_W);
}

nlohmann::json regionJson(const RegionResult& r) {
  nlohmann::json j = {
      {"resultant", kindName(r.axis.kind)}, {"vertical_share_pct", r.vertical_share_pct},
      {"F_over_clench", r.F_over_clench},   {"F_N", jsonVec(r.axis.F)},
      {"M_Nm", jsonVec(r.axis.M_O)},        {"contact_nodes", r.contact_nodes},
      {"area_mm2", r.area_m2 * kMm2PerM2},  {"max_pen_mm", r.max_penetration_m * kMmPerM}};
  if (r.axis.kind == ResultantKind::kForce) j["action_point_mm"] = jsonMm(r.axis.r);
  if (r.has_centroid) j["centroid_mm"] = jsonMm(r.centroid_W);
  if (r.has_pierce) j["pierce_mm"] = jsonMm(r.pierce_W);
  return j;
}

// The compiled model's sizes, names and lower jaw, for summary.json.
nlohmann::json modelJson(const Model& model) {
  nlohmann::json m;
  std::size_t nodes = 0, triangles = 0;
  for (const SurfaceModel& s : model.surfaces) {
    m["surfaces"].push_back({{"pair", s.pair},
                             {"jaw", jawName(s.jaw)},
                             {"parts", s.parts},
                             {"nodes", s.surface.nodeCount()},
                             {"triangles", s.surface.mesh().triangleCount()},
                             {"area_mm2", surfaceArea(s.surface.mesh()) * kMm2PerM2}});
    nodes += s.surface.nodeCount();
    triangles += s.surface.mesh().triangleCount();
  }
  m["nodes"] = nodes;
  m["triangles"] = triangles;
  for (const ContactPairModel& p : model.pairs) m["pairs"].push_back(p.name);
  for (const RegionModel& r : model.regions) m["regions"].push_back(r.name);
  m["labels"] = model.labels;  // region_id in the VTK frames indexes this list
  m["lower_jaw"] = {
      {"mass_kg", model.lower_body.mass_kg},
      {"centre_of_mass_mm", jsonMm(model.lower_body.X_WL0.translation())},
      {"principal_inertia_kg_mm2", jsonVec(model.lower_body.principal_inertia_kg_m2 * kMm2PerM2)}};
  for (const NamedNode& n : model.nodes)
    m["nodes_mm"][n.name] = jsonMm(model.lower_body.X_WL0 * n.p_LN);
  return m;
}

// Tooth centroids at the start, for occlusal maps.
nlohmann::json toothCentroidsJson(const Model& model) {
  nlohmann::json teeth;
  const Iso3& X_WL0 = model.lower_body.X_WL0;
  for (const SurfaceModel& sm : model.surfaces) {
    std::map<int, std::pair<Vec3, int>> sums;
    for (std::size_t i = 0; i < sm.surface.nodeCount(); ++i) {
      // Eigen vectors start uninitialised: the pair must be built from zero explicitly.
      auto& e =
          sums.try_emplace(labelOfAtom(sm.surface.nodeLabel(i)), Vec3::Zero(), 0).first->second;
      e.first += sm.surface.node(i);
      ++e.second;
    }
    for (const auto& [label, e] : sums) {
      if (!toothNumber(model.labels[label])) continue;
      Vec3 centroid = e.first / e.second;
      if (sm.jaw == Jaw::kLower) centroid = X_WL0 * centroid;
      teeth[model.labels[label]] = {{"jaw", jawName(sm.jaw)}, {"centroid_mm", jsonMm(centroid)}};
    }
  }
  return teeth;
}

nlohmann::json clenchJson(const Model& model) {
  nlohmann::json c;
  for (const ClenchSpring& s : model.springs)
    c["springs"].push_back({{"node", s.name},
                            {"stiffness_N_per_m", s.stiffness_N_per_m},
                            {"prestrain_mm", s.prestrain_m * kMmPerM},
                            {"initial_force_N", s.initialForce_N()}});
  c["total_N"] = model.initialClenchForce_N();
  return c;
}

nlohmann::json penetrationJson(const BuiltModel& built) {
  const PenetrationReport& rest = built.penetration_at_rest;
  const PenetrationReport& start = built.penetration_at_start;
  nlohmann::json j = {{"at_rest_nodes", rest.nodes},
                      {"at_rest_deepest_mm", rest.deepest_m * kMmPerM},
                      {"at_rest_deepest_label", rest.deepest_label},
                      {"at_rest_deepest_at_mm", jsonMm(rest.deepest_p_W)},
                      {"opened_mm", built.opened_m * kMmPerM},
                      {"at_start_nodes", start.nodes},
                      {"at_start_deepest_mm", start.deepest_m * kMmPerM},
                      {"at_start_deepest_label", start.deepest_label}};
  for (const auto& [region, layer] : built.seated) j["seated_mm"][region] = layer * kMmPerM;
  return j;
}

// A phase's teeth, arch balance and guidance at its end.
void addOcclusionJson(const Model& model, const PhaseSnapshot& p, const Vec3& left_W,
                      nlohmann::json& pj) {
  const OcclusionReport o = reduceOcclusion(model, p.regions);
  for (const ToothForce& t : o.teeth)
    pj["teeth"]["T" + std::to_string(t.fdi)] = {{"share_pct", t.share_pct},
                                                {"vertical_N", t.vertical_N}};
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    const ArchBalance& a = o.arch(jaw);
    pj["balance"][jawName(jaw)] = {{"bite_N", a.total_vertical_N},
                                   {"left_pct", a.left_pct},
                                   {"right_pct", a.right_pct},
                                   {"anterior_pct", a.anterior_pct},
                                   {"posterior_pct", a.posterior_pct}};
    if (a.has_centre)
      pj["balance"][jawName(jaw)]["centre_of_force_mm"] = jsonMm(a.centre_of_force_W);
  }
  pj["guidance"] = guidanceJson(guidanceAt(o, left_W, p.control_displacement_W));
}

// pose.csv: the control node, the rotation, every force on the jaw (docs/outputs.md).
std::vector<std::string> poseColumns(const Model& model) {
  std::vector<std::string> columns{"time_s",  "t_dimless", "NCx_mm",  "NCy_mm", "NCz_mm",
                                   "dNCx_mm", "dNCy_mm",   "dNCz_mm", "qw",     "qx",
                                   "qy",      "qz",        "rx_deg",  "ry_deg", "rz_deg"};
  for (const ClenchSpring& s : model.springs)
    for (const char* a : {"x", "y", "z"}) columns.push_back("spring_" + s.name + "_F" + a + "_N");
  for (const PointLoad& l : model.loads)
    for (const char* a : {"x", "y", "z"}) columns.push_back("load_" + l.node + "_F" + a + "_N");
  for (const char* a : {"x", "y", "z"}) columns.push_back(std::string("contact_F") + a + "_N");
  if (model.musculature) {
    // The jaw's balance: the muscles' wrench against the contacts' (torques about the centre of
    // mass).
    for (const char* a : {"x", "y", "z"}) columns.push_back(std::string("contact_T") + a + "_Nm");
    for (const char* a : {"x", "y", "z"}) columns.push_back(std::string("muscles_F") + a + "_N");
    for (const char* a : {"x", "y", "z"}) columns.push_back(std::string("muscles_T") + a + "_Nm");
  }
  columns.push_back("kinetic_J");
  return columns;
}

// teeth.csv: force, share and contact per tooth; a mobile tooth's deflection on its PDL.
std::vector<std::string> toothColumns(const Model& model) {
  std::vector<std::string> columns{"time_s",
                                   "tooth_fdi",
                                   "jaw",
                                   "Fx_N",
                                   "Fy_N",
                                   "Fz_N",
                                   "F_N",
                                   "share_pct",
                                   "contact_nodes",
                                   "contact_area_mm2",
                                   "peak_pressure_MPa"};
  // Mobile teeth (dynamics/mobile_teeth.h): the deflection on the PDL, empty for a rigid tooth.
  if (!model.mobile_teeth.empty())
    columns.insert(columns.end(),
                   {"intrusion_um", "tipping_mrad", "tipping_a_mrad", "tipping_b_mrad"});
  return columns;
}

}  // namespace

RunRecorder::RunRecorder(const BuiltModel& built, const Scenario& scenario,
                         const std::string& out_dir, Progress progress, bool overwrite)
    : built_(built),
      scenario_(scenario),
      dir_(out_dir),
      progress_(std::move(progress)),
      findings_(built.model) {
  if (!dir_.empty()) prepareRunFolder(dir_, overwrite);
  // No folder: the tables are kept in memory only (recordInto).
  auto in_dir = [&](const char* name) {
    return dir_.empty() ? std::string() : (fs::path(dir_) / name).string();
  };
  const Model& model = built.model;
  if (!dir_.empty() && scenario.bite_plate.present)
    writeBitePlateCsv(built, scenario.bite_plate, in_dir("bite_plate.csv"));
  resultants_ = std::make_unique<CsvWriter>(
      in_dir("resultants.csv"), std::vector<std::string>{"time_s",        "t_dimless",
                                                         "region",        "resultant",
                                                         "Fx_N",          "Fy_N",
                                                         "Fz_N",          "Mx_Nm",
                                                         "My_Nm",         "Mz_Nm",
                                                         "ax_mm",         "ay_mm",
                                                         "az_mm",         "cx_mm",
                                                         "cy_mm",         "cz_mm",
                                                         "px_mm",         "py_mm",
                                                         "pz_mm",         "Mcx_Nm",
                                                         "Mcy_Nm",        "Mcz_Nm",
                                                         "contact_nodes", "area_mm2",
                                                         "max_pen_mm",    "vertical_share_pct",
                                                         "F_over_clench"});
  pose_ = std::make_unique<CsvWriter>(in_dir("pose.csv"), poseColumns(model));

  bool has_teeth = false;
  for (const RegionModel& r : model.regions) has_teeth |= toothNumber(r.name).has_value();
  if (has_teeth) {
    teeth_ = std::make_unique<CsvWriter>(in_dir("teeth.csv"), toothColumns(model));
    occlusion_ = std::make_unique<CsvWriter>(
        in_dir("occlusion.csv"),
        std::vector<std::string>{"time_s", "jaw", "bite_N", "left_pct", "right_pct", "anterior_pct",
                                 "posterior_pct", "cofx_mm", "cofy_mm", "cofz_mm"});
    guidance_ = openGuidanceCsv(in_dir("guidance.csv"));
  }
  if (model.integrator.kind != IntegratorKind::kExplicit)
    steps_ = std::make_unique<CsvWriter>(
        in_dir("steps.csv"),
        std::vector<std::string>{"time_s", "step_s", "newton_iterations", "evaluations", "rejected",
                                 "residual_N", "error_um", "stabilization_N"});
  if (MuscleRecorder::wanted(model)) muscles_ = std::make_unique<MuscleRecorder>(model, dir_);
  const long outputs = model.integrator.kind == IntegratorKind::kExplicit
                           ? model.integrator.stepCount() / model.integrator.stepsPerOutput() + 1
                           : static_cast<long>(stopTimes(model).size()) + 1;
  const int frames = dir_.empty() ? 0 : scenario.output.vtk_frames;
  outputs_per_frame_ = frames > 0 ? std::max(1L, outputs / frames) : 0;
  for (const Phase& p : model.phases) phases_.push_back({p.name, p.end_s, -1, {}});
  p_W_control0_ = model.lower_body.X_WL0 * controlNode_L(model);
  left_W_ = leftDirection(model);
  warnings_ = built.warnings;
  motion_ = std::make_unique<MotionReport>(model, dir_);
}

void RunRecorder::recordInto(RecordedRun& rows) {
  rows_ = &rows;
  resultants_->keepRowsIn(rows.resultants);
  pose_->keepRowsIn(rows.pose);
  if (teeth_) {
    teeth_->keepRowsIn(rows.teeth);
    occlusion_->keepRowsIn(rows.occlusion);
    guidance_->keepRowsIn(rows.guidance);
  }
  if (muscles_) muscles_->keepRowsIn(rows);
}

void RunRecorder::observe(const Simulation& sim) {
  const std::vector<RegionResult> regions = reduceRegions(sim);
  writeResultants(sim, regions);
  if (teeth_)
    observeOcclusion(sim, regions);
  else
    findings_.observe(sim.time_s(), regions, contactVertical_N(sim));
  writePose(sim);
  if (steps_) steps_->flush();
  if (muscles_) muscles_->observe(sim);
  motion_->observe(sim);
  if (outputs_per_frame_ > 0 && (outputs_seen_ % outputs_per_frame_ == 0 || sim.done()))
    writeVtkFrame(sim);
  ++outputs_seen_;
  last_output_s_ = sim.time_s();

  const double t = sim.time_s();
  for (PhaseSnapshot& p : phases_)
    if (atOrBefore(t, p.end_s, sim.model().integrator.dt_s)) {
      p.t_s = t;
      p.regions = regions;
      p.control_displacement_W = sim.X_WL() * controlNode_L(sim.model()) - p_W_control0_;
    }

  // The critical step with the contacts active now; warn once if dt exceeds it.
  const StableStep stable = estimateStableStep(sim);
  min_critical_dt_s_ = std::min(min_critical_dt_s_, stable.critical_dt_s);
  max_active_nodes_ = std::max(max_active_nodes_, stable.springs);
  const double dt = sim.model().integrator.dt_s;
  const bool integrated = sim.model().motion.mode != MotionModel::Mode::kKinematic;
  if (integrated && !warned_unstable_ && dt > stable.critical_dt_s) {
    warned_unstable_ = true;
    warnings_.push_back("at t = " + formatNumber(t) + " s the time step " + formatNumber(dt) +
                        " s exceeds the critical step " + formatNumber(stable.critical_dt_s) +
                        " s of the active contacts");
  }
  if (progress_) progress_(t, sim.model().integrator.duration_s);
}

void RunRecorder::stepTaken(const Simulation&, const StepRecord& step) {
  steps_->add(step.t_s)
      .add(step.dt_s)
      .add(static_cast<long>(step.newton_iterations))
      .add(static_cast<long>(step.evaluations))
      .add(static_cast<long>(step.rejected))
      .add(step.residual_N)
      .add(step.error_m * kUmPerM)
      .add(step.stabilization_N);
  steps_->endRow();
  ++steps_taken_;
  newton_iterations_ += step.newton_iterations;
  evaluations_ += step.evaluations;
  rejected_ += step.rejected;
  max_residual_N_ = std::max(max_residual_N_, step.residual_N);
}

void RunRecorder::writeResultants(const Simulation& sim, const std::vector<RegionResult>& regions) {
  const double t = sim.time_s();
  const double T = sim.model().integrator.duration_s;
  for (const RegionResult& r : regions) {
    CsvWriter& w = *resultants_;
    const bool force = r.axis.kind == ResultantKind::kForce;
    w.add(t).add(t / T).add(r.region).add(std::string(kindName(r.axis.kind)));
    for (int k = 0; k < 3; ++k) w.add(r.axis.F[k]);
    for (int k = 0; k < 3; ++k) w.add(r.axis.M_O[k]);
    for (int k = 0; k < 3; ++k)
      w.add(force ? std::optional<double>(r.axis.r[k] * kMmPerM) : std::nullopt);
    for (int k = 0; k < 3; ++k)
      w.add(r.has_centroid ? std::optional<double>(r.centroid_W[k] * kMmPerM) : std::nullopt);
    for (int k = 0; k < 3; ++k)
      w.add(r.has_pierce ? std::optional<double>(r.pierce_W[k] * kMmPerM) : std::nullopt);
    for (int k = 0; k < 3; ++k) w.add(r.axis.M_c[k]);
    w.add(r.contact_nodes)
        .add(r.area_m2 * kMm2PerM2)
        .add(r.max_penetration_m * kMmPerM)
        .add(r.vertical_share_pct)
        .add(r.F_over_clench);
    w.endRow();
  }
  resultants_->flush();
}

namespace {

// The tooth's deflection on its PDL (intrusion, |tipping| and its components), empty if rigid.
void addToothDeflection(const Simulation& sim, int fdi, CsvWriter& w) {
  const std::vector<MobileToothModel>& teeth = sim.model().mobile_teeth;
  for (std::size_t i = 0; i < teeth.size(); ++i) {
    if (teeth[i].fdi != fdi) continue;
    const Vec3& q = sim.mobileTeeth().q(i);
    w.add(q.x() * 1e6).add(q.tail<2>().norm() * 1e3).add(q.y() * 1e3).add(q.z() * 1e3);
    return;
  }
  for (int k = 0; k < 4; ++k) w.add(std::optional<double>());
}

}  // namespace

void RunRecorder::writeTeeth(const Simulation& sim, const OcclusionReport& occlusion,
                             const std::vector<RegionResult>& regions) {
  const double t = sim.time_s();
  const std::vector<double> peak_Pa = regionPeakPressures_Pa(sim.model(), contactPressures(sim));
  for (const ToothForce& tooth : occlusion.teeth) {
    const RegionResult& r = *tooth.region;
    teeth_->add(t).add(static_cast<long>(tooth.fdi)).add(std::string(jawName(tooth.jaw)));
    for (int k = 0; k < 3; ++k) teeth_->add(r.axis.F[k]);
    teeth_->add(r.axis.F.norm()).add(tooth.share_pct).add(r.contact_nodes);
    teeth_->add(r.area_m2 * kMm2PerM2).add(peak_Pa[std::size_t(&r - regions.data())] * kMPaPerPa);
    if (!sim.model().mobile_teeth.empty()) addToothDeflection(sim, tooth.fdi, *teeth_);
    teeth_->endRow();
  }
  teeth_->flush();
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    const ArchBalance& a = occlusion.arch(jaw);
    occlusion_->add(t)
        .add(std::string(jawName(jaw)))
        .add(a.total_vertical_N)
        .add(a.left_pct)
        .add(a.right_pct)
        .add(a.anterior_pct)
        .add(a.posterior_pct);
    for (int k = 0; k < 3; ++k)
      occlusion_->add(a.has_centre ? std::optional<double>(a.centre_of_force_W[k] * kMmPerM)
                                   : std::nullopt);
    occlusion_->endRow();
  }
  occlusion_->flush();
}

// teeth.csv, occlusion.csv and guidance.csv rows, and the whole-run findings, at one output time.
void RunRecorder::observeOcclusion(const Simulation& sim,
                                   const std::vector<RegionResult>& regions) {
  const OcclusionReport occlusion = reduceOcclusion(sim.model(), regions);
  writeTeeth(sim, occlusion, regions);
  const Vec3 d_W = sim.X_WL() * controlNode_L(sim.model()) - p_W_control0_;
  const Guidance g = guidanceAt(occlusion, left_W_, d_W);
  writeGuidanceRow(*guidance_, sim.time_s(), sim.model().integrator.duration_s, g);
  findings_.observe(sim.time_s(), regions, contactVertical_N(sim), occlusion, g);
}

void RunRecorder::writePose(const Simulation& sim) {
  const Model& model = sim.model();
  const Iso3 X_WL = sim.X_WL();
  const Vec3 p = X_WL * controlNode_L(model);
  const Quat q(Mat3(X_WL.linear() * model.lower_body.X_WL0.linear().transpose()));
  const Eigen::AngleAxisd aa(q);
  const Vec3 rotvec_deg = degrees(Vec3(aa.axis() * aa.angle()));
  CsvWriter& w = *pose_;
  w.add(sim.time_s()).add(sim.time_s() / model.integrator.duration_s);
  for (int k = 0; k < 3; ++k) w.add(p[k] * kMmPerM);
  for (int k = 0; k < 3; ++k) w.add((p - p_W_control0_)[k] * kMmPerM);
  w.add(q.w()).add(q.x()).add(q.y()).add(q.z());
  for (int k = 0; k < 3; ++k) w.add(rotvec_deg[k]);
  for (const Vec3& f : sim.forces().spring_F_W)
    for (int k = 0; k < 3; ++k) w.add(f[k]);
  for (const Vec3& f : sim.forces().load_F_W)
    for (int k = 0; k < 3; ++k) w.add(f[k]);
  for (int k = 0; k < 3; ++k) w.add(sim.forces().contact_F_W[k]);
  if (model.musculature) {
    for (int k = 0; k < 3; ++k) w.add(sim.forces().contact_T_W[k]);
    for (int k = 0; k < 3; ++k) w.add(sim.forces().muscles.F_W[k]);
    for (int k = 0; k < 3; ++k) w.add(sim.forces().muscles.T_W[k]);
  }
  w.add(sim.kineticEnergy_J());
  w.endRow();
  pose_->flush();
}

void RunRecorder::writeVtkFrame(const Simulation& sim) {
  const Model& model = sim.model();
  const Iso3 X_WL = sim.X_WL();
  std::vector<VtkPiece> pieces(model.surfaces.size());
  const std::vector<SurfacePressure> pressures = contactPressures(sim);
  for (std::size_t s = 0; s < model.surfaces.size(); ++s) {
    const SurfaceModel& sm = model.surfaces[s];
    VtkPiece& piece = pieces[s];
    piece.mesh = &sm.surface.mesh();
    piece.X_W = sm.jaw == Jaw::kLower ? X_WL : Iso3::Identity();
    piece.jaw = sm.jaw == Jaw::kLower ? 1 : 0;
    for (double p : pressures[s].combined_Pa) piece.pressure_MPa.push_back(p * kMPaPerPa);
    for (double p : pressures[s].own_Pa) piece.own_pressure_MPa.push_back(p * kMPaPerPa);
    piece.force_N.assign(sm.surface.nodeCount(), Vec3::Zero());
    piece.point_label.resize(sm.surface.nodeCount());
    for (std::size_t i = 0; i < sm.surface.nodeCount(); ++i)
      piece.point_label[i] = labelOfAtom(sm.surface.nodeLabel(i));
    piece.cell_label.resize(sm.surface.mesh().triangleCount());
    for (std::size_t t = 0; t < sm.surface.mesh().triangleCount(); ++t)
      piece.cell_label[t] = labelOfAtom(sm.surface.triangleLabel(t));
  }
  for (std::size_t i = 0; i < model.pairs.size(); ++i)
    for (std::size_t k = 0; k < model.pairs[i].passes.size(); ++k) {
      const ContactPassModel& pass = model.pairs[i].passes[k];
      const ContactPassState& state = sim.passStates()[i][k];
      VtkPiece& piece = pieces[pass.slave_surface];
      for (std::size_t e = 0; e < state.results.size(); ++e) {
        const NodeContact& c = state.results[e];
        if (!c.active) continue;
        const int node = state.candidates.entries[e].node;
        piece.force_N[node] = c.f_W;
      }
    }
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.vtp", frames_.size());
  writeVtp((fs::path(dir_) / "contacts" / name).string(), pieces, kMillimetre,
           {sim.time_s(), model.labels});
  frames_.push_back({sim.time_s(), name});
  writePvd((fs::path(dir_) / "contacts" / "contacts.pvd").string(), frames_);
  if (model.musculature && !sim.muscleOutputs().empty()) {
    std::vector<MuscleLine> lines;
    for (std::size_t i = 0; i < model.musculature->muscles.size(); ++i)
      lines.push_back({model.musculature->muscles[i].path.pointsW(X_WL),
                       sim.muscleOutputs()[i].tension.force_N, sim.activations()[i]});
    std::snprintf(name, sizeof name, "muscles_%05zu.vtp", muscle_frames_.size());
    writeMuscleLines((fs::path(dir_) / "contacts" / name).string(), lines);
    muscle_frames_.push_back({sim.time_s(), name});
    writePvd((fs::path(dir_) / "contacts" / "muscles.pvd").string(), muscle_frames_);
  }
}

// A phase the run did not reach (it stopped or failed first) says so and, unless the run
// completed, carries no results: its latest snapshot is not the phase's end.
nlohmann::json RunRecorder::phaseJson(std::size_t k, bool completed) const {
  const PhaseSnapshot& p = phases_[k];
  const Model& model = built_.model;
  const double slack = 0.5 * model.integrator.dt_s;  // output times are whole multiples of dt
  const bool reached = p.reached() && p.end_s <= last_output_s_ + slack;
  nlohmann::json pj = {{"name", p.name},
                       {"end_s", p.end_s},
                       {"end_t_dimless", p.end_s / model.integrator.duration_s},
                       {"snapshot_s", p.t_s},
                       {"reached", reached}};
  if (!reached && !completed) return pj;
  for (const RegionResult& r : p.regions) pj["regions"][r.region] = regionJson(r);
  if (teeth_ && !p.regions.empty()) addOcclusionJson(model, p, left_W_, pj);
  pj["maxima"] = maximaJson(findings_.phases()[k], model.integrator.duration_s);
  return pj;
}

void RunRecorder::writeSummary(const Simulation& sim, const RunStats& stats,
                               const std::string& failure) {
  const Model& model = sim.model();
  nlohmann::json j;
  j["scenario"] = toJson(scenario_);
  j["model"] = modelJson(model);
  if (teeth_)
    if (nlohmann::json teeth = toothCentroidsJson(model); !teeth.is_null())
      j["model"]["teeth"] = teeth;
  j["clench"] = clenchJson(model);
  j["initial_penetration"] = penetrationJson(built_);
  j["time_step"] = {{"dt_s", model.integrator.dt_s},
                    {"initial_critical_dt_s", built_.initial_stable_step.critical_dt_s},
                    {"min_running_critical_dt_s", std::isfinite(min_critical_dt_s_)
                                                      ? nlohmann::json(min_critical_dt_s_)
                                                      : nlohmann::json(nullptr)},
                    {"max_active_springs", max_active_nodes_},
                    {"steps", stats.steps},
                    {"output_interval_s", model.integrator.output_interval_s},
                    {"integrator", kIntegratorNames[static_cast<int>(model.integrator.kind)]}};
  if (steps_)
    j["time_step"]["solver"] = {{"steps", steps_taken_},
                                {"newton_iterations", newton_iterations_},
                                {"evaluations", evaluations_},
                                {"rejected", rejected_},
                                {"max_residual_N", max_residual_N_}};
  j["run"] = {{"wall_s", stats.wall_s},
              {"simulated_s", sim.time_s()},
              {"sim_per_wall", stats.wall_s > 0 ? sim.time_s() / stats.wall_s : 0.0},
              {"last_output_s",
               last_output_s_ >= 0 ? nlohmann::json(last_output_s_) : nlohmann::json(nullptr)},
              {"threads", stats.threads},
              {"candidate_rebuilds", sim.candidateRebuilds()}};
  if (teeth_) {
    j["occlusion"]["first_contact"] = firstContactJson(findings_.firstContact());
    j["occlusion"]["guidance_changes"] =
        guidanceChangesJson(findings_.guidanceChanges(), model.integrator.duration_s);
  }
  if (model.motion.active()) j["motion"] = motion_->json(model, left_W_);
  if (!model.mobile_teeth.empty()) {
    nlohmann::json teeth = nlohmann::json::object();
    for (std::size_t i = 0; i < model.mobile_teeth.size(); ++i) {
      const Vec3& q = sim.mobileTeeth().q(i);
      teeth[model.mobile_teeth[i].region] = {{"intrusion_um", q.x() * 1e6},
                                             {"tipping_mrad", q.tail<2>().norm() * 1e3}};
    }
    j["mobile_teeth"] = {{"at_end", teeth},
                         {"unconverged_solves", sim.mobileTeeth().unconvergedSolves()}};
  }
  j["warnings"] = warnings_;
  if (!model.mobile_teeth.empty() && sim.mobileTeeth().unconvergedSolves() > 0)
    j["warnings"].push_back(std::to_string(sim.mobileTeeth().unconvergedSolves()) +
                            " mobile-tooth solves ended at the iteration limit, their deflection "
                            "kept (mobile_teeth.unconverged_solves)");
  const std::string status = !failure.empty()            ? "failed"
                             : !stats.stopped_by.empty() ? "stopped"
                             : sim.done()                ? "completed"
                                                         : "running";
  j["status"] = status;
  j["completed"] = status == "completed";
  if (!failure.empty()) j["failure"] = failure;
  if (!stats.stopped_by.empty()) j["stopped_by"] = stats.stopped_by;
  for (std::size_t k = 0; k < phases_.size(); ++k)
    j["phases"].push_back(phaseJson(k, status == "completed"));
  if (muscles_) muscles_->summarise(j, j["phases"]);
  const std::string text = j.dump(2) + '\n';
  if (rows_) rows_->summary_json = text;
  if (dir_.empty()) return;
  writeFileAtomically((fs::path(dir_) / "summary.json").string(), text);
}

RunStats runToEnd(Simulation& sim, RunRecorder& recorder, const StopCheck& stop) {
  const auto start = std::chrono::steady_clock::now();
  std::string stopped_by;
  auto stats = [&] {
    return RunStats{std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                    sim.stepIndex(), omp_get_max_threads(), stopped_by};
  };
  // From the first step on the folder says a run is under way, until the end says how it ended.
  recorder.writeSummary(sim, stats());
  try {
    while (!sim.done()) {
      if (stop) stopped_by = stop();
      if (!stopped_by.empty()) break;
      sim.step();
    }
    if (stopped_by.empty()) sim.finish();
  } catch (const InstabilityError& e) {
    // Surfaces that overlapped at the start are the likelier cause than the time step.
    const PenetrationReport& overlap = recorder.built().penetration_at_start;
    if (overlap.deepest_m <= recorder.scenario().initial_penetration.tolerance_m) {
      recorder.writeSummary(sim, stats(), e.what());
      throw;
    }
    const std::string why = std::string(e.what()) + "; or by the overlap at the start (" +
                            describe(overlap) +
                            "): initial_penetration: {action: open | separate} clears it";
    recorder.writeSummary(sim, stats(), why);
    throw InstabilityError(why);
  } catch (const std::exception& e) {
    recorder.writeSummary(sim, stats(), e.what());
    throw;
  }
  const RunStats done = stats();
  recorder.writeSummary(sim, done);
  return done;
}

}  // namespace quern::io
