#include <fnmatch.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "engine/analysis/functional_surface.h"
#include "engine/core/error.h"
#include "engine/core/units.h"
#include "engine/dynamics/musculature.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/io/model_builder.h"
#include "engine/io/scenario_json.h"
#include "tools/quern/commands.h"
#include "tools/quern/motion_text.h"
#include "tools/quern/penetration_text.h"

namespace quern::cli {

using namespace units;

namespace {

// The muscles on the jaw (name, side, role, law, force at full activation) and what was done with
// each that could not be attached as written.
void printMuscles(const io::BuiltModel& built) {
  const Model& model = built.model;
  if (!model.musculature && built.muscle_notes.empty()) return;
  const std::size_t n = model.musculature ? model.musculature->muscles.size() : 0;
  std::printf("\nMuscles on the jaw: %zu\n", n);
  for (std::size_t i = 0; i < n; ++i) {
    const Muscle& m = model.musculature->muscles[i];
    const double l0 =
        m.path.evaluate(model.lower_body.X_WL0, Vec3::Zero(), Vec3::Zero(), false).length_m;
    std::printf("  %-6s %-7s %-6s %-5s length %.1f mm, %.1f N at full activation\n",
                m.tag.name.c_str(), bodySideName(m.tag.side), muscleRoleName(m.tag.role),
                muscleLawName(m.law.kind), l0 * kMmPerM,
                muscleTension(m.law, 1.0, l0, 0.0).force_N);
  }
  for (const std::string& note : built.muscle_notes) std::printf("  note: %s\n", note.c_str());
}

// Nodes within this gap of the antagonist (past the offsets) form the functional surface.
constexpr double kFunctionalBand_m = 2e-3;

void printSphere(const char* label, const SphereFit& f) {
  if (!f.valid) {
    std::printf("  %-26s (too few nodes)\n", label);
    return;
  }
  std::printf(
      "  %-26s centre (%8.2f, %8.2f, %8.2f) mm  radius %8.2f mm  rms %.3f mm  (%zu nodes)\n", label,
      f.centre.x() * kMmPerM, f.centre.y() * kMmPerM, f.centre.z() * kMmPerM, f.radius_m * kMmPerM,
      f.rms_residual_m * kMmPerM, f.points);
}

// The effective settings a derived scenario changes against its base (edits are listed apart).
void printChangedKeys(const nlohmann::json& base, const nlohmann::json& derived,
                      const std::string& base_file) {
  const nlohmann::json from = base.flatten(), to = derived.flatten();
  auto shown = [](const std::string& key) {
    return key.rfind("/edits", 0) != 0 && key != "/name" && key != "/file" &&
           key.rfind("/bases", 0) != 0;
  };
  std::vector<std::string> lines;
  for (const auto& [key, value] : to.items())
    if (shown(key) && (!from.contains(key) || from[key] != value))
      lines.push_back(key + ": " + (from.contains(key) ? from[key].dump() : "(not set)") + " -> " +
                      value.dump());
  for (const auto& [key, value] : from.items())
    if (shown(key) && !to.contains(key))
      lines.push_back(key + ": " + value.dump() + " -> (removed)");
  if (lines.empty()) return;
  std::printf("  settings changed against %s:\n", base_file.c_str());
  for (const std::string& l : lines) std::printf("    %s\n", l.c_str());
}

// The integrator, its step bounds and, for explicit stepping, the critical step.
void printIntegrator(const io::BuiltModel& built) {
  const IntegratorSettings& in = built.model.integrator;
  std::printf("\nIntegrator: %s\n", kIntegratorNames[static_cast<int>(in.kind)]);
  switch (in.kind) {
    case IntegratorKind::kExplicit:
      std::printf(
          "  critical step (all nodes within the %.3f mm skin active) %.3g s; used %.3g s; %ld "
          "steps\n",
          in.skin_m * kMmPerM, built.initial_stable_step.critical_dt_s, in.dt_s, in.stepCount());
      break;
    case IntegratorKind::kImplicit:
      std::printf(
          "  TR-BDF2, steps between %.3g and %.3g s (first %.3g s), local error %.3g um at the "
          "farthest point\n",
          in.implicit.dt_min_s, in.implicit.dt_max_s, in.implicit.dt_initial_s,
          in.implicit.tolerance_m * kUmPerM);
      break;
    case IntegratorKind::kQuasiStatic:
      std::printf("  %d load steps per phase; clench %s\n", in.quasi_static.load_steps,
                  in.quasi_static.ramp_clench ? "ramped over the first phase" : "applied at once");
      break;
  }
  if (in.kind != IntegratorKind::kExplicit)
    std::printf(
        "  Newton: residual within %.3g N or %.3g of the force scale (stalled: %.3g), at most %d "
        "iterations of at most %.3g mm\n",
        in.newton.force_tolerance_N, in.newton.relative_tolerance, in.newton.stall_tolerance,
        in.newton.max_iterations, in.newton.max_step_m * kMmPerM);
}

// The scenario, what it derives from and what it changes.
void printScenario(const io::Scenario& scenario) {
  std::printf("Scenario %s (%s)\n", scenario.name.c_str(), scenario.file.c_str());
  for (const std::string& b : scenario.bases) std::printf("  derived from %s\n", b.c_str());
  const nlohmann::json effective = io::toJson(scenario);
  if (!scenario.bases.empty())
    printChangedKeys(io::toJson(io::loadScenario(scenario.bases[0])), effective, scenario.bases[0]);
  if (effective.contains("edits")) {
    std::printf("  changes, in order:\n");
    for (const nlohmann::json& e : effective["edits"]) std::printf("    %s\n", e.dump().c_str());
  }
}

void printParts(const io::BuiltModel& built) {
  std::printf("\nParts\n  %-14s %-6s %-8s %9s %10s %8s %12s\n", "name", "jaw", "region", "nodes",
              "triangles", "closed", "volume_mm3");
  std::size_t nodes = 0, triangles = 0;
  for (const Part& p : built.parts.parts) {
    const MeshDiagnosis d = diagnose(p.mesh_W);
    std::printf("  %-14s %-6s %-8s %9zu %10zu %8s %12.1f\n", p.name.c_str(), jawName(p.jaw),
                p.region.c_str(), p.mesh_W.vertexCount(), p.mesh_W.triangleCount(),
                d.closedSolid() ? "yes" : "no", d.signed_volume_m3 * kMm3PerM3);
    nodes += p.mesh_W.vertexCount();
    triangles += p.mesh_W.triangleCount();
  }
  std::printf("  total: %zu nodes, %zu triangles\n", nodes, triangles);
}

void printPairs(const Model& model) {
  std::printf("\nContact pairs\n");
  for (const ContactPairModel& pair : model.pairs) {
    const ContactSurface& up = model.surfaces[pair.upper_surface].surface;
    const ContactSurface& lo = model.surfaces[pair.lower_surface].surface;
    std::printf(
        "  %-6s upper %7zu nodes (offset %.2f mm)  lower %7zu nodes (offset %.2f mm)  %s  k %.0f "
        "N/m  mu %.3f\n",
        pair.name.c_str(), up.nodeCount(), up.maxOffset() * kMmPerM, lo.nodeCount(),
        lo.maxOffset() * kMmPerM, pair.passes.size() == 2 ? "two-way" : "one-way",
        pair.law.penalty.stiffness_N_per_m, pair.law.friction.mu);
  }
}

// The lower jaw's mass properties, its auxiliary nodes and the clench springs on them.
void printLowerJaw(const Model& model) {
  const Vec3 p_com_mm = model.lower_body.X_WL0.translation() * kMmPerM;
  const Vec3 inertia_kg_mm2 = model.lower_body.principal_inertia_kg_m2 * kMm2PerM2;
  std::printf(
      "\nLower jaw\n  mass %.4f kg  centre of mass (%.2f, %.2f, %.2f) mm  principal inertia (%.2f, "
      "%.2f, %.2f) kg mm^2\n",
      model.lower_body.mass_kg, p_com_mm.x(), p_com_mm.y(), p_com_mm.z(), inertia_kg_mm2.x(),
      inertia_kg_mm2.y(), inertia_kg_mm2.z());
  std::printf("\nAuxiliary nodes (world, at the start)\n");
  for (const NamedNode& n : model.nodes) {
    const Vec3 p = model.lower_body.X_WL0 * n.p_LN * kMmPerM;
    std::printf("  %-6s (%8.2f, %8.2f, %8.2f) mm\n", n.name.c_str(), p.x(), p.y(), p.z());
  }
  std::printf("\nClench springs\n");
  for (const ClenchSpring& s : model.springs)
    std::printf("  %-6s k %.0f N/m  pre-strain %.2f mm  force %.1f N\n", s.name.c_str(),
                s.stiffness_N_per_m, s.prestrain_m * kMmPerM, s.initialForce_N());
  std::printf("  total clench force %.1f N\n", model.initialClenchForce_N());
}

void printRegions(const Model& model) {
  std::printf("\nReported regions\n ");
  for (const RegionModel& r : model.regions) std::printf(" %s", r.name.c_str());
  std::printf("\n");
}

// Spheres through each pair's functional surfaces, then the named ones of the model's regions.
void printSphereFits(const Model& model) {
  std::printf(
      "\nSphere fits through the functional surfaces (nodes within %.1f mm of the antagonist)\n",
      kFunctionalBand_m * kMmPerM);
  for (const ContactPairModel& pair : model.pairs)
    for (Jaw jaw : {Jaw::kLower, Jaw::kUpper}) {
      const std::string label = pair.name + " " + jawName(jaw);
      printSphere(label.c_str(),
                  fitFunctionalSphere(model, jaw, {"*"}, kFunctionalBand_m, pair.name));
    }
  struct NamedFit {
    const char* label;
    Jaw jaw;
    std::vector<std::string> regions;  // each pattern must match a region of the model
  };
  const NamedFit named_fits[] = {
      {"occlusal (LDA+RDA lower)", Jaw::kLower, {"LDA", "RDA"}},
      {"occlusal (lower teeth)", Jaw::kLower, {"T3?", "T4?"}},
      {"occlusal (upper teeth)", Jaw::kUpper, {"T1?", "T2?"}},
      {"articular (LJ+RJ lower)", Jaw::kLower, {"LJ", "RJ"}},
      // Monson's sphere (1920): the lower occlusal surfaces and the condyles on one sphere above.
      {"Monson (lower teeth+LJ+RJ)", Jaw::kLower, {"T3?", "T4?", "LJ", "RJ"}},
  };
  auto present = [&](const std::string& pattern) {
    return std::any_of(model.labels.begin(), model.labels.end(), [&](const std::string& l) {
      return fnmatch(pattern.c_str(), l.c_str(), 0) == 0;
    });
  };
  for (const NamedFit& f : named_fits)
    if (std::all_of(f.regions.begin(), f.regions.end(), present))
      printSphere(f.label, fitFunctionalSphere(model, f.jaw, f.regions, kFunctionalBand_m));
}

// A folder is not a scenario: say which kind it is and where its scenario is.
void rejectFolder(const std::string& path) {
  if (!std::filesystem::is_directory(path)) return;
  throw InputError(path, "", -1,
                   std::filesystem::exists(std::filesystem::path(path) / "summary.json")
                       ? "a run folder: quern info wants a scenario file (.yaml); the run's "
                         "resolved scenario is summary.json's \"scenario\""
                       : "a folder: quern info wants a scenario file (.yaml)");
}

}  // namespace

// The stages in the order a reader checks a model: what was asked for, what was built from it,
// how it will be integrated, what touches at the start, what the surfaces look like.
int infoCommand(const InfoOptions& options) {
  const std::string& path = options.scenario;
  rejectFolder(path);
  const io::Scenario scenario = io::loadScenario(path);
  if (options.json) {
    std::printf("%s\n", io::toJson(scenario).dump(2).c_str());
    return 0;
  }
  const io::BuiltModel built = io::buildModel(scenario);
  printScenario(scenario);
  printParts(built);
  printPairs(built.model);
  printLowerJaw(built.model);
  printIntegrator(built);
  printRegions(built.model);
  std::printf("\n");
  printInitialPenetration(built, scenario.initial_penetration.tolerance_m, true);
  printMotion(built.model);
  printSphereFits(built.model);
  printMuscles(built);
  std::printf("\nThe effective scenario (every default resolved): quern info --json %s\n",
              path.c_str());
  for (const std::string& w : built.warnings) std::printf("\nwarning: %s\n", w.c_str());
  return 0;
}

}  // namespace quern::cli
