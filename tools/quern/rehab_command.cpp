// quern rehab: find the values of a restoration's free parameters (the vertical offset and tilt of
// a restored arch, the occlusal heights of crowns) that best restore a target load distribution,
// with a derivative-free optimiser from NLopt. Every evaluation is a full case run.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>

#include "engine/analysis/occlusion_report.h"
#include "engine/core/error.h"
#include "engine/io/csv_writer.h"
#include "engine/io/model_builder.h"
#include "engine/io/run_recorder.h"
#include "engine/io/study.h"
#include "tools/quern/commands.h"

namespace quern::cli {

namespace fs = std::filesystem;

namespace {

// (phase, region) -> vertical share; or (phase, tooth) -> share of its jaw's teeth.
using Shares = std::map<std::pair<std::string, std::string>, double>;

Shares sharesOf(const std::vector<io::PhaseSnapshot>& phases, const Model& model, bool teeth) {
  Shares out;
  for (const io::PhaseSnapshot& p : phases) {
    if (!p.reached()) continue;
    if (teeth) {
      for (const ToothForce& t : reduceOcclusion(model, p.regions).teeth) out[{p.name, "T" + std::to_string(t.fdi)}] = t.share_pct;
    } else {
      for (const RegionResult& r : p.regions) out[{p.name, r.region}] = r.vertical_share_pct;
    }
  }
  return out;
}

Shares runCase(const io::Scenario& scenario, const std::string& dir, bool teeth) {
  const io::BuiltModel built = io::buildModel(scenario);
  io::RunRecorder recorder(built, scenario, dir);
  Simulation sim(built.model, &recorder);
  while (!sim.done()) sim.step();
  sim.finish();
  recorder.writeSummary(sim, {0.0, sim.stepIndex(), omp_get_max_threads()});
  return sharesOf(recorder.phases(), built.model, teeth);
}

struct Evaluation {
  std::vector<double> x;
  double residual_pp;
  double wall_s;
  std::string failure;  // the case could not be run (e.g. it overlaps so deeply that it blows up)
};

// A case that cannot be run scores as if every share were wrong by this much.
constexpr double kFailedResidual_pp = 100.0;

struct Context {
  const io::RehabStudy* study;
  Shares target;
  fs::path out;
  std::vector<Evaluation> path;
  std::string failure;
};

// RMS difference in percentage points over the target's phases and regions (or teeth).
double residual(const Shares& now, const Shares& target, const io::RehabTarget& t) {
  double sum = 0;
  int n = 0;
  for (const auto& [key, want] : target) {
    if (!t.phases.empty() && std::find(t.phases.begin(), t.phases.end(), key.first) == t.phases.end()) continue;
    if (!t.regions.empty() && std::find(t.regions.begin(), t.regions.end(), key.second) == t.regions.end()) continue;
    auto it = now.find(key);
    const double have = it == now.end() ? 0.0 : it->second;
    sum += (have - want) * (have - want);
    ++n;
  }
  return n ? std::sqrt(sum / n) : 0.0;
}

double objective(unsigned n, const double* x, double*, void* data) {
  auto& c = *static_cast<Context*>(data);
  io::ParameterValues values;
  for (unsigned i = 0; i < n; ++i) values[c.study->parameters[i].name] = x[i];
  char id[32];
  std::snprintf(id, sizeof id, "eval_%03zu", c.path.size());
  const auto start = std::chrono::steady_clock::now();
  double r;
  std::string failure;
  try {
    r = residual(runCase(io::makeCase(c.study->cases, values), (c.out / id).string(), c.study->target.teeth), c.target, c.study->target);
  } catch (const InputError& e) {
    c.failure = std::string(id) + ": " + e.what();
    throw nlopt::forced_stop();  // a mistake in the study: stop
  } catch (const std::exception& e) {
    r = kFailedResidual_pp;      // an infeasible restoration: score it, go on
    failure = e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.path.push_back({std::vector<double>(x, x + n), r, wall, failure});
  std::printf("  %s", id);
  for (unsigned i = 0; i < n; ++i) std::printf("  %s = %.4f", c.study->parameters[i].name.c_str(), x[i]);
  std::printf("  residual %.3f pp  (%.1f s)%s\n", r, wall, failure.empty() ? "" : "  failed: the case became unstable");
  std::fflush(stdout);
  return r;
}

nlopt::algorithm algorithmOf(const std::string& name, std::size_t n) {
  // BOBYQA needs at least two variables; with one, COBYLA takes its place.
  if (name == "bobyqa") return n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  return nlopt::LN_SBPLX;
}

}  // namespace

int rehabCommand(const RehabOptions& options) {
  const io::RehabStudy study = io::loadRehabStudy(options.study);
  const fs::path out = options.out_dir.empty() ? fs::path("runs") / study.name : fs::path(options.out_dir);
  fs::create_directories(out);
  Context c{&study, {}, out, {}, {}};

  // The target distribution.
  if (!study.target.shares.empty()) {
    io::Scenario probe = io::makeCase(study.cases, {});
    for (const auto& [region, share] : study.target.shares)
      for (const auto& p : probe.phases) c.target[{p.name, region}] = share;
  } else if (!study.target.run_dir.empty()) {
    throw InputError(study.file, "target.run", -1, "give the target as a scenario (it is run at the study's settings)");
  } else {
    io::Scenario target = io::loadScenario(study.target.scenario);
    io::applyScenarioKeys(target, study.target.changes, study.file, fs::path(study.file).parent_path().string());
    std::printf("Target: %s\n", study.target.scenario.c_str());
    c.target = runCase(target, (out / "target").string(), study.target.teeth);
  }

  const std::size_t n = study.parameters.size();
  nlopt::opt opt(algorithmOf(study.algorithm, n), static_cast<unsigned>(n));
  std::vector<double> lower, upper, x, step;
  for (const io::RehabParameter& p : study.parameters) {
    lower.push_back(p.lower);
    upper.push_back(p.upper);
    x.push_back(p.initial);
    const double range = p.upper - p.lower;
    step.push_back(p.step > 0 ? p.step : std::isfinite(range) ? 0.25 * range : 1.0);
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_initial_step(step);
  opt.set_maxeval(study.max_evaluations);
  opt.set_xtol_abs(study.x_tolerance);
  opt.set_ftol_abs(study.f_tolerance);
  opt.set_min_objective(objective, &c);
  std::printf("Optimising %zu parameter%s with NLopt %s (at most %d evaluations)\n", n, n == 1 ? "" : "s", opt.get_algorithm_name(),
              study.max_evaluations);
  double best = 0;
  nlopt::result result = nlopt::FAILURE;
  const auto start = std::chrono::steady_clock::now();
  try {
    result = opt.optimize(x, best);
  } catch (const nlopt::forced_stop&) {
    throw std::runtime_error("an evaluation failed: " + c.failure);
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::ROUNDOFF_LIMITED;
    best = c.path.empty() ? 0 : c.path.back().residual_pp;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The best evaluation of the path (a local optimiser may end on a neighbour of it when the
  // contact makes the residual rough at the finest scale).
  for (const Evaluation& e : c.path)
    if (e.failure.empty() && e.residual_pp < best) best = e.residual_pp, x = e.x;

  nlohmann::json j;
  j["study"] = study.file;
  j["algorithm"] = opt.get_algorithm_name();
  j["nlopt_result"] = static_cast<int>(result);
  j["evaluations"] = c.path.size();
  j["wall_s"] = wall;
  j["wall_s_per_evaluation"] = c.path.empty() ? 0.0 : wall / static_cast<double>(c.path.size());
  j["residual_pp"] = best;
  std::vector<std::string> columns{"evaluation"};
  for (std::size_t i = 0; i < n; ++i) {
    j["optimum"][study.parameters[i].name] = x[i];
    columns.push_back(study.parameters[i].name);
  }
  columns.insert(columns.end(), {"residual_pp", "wall_s"});
  io::CsvWriter path((out / "rehab_path.csv").string(), columns);
  for (std::size_t k = 0; k < c.path.size(); ++k) {
    path.add(static_cast<long>(k));
    nlohmann::json step_json = {{"evaluation", k}, {"residual_pp", c.path[k].residual_pp}, {"wall_s", c.path[k].wall_s}};
    if (!c.path[k].failure.empty()) step_json["failure"] = c.path[k].failure;
    for (std::size_t i = 0; i < n; ++i) {
      path.add(c.path[k].x[i]);
      step_json["parameters"][study.parameters[i].name] = c.path[k].x[i];
    }
    path.add(c.path[k].residual_pp).add(c.path[k].wall_s);
    path.endRow();
    j["path"].push_back(step_json);
  }
  path.flush();
  std::ofstream(out / "rehab.json") << j.dump(2) << "\n";
  std::printf("\nOptimum after %zu evaluations (%.1f s, %.1f s each):", c.path.size(), wall, j["wall_s_per_evaluation"].get<double>());
  for (std::size_t i = 0; i < n; ++i) std::printf("  %s = %.4f", study.parameters[i].name.c_str(), x[i]);
  std::printf("\nResidual %.3f percentage points (RMS over the target's phases and %s)\n", best, study.target.teeth ? "teeth" : "regions");
  std::printf("Path in %s, summary in %s\n", (out / "rehab_path.csv").string().c_str(), (out / "rehab.json").string().c_str());
  return 0;
}

}  // namespace quern::cli
