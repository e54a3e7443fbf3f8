// A small run for the run-folder tests: a block pressed onto a plate (region "R", reported also
// as the union "all") for 10 ms,
// two phases (ends at 5 ms and 10 ms), an output every ms and a VTK frame at each, recorded into
// a folder through the RunRecorder as `quern run` does, optionally stopped before a given step.
#pragma once

#include <memory>
#include <string>

#include "engine/geometry/primitives.h"
#include "engine/io/run_recorder.h"
#include "tests/support/scene.h"

namespace quern::testing {

struct BoxRun {
  std::shared_ptr<io::BuiltModel> built;
  std::shared_ptr<io::Scenario> scenario;
  io::RunStats stats;
};

inline io::Scenario boxRunScenario() {
  io::Scenario s;
  s.name = "box_run";
  s.mass.density_kg_per_m3 = 7800.0;
  s.nodes.push_back({"C", "", Vec3(0, 2e-3, 0)});
  io::LoadSettings load;
  load.node = "C";
  load.force[1] = constantLaw(-20.0);
  s.loads.push_back(load);
  s.time.dt_s = 1e-5;
  s.time.duration_s = 0.01;
  s.time.output_interval_s = 1e-3;
  s.time.mass_damping_per_s = 2000;
  s.phases = {{"press", {0.005, false}, {}}, {"hold", {0.01, false}, {}}};
  s.output.vtk_frames = 10;
  s.report_regions.push_back({"all", {"R"}, {}});  // a second reported region, a union
  return s;
}

// Runs into `dir`; `stop_at_step` >= 0 stops it before that step, as a signal would ("SIGINT").
// `on_stop_check` (if given) is called at every check, before the decision, e.g. to look at the
// folder while the run is under way.
inline BoxRun runBox(const std::string& dir, long stop_at_step = -1,
                     const std::function<void(const Simulation&)>& on_stop_check = {}) {
  PartSet parts;
  parts.parts.push_back(
      makePart("plate", Jaw::kUpper, "R",
               makeBox(Vec3(-0.02, -0.01, -0.02), Vec3(0.02, 0, 0.02), {4, 1, 4})));
  parts.parts.push_back(
      makePart("block", Jaw::kLower, "R",
               makeBox(Vec3(-0.005, 0, -0.005), Vec3(0.005, 0.004, 0.005), {4, 2, 4})));
  BoxRun run;
  run.scenario = std::make_shared<io::Scenario>(boxRunScenario());
  run.built = std::make_shared<io::BuiltModel>(buildScene(parts, *run.scenario));
  io::RunRecorder recorder(*run.built, *run.scenario, dir);
  Simulation sim(run.built->model, &recorder);
  run.stats = io::runToEnd(sim, recorder, [&]() -> std::string {
    if (on_stop_check) on_stop_check(sim);
    return stop_at_step >= 0 && sim.stepIndex() >= stop_at_step ? "SIGINT" : "";
  });
  return run;
}

}  // namespace quern::testing
