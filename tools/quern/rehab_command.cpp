// quern rehab: find the values of a restoration's free parameters (the vertical offset and tilt of
// a restored arch, the occlusal heights of crowns) that best restore a target load distribution,
// with a derivative-free optimiser from NLopt. Every evaluation is a full case run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>

#include "engine/analysis/occlusion_report.h"
#include "engine/core/error.h"
#include "engine/io/atomic_file.h"
#include "engine/io/csv_writer.h"
#include "engine/io/functional_crown_study.h"
#include "engine/io/model_builder.h"
#include "engine/io/run_recorder.h"
#include "engine/io/study.h"
#include "tools/quern/commands.h"
#include "tools/quern/interrupt.h"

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
      for (const ToothForce& t : reduceOcclusion(model, p.regions).teeth)
        out[{p.name, "T" + std::to_string(t.fdi)}] = t.share_pct;
    } else {
      for (const RegionResult& r : p.regions) out[{p.name, r.region}] = r.vertical_share_pct;
    }
  }
  return out;
}

// The shares a finished run recorded in its summary.json (a healthy case run before).
Shares sharesOfRun(const std::string& dir, bool teeth, const std::string& study_file) {
  const fs::path file = fs::path(dir) / "summary.json";
  std::ifstream in(file);
  if (!in)
    throw InputError(study_file, "target.run", -1,
                     file.string() + " is missing: is " + dir + " a run folder?");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", -1, std::string("not a summary.json: ") + e.what());
  }
  Shares out;
  if (!j.value("completed", true))
    std::fprintf(stderr,
                 "quern: warning: the target run %s is incomplete (%s): only the phases it "
                 "reached are targets\n",
                 dir.c_str(), j.value("status", std::string("failed")).c_str());
  const nlohmann::json phases = j.value("phases", nlohmann::json::array());
  for (const nlohmann::json& p : phases) {
    if (!p.value("reached", true)) continue;
    const std::string phase = p.value("name", "");
    const nlohmann::json records = p.value(teeth ? "teeth" : "regions", nlohmann::json::object());
    if (teeth && records.empty())
      throw InputError(file.string(), "phases.teeth", -1, "the run has no teeth to target");
    for (const auto& [name, r] : records.items())
      out[{phase, name}] = r.value(teeth ? "share_pct" : "vertical_share_pct", 0.0);
  }
  if (out.empty())
    throw InputError(file.string(), "phases", -1, "the run recorded no phase to target");
  return out;
}

// A signal stopped a case's run (tools/quern/interrupt.h): not a std::exception, so that no
// handler of failed cases scores it.
struct Interrupted {};

Shares runCase(const io::Scenario& scenario, const std::string& dir, bool teeth) {
  const io::BuiltModel built = io::buildModel(scenario);
  if (interruptSignal()) throw Interrupted{};
  io::RunRecorder recorder(built, scenario, dir);
  Simulation sim(built.model, &recorder);
  if (!io::runToEnd(sim, recorder, interruptName).stopped_by.empty()) throw Interrupted{};
  return sharesOf(recorder.phases(), built.model, teeth);
}

struct Evaluation {
  std::vector<double> x;
  double residual_pp;
  Shares shares;
  double wall_s;
  std::string failure;  // the case could not be run (e.g. it overlaps so deeply that it blows up)
};

// A case that cannot be run scores as if every share were wrong by this much.
constexpr double kFailedResidual_pp = 100.0;

struct Context {
  const io::RehabStudy* study;
  Shares target;
  std::vector<std::string> phases;  // the case's, in order (for balance targets)
  fs::path out;
  std::vector<Evaluation> path;
  std::string failure;
  bool stopped = false;  // by a signal: the optimiser ends, the best point so far is reported
};

// Below this a share is no load (rounding of forces that vanish).
constexpr double kUnloaded_pp = 0.01;

// Differences in percentage points over the target's phases and regions (or teeth) that are
// loaded in the target or in the case, and each balance's spread beyond its tolerance at each
// compared phase: their RMS (the objective) and the largest.
struct Difference {
  double rms_pp = 0;
  double largest_pp = 0;
  std::pair<std::string, std::string> largest_at;  // (phase, region)
};

Difference difference(const Shares& now, const Shares& target, const io::RehabTarget& t,
                      const std::vector<std::string>& case_phases) {
  Difference d;
  double sum = 0;
  int n = 0;
  auto compared = [&](const std::string& phase) {
    return t.phases.empty() || std::find(t.phases.begin(), t.phases.end(), phase) != t.phases.end();
  };
  auto share = [&](const std::string& phase, const std::string& region) {
    auto it = now.find({phase, region});
    return it == now.end() ? 0.0 : it->second;
  };
  for (const std::string& phase : case_phases) {
    if (!compared(phase)) continue;
    for (const io::BalanceTarget& b : t.balance) {
      double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
      std::string label;
      for (const std::string& region : b.regions) {
        lowest = std::min(lowest, share(phase, region));
        highest = std::max(highest, share(phase, region));
        label += (label.empty() ? "" : " vs ") + region;
      }
      const double excess_pp = std::max(0.0, highest - lowest - b.within_pct);
      sum += excess_pp * excess_pp;
      ++n;
      if (excess_pp > d.largest_pp) d.largest_pp = excess_pp, d.largest_at = {phase, label};
    }
  }
  for (const auto& [key, want] : target) {
    if (!compared(key.first)) continue;
    if (!t.regions.empty() &&
        std::find(t.regions.begin(), t.regions.end(), key.second) == t.regions.end())
      continue;
    const double have = share(key.first, key.second);
    // A region (or tooth) unloaded in both says nothing: counting it would dilute the rest.
    if (std::abs(have) < kUnloaded_pp && std::abs(want) < kUnloaded_pp) continue;
    sum += (have - want) * (have - want);
    ++n;
    if (std::abs(have - want) > d.largest_pp)
      d.largest_pp = std::abs(have - want), d.largest_at = key;
  }
  d.rms_pp = n ? std::sqrt(sum / n) : 0.0;
  return d;
}

std::string evaluationId(std::size_t k) {
  char id[32];
  std::snprintf(id, sizeof id, "eval_%03zu", k);
  return id;
}

double objective(unsigned n, const double* x, double*, void* data) {
  auto& c = *static_cast<Context*>(data);
  io::ParameterValues values;
  for (unsigned i = 0; i < n; ++i) values[c.study->parameters[i].name] = x[i];
  const std::string id = evaluationId(c.path.size());
  const auto start = std::chrono::steady_clock::now();
  double r;
  Shares shares;
  std::string failure;
  if (interruptSignal()) c.stopped = true;
  if (c.stopped) throw nlopt::forced_stop();
  try {
    shares =
        runCase(io::makeCase(c.study->cases, values), (c.out / id).string(), c.study->target.teeth);
    r = difference(shares, c.target, c.study->target, c.phases).rms_pp;
  } catch (const Interrupted&) {
    c.stopped = true;  // this evaluation's run is kept, stopped, but not counted
    throw nlopt::forced_stop();
  } catch (const InputError& e) {
    c.failure = id + ": " + e.what();
    throw nlopt::forced_stop();  // a mistake in the study: stop
  } catch (const std::exception& e) {
    r = kFailedResidual_pp;  // an infeasible restoration: score it, go on
    failure = e.what();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.path.push_back({std::vector<double>(x, x + n), r, shares, wall, failure});
  std::printf("  %s", id.c_str());
  for (unsigned i = 0; i < n; ++i)
    std::printf("  %s = %.4f", c.study->parameters[i].name.c_str(), x[i]);
  std::printf("  residual %.3f pp  (%.1f s)%s\n", r, wall,
              failure.empty() ? "" : "  failed: the case became unstable");
  std::fflush(stdout);
  return r;
}

// The regions (or teeth) an explicit target names must be the case's: a misspelt one would
// count as unloaded and quietly change what is optimised.
void checkTargetRegions(const io::RehabStudy& study, const Model& model) {
  auto known = [&](const std::string& region) {
    return std::any_of(model.regions.begin(), model.regions.end(),
                       [&](const RegionModel& r) { return r.name == region; });
  };
  const io::RehabTarget& t = study.target;
  for (const auto& kv : t.shares)
    if (!known(kv.first))
      throw InputError(study.file, "target.shares." + kv.first, t.shares_line,
                       "the case has no region '" + kv.first + "'");
  for (std::size_t k = 0; k < t.balance.size(); ++k)
    for (const std::string& region : t.balance[k].regions)
      if (!known(region))
        throw InputError(study.file, "target.balance[" + std::to_string(k) + "].regions",
                         t.balance[k].line, "the case has no region '" + region + "'");
}

nlopt::algorithm algorithmOf(const std::string& name, std::size_t n) {
  // BOBYQA needs at least two variables; with one, COBYLA takes its place.
  if (name == "direct") return nlopt::GN_DIRECT_L;
  if (name == "bobyqa") return n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  return nlopt::LN_SBPLX;
}

// The target distribution: given shares, a finished run's, or a healthy scenario's, run now.
Shares targetShares(const io::RehabStudy& study, const io::Scenario& probe, const fs::path& out) {
  Shares target;
  if (!study.target.shares.empty() || !study.target.balance.empty()) {
    for (const auto& [region, share] : study.target.shares)
      for (const auto& p : probe.phases) target[{p.name, region}] = share;
  } else if (!study.target.run_dir.empty()) {
    std::printf("Target: the run in %s\n", study.target.run_dir.c_str());
    target = sharesOfRun(study.target.run_dir, study.target.teeth, study.file);
  } else {
    io::Scenario scenario = io::loadScenario(study.target.scenario);
    io::applyScenarioKeys(scenario, study.target.changes, study.file,
                          fs::path(study.file).parent_path().string());
    std::printf("Target: %s\n", study.target.scenario.c_str());
    target = runCase(scenario, (out / "target").string(), study.target.teeth);
  }
  return target;
}

struct Outcome {
  std::string algorithms;         // as the study asked
  std::vector<std::string> used;  // NLopt's names of the algorithms that ran
  nlopt::result result = nlopt::FAILURE;
  double wall_s = 0;
};

// One optimiser run, or a global search followed by a local polish from its best point. A
// signal ends it early (c.stopped) with the evaluations finished so far.
Outcome optimise(Context& c) {
  const io::RehabStudy& study = *c.study;
  const std::size_t n = study.parameters.size();
  std::vector<double> lower, upper, x, step;
  for (const io::RehabParameter& p : study.parameters) {
    lower.push_back(p.lower);
    upper.push_back(p.upper);
    x.push_back(p.initial);
    const double range = p.upper - p.lower;
    step.push_back(p.step > 0 ? p.step : std::isfinite(range) ? 0.25 * range : 1.0);
  }
  Outcome o;
  o.algorithms = study.algorithm;
  auto run = [&](const std::string& algorithm, int budget, double& value) {
    nlopt::opt opt(algorithmOf(algorithm, n), static_cast<unsigned>(n));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    if (algorithm != "direct") opt.set_initial_step(step);
    opt.set_maxeval(budget);
    opt.set_xtol_abs(study.x_tolerance);
    opt.set_ftol_abs(study.f_tolerance);
    opt.set_min_objective(objective, &c);
    std::printf("Optimising %zu parameter%s with NLopt %s (at most %d evaluations)\n", n,
                n == 1 ? "" : "s", opt.get_algorithm_name(), budget);
    o.used.push_back(nlopt::algorithm_name(opt.get_algorithm()));
    try {
      return opt.optimize(x, value);
    } catch (const nlopt::forced_stop&) {
      if (c.stopped) return nlopt::FORCED_STOP;
      throw std::runtime_error("an evaluation failed: " + c.failure);
    } catch (const nlopt::roundoff_limited&) {
      return nlopt::ROUNDOFF_LIMITED;
    }
  };
  double best = std::numeric_limits<double>::infinity();
  const auto start = std::chrono::steady_clock::now();
  if (study.algorithm == "direct" && !study.polish.empty()) {
    const int global = std::max(1, static_cast<int>(study.global_share * study.max_evaluations));
    o.result = run("direct", global, best);
    for (const Evaluation& e : c.path)
      if (e.failure.empty() && e.residual_pp < best) best = e.residual_pp, x = e.x;
    const int left = study.max_evaluations - static_cast<int>(c.path.size());
    if (left > 0 && !c.stopped) o.result = run(study.polish, left, best);
    o.algorithms += " then " + study.polish;
  } else {
    o.result = run(study.algorithm, study.max_evaluations, best);
  }
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

// The best evaluation of the path: the lowest residual of the cases that ran (a local optimiser
// may end on a neighbour of it when the contact makes the residual rough at the finest scale).
std::size_t bestEvaluation(const std::vector<Evaluation>& path) {
  std::size_t best_k = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.size(); ++k)
    if (path[k].failure.empty() && path[k].residual_pp <= best)
      best = path[k].residual_pp, best_k = k;
  return best_k;
}

// rehab.json and rehab_path.csv, each written whole. A stopped study says so (completed false,
// stopped_by) and reports the best of the evaluations that finished, if any.
void writeResults(const Context& c, const Outcome& o) {
  const io::RehabStudy& study = *c.study;
  const std::size_t n = study.parameters.size();
  nlohmann::json j;
  j["study"] = study.file;
  j["completed"] = !c.stopped;
  if (c.stopped) j["stopped_by"] = interruptName();
  j["algorithm"] = o.algorithms;   // as the study asked
  j["nlopt_algorithms"] = o.used;  // what ran (BOBYQA needs two parameters: with one, COBYLA)
  j["nlopt_result"] = static_cast<int>(o.result);
  j["evaluations"] = c.path.size();
  j["wall_s"] = o.wall_s;
  j["wall_s_per_evaluation"] = c.path.empty() ? 0.0 : o.wall_s / static_cast<double>(c.path.size());
  if (c.path.empty()) {
    j["residual_pp"] = j["optimum_evaluation"] = j["optimum"] = j["largest_difference"] = nullptr;
  } else {
    const std::size_t best_k = bestEvaluation(c.path);
    const Evaluation& best = c.path[best_k];
    const Difference d = difference(best.shares, c.target, study.target, c.phases);
    j["residual_pp"] = best.residual_pp;
    j["optimum_evaluation"] = best_k;
    j["largest_difference"] = {
        {"pp", d.largest_pp}, {"phase", d.largest_at.first}, {"region", d.largest_at.second}};
    for (std::size_t i = 0; i < n; ++i) j["optimum"][study.parameters[i].name] = best.x[i];
  }
  std::vector<std::string> columns{"evaluation"};
  for (const io::RehabParameter& p : study.parameters) columns.push_back(p.name);
  columns.insert(columns.end(), {"residual_pp", "wall_s"});
  io::CsvWriter path((c.out / "rehab_path.csv").string(), columns, io::CsvMode::kWholeFile);
  j["path"] = nlohmann::json::array();
  for (std::size_t k = 0; k < c.path.size(); ++k) {
    path.add(static_cast<long>(k));
    nlohmann::json step_json = {
        {"evaluation", k}, {"residual_pp", c.path[k].residual_pp}, {"wall_s", c.path[k].wall_s}};
    if (!c.path[k].failure.empty()) step_json["failure"] = c.path[k].failure;
    for (std::size_t i = 0; i < n; ++i) {
      path.add(c.path[k].x[i]);
      step_json["parameters"][study.parameters[i].name] = c.path[k].x[i];
    }
    path.add(c.path[k].residual_pp).add(c.path[k].wall_s);
    path.endRow();
    j["path"].push_back(step_json);
  }
  path.commit();
  io::writeFileAtomically((c.out / "rehab.json").string(), j.dump(2) + "\n");
}

void printResults(const Context& c, const Outcome& o) {
  const io::RehabStudy& study = *c.study;
  std::printf("Path in %s, summary in %s\n", (c.out / "rehab_path.csv").string().c_str(),
              (c.out / "rehab.json").string().c_str());
  if (c.path.empty()) return;
  const std::size_t best_k = bestEvaluation(c.path);
  const Evaluation& best = c.path[best_k];
  const Difference d = difference(best.shares, c.target, study.target, c.phases);
  std::printf(
      "\n%s after %zu evaluations (%.1f s, %.1f s each):", c.stopped ? "Best so far" : "Optimum",
      c.path.size(), o.wall_s, o.wall_s / static_cast<double>(c.path.size()));
  for (std::size_t i = 0; i < study.parameters.size(); ++i)
    std::printf("  %s = %.4f", study.parameters[i].name.c_str(), best.x[i]);
  std::printf(
      "\nResidual %.3f percentage points (RMS over the target's phases and %s); the largest "
      "difference %.3f pp (%s, %s)\n",
      best.residual_pp, study.target.teeth ? "teeth" : "regions", d.largest_pp,
      d.largest_at.second.c_str(), d.largest_at.first.c_str());
  std::printf("The optimum's run: %s\n", (c.out / evaluationId(best_k)).string().c_str());
}

}  // namespace

int rehabCommand(const RehabOptions& options) {
  if (io::isFunctionalCrownStudy(options.study))
    return functionalCrownCommand(options.study, options.out_dir.empty()
                                                     ? fs::path("runs") / "functional_crown"
                                                     : fs::path(options.out_dir));
  const io::RehabStudy study = io::loadRehabStudy(options.study);
  const fs::path out =
      options.out_dir.empty() ? fs::path("runs") / study.name : fs::path(options.out_dir);
  fs::create_directories(out);
  Context c{&study, {}, {}, out, {}, {}};

  io::ParameterValues initial;
  for (const io::RehabParameter& p : study.parameters) initial[p.name] = p.initial;
  // The case at the start, built but not run: a mistake in the study (an unknown key, a tooth
  // that is not there, a target region the case has not) fails now, at its line in the study,
  // not after the target and the first evaluations have run.
  const io::Scenario probe = io::makeCase(study.cases, initial);
  checkTargetRegions(study, io::buildModel(probe).model);
  for (const auto& p : probe.phases) c.phases.push_back(p.name);
  // An earlier study's results in this folder must not pass for this one's.
  for (const char* stale : {"rehab.json", "rehab_path.csv"}) fs::remove(out / stale);
  Outcome o;
  try {
    c.target = targetShares(study, probe, out);
    o = optimise(c);
  } catch (const Interrupted&) {
    c.stopped = true;  // while the target ran
  }
  if (!c.stopped && c.path.empty()) throw std::runtime_error("the optimiser evaluated no case");
  writeResults(c, o);
  if (c.stopped)
    std::fprintf(stderr, "quern: stopped by %s after %zu evaluations\n", interruptName().c_str(),
                 c.path.size());
  printResults(c, o);
  return interruptExitCode();
}

}  // namespace quern::cli
