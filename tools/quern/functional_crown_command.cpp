// quern rehab on a functional-crown study (engine/io/functional_crown_study.h): carve the crown
// by the envelope its antagonists sweep along the case's motion (analysis/functional_carving.h),
// write the carved mesh, the material removed per vertex and the scenarios of the carved case,
// then check it along the motion (a kinematic run: its interference.csv) and in a clench (its
// tooth shares against the contralateral tooth's).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/analysis/functional_carving.h"
#include "engine/analysis/occlusion_report.h"
#include "engine/core/error.h"
#include "engine/core/units.h"
#include "engine/geometry/tooth_numbering.h"
#include "engine/io/atomic_file.h"
#include "engine/io/csv_table.h"
#include "engine/io/functional_crown_study.h"
#include "engine/io/mesh_io.h"
#include "engine/io/model_builder.h"
#include "engine/io/run_recorder.h"
#include "tools/quern/commands.h"
#include "tools/quern/interrupt.h"

namespace quern::cli {

namespace fs = std::filesystem;
using units::kMmPerM;

namespace {

struct Carving {
  CarvingResult result;
  TriMesh crown_S;
  std::size_t samples = 0;
  double wall_s = 0;
  Vec3 axis_S = Vec3::UnitZ();  // the occlusal direction it sank along
};

// The crown and its antagonists in the parts' frame S (the scan's), and the motion's poses of S
// at every output time: X_WS(t) = X_WL(t) X_WL_scan^-1, the jaw's start pose before any opening.
Carving carve(const io::FunctionalCrownStudy& study) {
  const io::BuiltModel built = io::buildModel(io::loadScenario(study.case_file));
  const Model& model = built.model;
  if (!model.motion.active())
    throw InputError(study.file, "case", -1, "the case has no motion to carve along");
  TriMesh antagonist;
  const Part* crown = nullptr;
  for (const Part& p : built.parts.parts) {
    if (p.jaw == Jaw::kUpper && toothNumber(p.region)) append(antagonist, p.mesh_W);
    if (p.jaw == Jaw::kLower && p.region == study.tooth) crown = &p;
  }
  if (!crown)
    throw InputError(study.file, "carve.tooth", -1, "the case has no lower " + study.tooth);
  Iso3 X_WL_scan = model.lower_body.X_WL0;
  X_WL_scan.translation() += built.opened_m * model.vertical_W;
  std::vector<Iso3> X_WS;
  const double dt = model.integrator.output_interval_s, end = model.integrator.duration_s;
  for (long k = 0; static_cast<double>(k) * dt <= end + 1e-12; ++k)
    X_WS.push_back(model.motion.pose(static_cast<double>(k) * dt) * X_WL_scan.inverse());
  CarvingSettings cs;
  cs.axis_S = model.vertical_W;  // a lower crown's occlusal direction: the clench axis
  cs.clearance_m = study.clearance_m;
  cs.min_height_m = study.min_height_m;
  const ContactSurface antagonist_W(std::move(antagonist), {});
  const auto start = std::chrono::steady_clock::now();
  CarvingResult r = carveAlongMotion(crown->mesh_W, antagonist_W, X_WS, cs);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {std::move(r), crown->mesh_W, X_WS.size(), wall_s, cs.axis_S};
}

// Legacy ASCII VTK: the carved crown (mm) with removed_mm per vertex (ParaView, VisIt).
void writeRemovedVtk(const std::string& path, const CarvingResult& r) {
  std::ostringstream o;
  o.precision(9);
  o << "# vtk DataFile Version 3.0\nquern carved crown: material removed per vertex\nASCII\n"
    << "DATASET POLYDATA\nPOINTS " << r.carved_S.vertexCount() << " double\n";
  for (const Vec3& v : r.carved_S.vertices)
    o << v.x() * kMmPerM << ' ' << v.y() * kMmPerM << ' ' << v.z() * kMmPerM << '\n';
  o << "POLYGONS " << r.carved_S.triangleCount() << ' ' << 4 * r.carved_S.triangleCount() << '\n';
  for (const Tri& t : r.carved_S.triangles) o << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  o << "POINT_DATA " << r.carved_S.vertexCount() << "\nSCALARS removed_mm double 1\n"
    << "LOOKUP_TABLE default\n";
  for (double d : r.removed_m) o << d * kMmPerM << '\n';
  io::writeFileAtomically(path, o.str());
}

// A derived scenario of `base` with the crown replaced by the carved mesh.
std::string writeCarvedScenario(const fs::path& out, const std::string& stem,
                                const std::string& base, const std::string& tooth,
                                const fs::path& mesh) {
  const fs::path file = out / (stem + ".yaml");
  std::ostringstream o;
  o << "# Written by quern rehab (functional crown): " << base << " with its crown on " << tooth
    << "\n# replaced by the crown carved along the motion.\nbase: " << fs::absolute(base).string()
    << "\nname: " << stem << "\nedits:\n  - remove: {jaw: lower, region: " << tooth
    << "}\n  - add_part: {name: " << tooth << "_carved, jaw: lower, region: " << tooth
    << ", mesh: " << fs::absolute(mesh).string() << ", unit: mm}\n";
  io::writeFileAtomically(file.string(), o.str());
  return file.string();
}

struct Interrupted {};

// Runs a scenario into dir; its phases' snapshots.
std::vector<io::PhaseSnapshot> runCase(const std::string& scenario_file, const std::string& dir,
                                       io::BuiltModel& built) {
  const io::Scenario scenario = io::loadScenario(scenario_file);
  built = io::buildModel(scenario);
  io::RunRecorder recorder(built, scenario, dir);
  Simulation sim(built.model, &recorder);
  if (!io::runToEnd(sim, recorder, interruptName).stopped_by.empty()) throw Interrupted{};
  return recorder.phases();
}

// The deepest interference of the tooth over every output time of a kinematic run, and when
// (its interference.csv: one row per interfering tooth and time).
std::pair<double, double> deepestInterference(const std::string& run_dir, int fdi) {
  const io::CsvTable t = io::readCsvTable((fs::path(run_dir) / "interference.csv").string());
  const std::size_t tooth = t.column("tooth_fdi"), depth = t.column("depth_mm"),
                    time = t.column("time_s");
  double deepest = 0, at = -1;
  for (const io::CsvTable::Row& r : t.rows)
    if (t.integer(r, tooth) == fdi && t.number(r, depth) > deepest)
      deepest = t.number(r, depth), at = t.number(r, time);
  return {deepest, at};
}

// The tooth's and its contralateral's shares of the bite at the end of the last phase.
std::pair<double, double> clenchShares(const std::string& scenario_file, const std::string& dir,
                                       int fdi) {
  io::BuiltModel built;
  const std::vector<io::PhaseSnapshot> phases = runCase(scenario_file, dir, built);
  double own = 0, contra = 0;
  const io::PhaseSnapshot& p = phases.back();
  for (const ToothForce& t : reduceOcclusion(built.model, p.regions).teeth) {
    if (t.fdi == fdi) own = t.share_pct;
    if (t.fdi == contralateralTooth(fdi)) contra = t.share_pct;
  }
  return {own, contra};
}

}  // namespace

// The time of the deepest interference, null when there is none.
nlohmann::json atOrNull(double t_s) {
  return t_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(t_s);
}

// The carving's summary: volume, where the most was removed, the mesh's validity.
nlohmann::json carvingJson(const Carving& c) {
  const CarvingResult& r = c.result;
  nlohmann::json j = {{"samples", c.samples},
                      {"wall_s", c.wall_s},
                      {"occlusal_axis", {c.axis_S.x(), c.axis_S.y(), c.axis_S.z()}},
                      {"passes", r.passes},
                      {"volume_removed_mm3", r.volume_removed_m3 * units::kMm3PerM3},
                      {"max_removed_mm", r.max_removed_m * kMmPerM},
                      {"carved_vertices", r.carved_vertices},
                      {"vertices", r.carved_S.vertexCount()},
                      {"clamped_vertices", r.clamped_vertices},
                      {"shortfall_mm", r.shortfall_m * kMmPerM},
                      {"closed_solid", r.closed_solid},
                      {"flipped_triangles", r.flipped_triangles}};
  const std::vector<double> area_m2 = vertexAreas(c.crown_S);
  double removed_area_m2 = 0;
  for (std::size_t i = 0; i < area_m2.size(); ++i)
    if (r.removed_m[i] > 0) removed_area_m2 += area_m2[i];
  j["removed_area_mm2"] = removed_area_m2 * units::kMm2PerM2;
  if (r.max_vertex >= 0) {
    const Vec3& p = c.crown_S.vertices[static_cast<std::size_t>(r.max_vertex)];
    j["max_removed_at_mm"] = {p.x() * kMmPerM, p.y() * kMmPerM, p.z() * kMmPerM};
  }
  return j;
}

int functionalCrownCommand(const std::string& study_file, const fs::path& out) {
  const io::FunctionalCrownStudy study = io::loadFunctionalCrownStudy(study_file);
  fs::create_directories(out);
  const int fdi = *toothNumber(study.tooth);
  std::printf("Carving %s along the motion of %s\n", study.tooth.c_str(), study.case_file.c_str());
  const Carving c = carve(study);
  const CarvingResult& r = c.result;
  if (!r.closed_solid || r.flipped_triangles > 0)
    throw std::runtime_error("the carved crown is not a valid solid (" +
                             std::to_string(r.flipped_triangles) + " flipped triangles)");
  const fs::path mesh = out / ("carved_" + study.tooth + ".stl");
  io::saveMesh(mesh.string(), r.carved_S, units::kMillimetre);
  writeRemovedVtk((out / ("carved_" + study.tooth + ".vtk")).string(), r);
  std::printf(
      "  %zu poses, %d passes: %.3f mm^3 removed, at most %.3f mm, from %d of %zu vertices\n",
      c.samples, r.passes, r.volume_removed_m3 * units::kMm3PerM3, r.max_removed_m * kMmPerM,
      r.carved_vertices, r.carved_S.vertexCount());
  const std::string curve =
      writeCarvedScenario(out, "carved_motion", study.case_file, study.tooth, mesh);
  const std::string clench =
      writeCarvedScenario(out, "carved_clench", study.clench_file, study.tooth, mesh);
  io::BuiltModel built;
  std::printf("Along the motion: the generic and the carved crown\n");
  runCase(study.case_file, (out / "generic_motion").string(), built);
  runCase(curve, (out / "carved_motion").string(), built);
  const auto generic_depth = deepestInterference((out / "generic_motion").string(), fdi);
  const auto carved_depth = deepestInterference((out / "carved_motion").string(), fdi);
  std::printf("In the clench: the generic and the carved crown\n");
  const auto generic_share =
      clenchShares(study.clench_file, (out / "generic_clench").string(), fdi);
  const auto carved_share = clenchShares(clench, (out / "carved_clench").string(), fdi);
  const double tol_mm = study.tolerance_m * kMmPerM;
  const bool motion_ok = carved_depth.first <= tol_mm;
  const double kept_pct =
      carved_share.second > 0 ? 100 * carved_share.first / carved_share.second : 0;
  const bool clench_ok = kept_pct >= study.min_contralateral_share_pct;
  nlohmann::json j;
  j["study"] = study.file;
  j["tooth"] = study.tooth;
  j["clearance_mm"] = study.clearance_m * kMmPerM;
  j["carving"] = carvingJson(c);
  j["motion"] = {{"tolerance_mm", tol_mm},
                 {"generic_max_depth_mm", generic_depth.first},
                 {"generic_at_s", atOrNull(generic_depth.second)},
                 {"carved_max_depth_mm", carved_depth.first},
                 {"carved_at_s", atOrNull(carved_depth.second)},
                 {"passed", motion_ok}};
  const std::string contra = "T" + std::to_string(contralateralTooth(fdi));
  j["clench"] = {{"generic_share_pct", generic_share.first},
                 {"generic_" + contra + "_share_pct", generic_share.second},
                 {"carved_share_pct", carved_share.first},
                 {"carved_" + contra + "_share_pct", carved_share.second},
                 {"carved_of_contralateral_pct", kept_pct},
                 {"min_contralateral_share_pct", study.min_contralateral_share_pct},
                 {"passed", clench_ok}};
  j["compare"] = "quern compare " + study.clench_file + " " + clench;
  io::writeFileAtomically((out / "functional_crown.json").string(), j.dump(2) + "\n");
  auto depthText = [](std::pair<double, double> d) {
    char text[64];
    if (d.second < 0) return std::string("none");
    std::snprintf(text, sizeof text, "%.4f mm at t = %.3f s", d.first, d.second);
    return std::string(text);
  };
  std::printf(
      "Deepest interference of %s along the motion: generic %s, carved %s (tolerance %.4f "
      "mm): %s\n",
      study.tooth.c_str(), depthText(generic_depth).c_str(), depthText(carved_depth).c_str(),
      tol_mm, motion_ok ? "passed" : "FAILED");
  std::printf(
      "Clench share of %s: generic %.2f %%, carved %.2f %% against %s's %.2f %% (%.0f %% of "
      "it; at least %.0f %%): %s\n",
      study.tooth.c_str(), generic_share.first, carved_share.first, contra.c_str(),
      carved_share.second, kept_pct, study.min_contralateral_share_pct,
      clench_ok ? "passed" : "FAILED");
  std::printf("Compare: %s\nSummary in %s\n", j["compare"].get<std::string>().c_str(),
              (out / "functional_crown.json").string().c_str());
  return motion_ok && clench_ok ? 0 : 1;
}

}  // namespace quern::cli
