// quern sweep: a grid or list of derived cases, run in parallel on the local cores or as a Slurm
// job array (one case per array task, results into the shared sweep folder), then collected into
// one tidy table, sweep.csv (one row per case, phase and region).
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/core/error.h"
#include "engine/io/atomic_file.h"
#include "engine/io/csv_writer.h"
#include "engine/io/model_builder.h"
#include "engine/io/run_folder.h"
#include "engine/io/study.h"
#include "tools/quern/commands.h"
#include "tools/quern/interrupt.h"
#include "tools/quern/process.h"

namespace quern::cli {

namespace fs = std::filesystem;

namespace {

// A case's parameters in sweep.json: numbers as numbers, words as strings.
nlohmann::json parametersJson(const io::ParameterValues& values) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, v] : values) {
    if (v.isWord())
      out[name] = v.word;
    else
      out[name] = v.number;
  }
  return out;
}

// A parameter's value as sweep.json holds it, written as the study did.
std::string valueText(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  char text[64];
  std::snprintf(text, sizeof text, "%g", v.get<double>());
  return text;
}

std::string caseId(std::size_t k) {
  char id[32];
  std::snprintf(id, sizeof id, "case_%03zu", k);
  return id;
}

// Each case built (not run) from the study itself, so that a mistake in it (an unknown key, a
// tooth that is not there) stops the sweep before any case runs, named at its line in the study
// rather than in a generated case file or only in a case's run.log. The cases are read in turn
// (their YAML comes from one shared template) and built on all cores (building is a good share of
// a short case's cost); the first bad case in order is reported.
void validate(const io::SweepStudy& study, const std::vector<io::ParameterValues>& cases) {
  auto fail = [&](std::size_t k, const std::string& what) {
    std::string values;
    for (const auto& [name, value] : cases[k]) {
      values += (values.empty() ? "" : ", ") + name + " = " +
                valueText(parametersJson({{name, value}})[name]);
    }
    return InputError(what + " (in " + caseId(k) + (values.empty() ? "" : ": " + values) +
                      "; no case was run)");
  };
  std::vector<io::Scenario> scenarios;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    try {
      scenarios.push_back(io::makeCase(study.cases, cases[k]));
    } catch (const InputError& e) {
      throw fail(k, e.what());
    }
  }
  std::vector<std::string> errors(cases.size());
  std::vector<char> input_error(cases.size(), 0);
  const long n = static_cast<long>(cases.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long k = 0; k < n; ++k) {
    try {
      io::buildModel(scenarios[k]);
    } catch (const InputError& e) {
      errors[k] = e.what();
      input_error[k] = 1;
    } catch (const std::exception& e) {
      errors[k] = e.what();
    }
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (errors[k].empty()) continue;
    if (!input_error[k]) throw std::runtime_error(errors[k] + " (in " + caseId(k) + ")");
    throw fail(k, errors[k]);
  }
}

// Writes each case as a derived scenario file and the index, sweep.json.
nlohmann::json prepare(const io::SweepStudy& study, const fs::path& out) {
  const auto cases = study.combinations();
  validate(study, cases);
  // The results of an earlier sweep into this folder must not pass for this one's.
  for (const char* stale :
       {"sweep.csv", "sweep_shares.png", "sweep_forces.png", "sweep_newtons.png"})
    fs::remove(out / stale);
  fs::create_directories(out / "cases");
  nlohmann::json index;
  index["name"] = study.name;
  index["study"] = study.file;
  index["parameters"] = study.parameter_names;
  if (!study.plot_regions.empty()) index["plot_regions"] = study.plot_regions;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path dir = out / "cases" / caseId(k);
    fs::create_directories(dir);
    io::writeFileAtomically((dir / "scenario.yaml").string(),
                            io::caseYaml(study.cases, cases[k], study.name + "_" + caseId(k)));
    // Parse it now: the file the case runs from must read as the study's case did.
    io::loadScenario((dir / "scenario.yaml").string());
    index["cases"].push_back({{"id", caseId(k)},
                              {"dir", fs::absolute(dir).string()},
                              {"parameters", parametersJson(cases[k])}});
  }
  io::writeFileAtomically((out / "sweep.json").string(), index.dump(2) + "\n");
  return index;
}

int collect(const fs::path& out) {
  std::ifstream in(out / "sweep.json");
  if (!in)
    throw InputError((out / "sweep.json").string(), "", -1, "not a sweep folder (no sweep.json)");
  const nlohmann::json index = nlohmann::json::parse(in);
  std::vector<std::string> columns{"case"};
  for (const auto& p : index["parameters"]) columns.push_back(p.get<std::string>());
  for (const char* c : {"phase", "region", "vertical_share_pct", "F_over_clench", "Fx_N", "Fy_N",
                        "Fz_N", "F_N", "ax_mm", "ay_mm", "az_mm", "contact_nodes", "completed"})
    columns.push_back(c);
  io::CsvWriter csv((out / "sweep.csv").string(), columns, io::CsvMode::kWholeFile);
  int missing = 0, incomplete = 0;
  // For the table printed at the end: (phase, case line) -> region -> |F| in N.
  std::vector<std::string> phases, lines;
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>> force;
  for (const auto& c : index["cases"]) {
    const std::string id = c["id"].get<std::string>();
    io::RunFolder run;
    try {
      run = io::readRunFolder(c["dir"].get<std::string>());
    } catch (const InputError& e) {
      std::fprintf(stderr, "quern: warning: %s has no results: %s\n", id.c_str(), e.what());
      ++missing;
      continue;
    }
    // An incomplete case keeps the phases it reached, marked; the others have no rows.
    if (!run.completed) {
      std::fprintf(stderr, "quern: warning: %s is incomplete: %s\n", id.c_str(),
                   io::incompleteReason(run).c_str());
      ++incomplete;
    }
    std::string line = id;
    for (const auto& p : index["parameters"]) {
      line += "  " + p.get<std::string>() + " " + valueText(c["parameters"][p.get<std::string>()]);
    }
    lines.push_back(line);
    for (const io::PhaseResult& phase : run.phases)
      for (const std::string& region : run.regions) {
        if (!phase.regions.count(region)) continue;
        const io::RegionAtPhase& r = phase.regions.at(region);
        if (std::find(phases.begin(), phases.end(), phase.name) == phases.end())
          phases.push_back(phase.name);
        force[{phase.name, line}][region] =
            std::sqrt(r.F_N[0] * r.F_N[0] + r.F_N[1] * r.F_N[1] + r.F_N[2] * r.F_N[2]);
        csv.add(id);
        for (const auto& p : index["parameters"]) {
          const nlohmann::json& v = c["parameters"][p.get<std::string>()];
          if (v.is_string())
            csv.add(v.get<std::string>());
          else
            csv.add(v.get<double>());
        }
        csv.add(phase.name).add(region).add(r.vertical_share_pct).add(r.F_over_clench);
        for (int k = 0; k < 3; ++k) csv.add(r.F_N[k]);
        csv.add(force[{phase.name, line}][region]);
        for (int k = 0; k < 3; ++k)
          csv.add(r.action_point_mm ? std::optional<double>((*r.action_point_mm)[k])
                                    : std::nullopt);
        csv.add(r.contact_nodes).add(run.completed ? 1 : 0);
        csv.endRow();
      }
  }
  csv.commit();
  // One table per phase: each case's resultant force on the bite (teeth), the arches and joints.
  for (const std::string& phase : phases) {
    std::printf("\n%s (end): |F| in N\n", phase.c_str());
    for (const std::string& line : lines) {
      auto it = force.find({phase, line});
      if (it == force.end()) continue;
      std::printf("  %s ", line.c_str());
      for (const char* region : {"teeth", "LDA", "RDA", "LJ", "RJ"})
        if (it->second.count(region)) std::printf("  %s %7.1f", region, it->second.at(region));
      std::printf("\n");
    }
  }
  std::printf("\nCollected %zu cases into %s%s%s\n",
              index["cases"].size() - static_cast<std::size_t>(missing),
              (out / "sweep.csv").string().c_str(), missing ? " (some cases have no results)" : "",
              incomplete ? " (some cases are incomplete: completed = 0)" : "");
  return missing || incomplete ? 1 : 0;
}

int runLocal(const nlohmann::json& index, const SweepOptions& options) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = options.jobs > 0 ? options.jobs : cores;
  const int threads = options.threads > 0 ? options.threads : std::max(1, cores / jobs);
  std::vector<Job> work;
  for (const auto& c : index["cases"]) {
    const std::string dir = c["dir"].get<std::string>();
    // --overwrite: the case folder holds its scenario.yaml and run.log beside the run.
    work.push_back({{selfPath(), "run", dir + "/scenario.yaml", "--out", dir, "--threads",
                     std::to_string(threads), "--quiet", "--overwrite"},
                    dir + "/run.log"});
  }
  std::printf("Running %zu cases, %d at a time, %d thread%s each\n", work.size(), jobs, threads,
              threads == 1 ? "" : "s");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<int> codes = runJobs(work, jobs);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int failed = 0;
  if (interruptSignal()) {
    int stopped = 0, not_started = 0;
    for (int code : codes) stopped += code == interruptExitCode(), not_started += code == -1;
    std::fprintf(stderr,
                 "quern: stopped by %s: %d case%s stopped where %s (each folder's summary.json "
                 "says where), %d not started\n",
                 interruptName().c_str(), stopped, stopped == 1 ? "" : "s",
                 stopped == 1 ? "it was" : "they were", not_started);
    return interruptExitCode();
  }
  for (std::size_t k = 0; k < codes.size(); ++k)
    if (codes[k] != 0) {
      ++failed;
      std::fprintf(stderr, "quern: error: %s failed (exit %d), see %s\n",
                   index["cases"][k]["id"].get<std::string>().c_str(), codes[k],
                   work[k].log_file.c_str());
    }
  std::printf("%zu cases in %.1f s wall\n", work.size(), wall);
  return failed ? 1 : 0;
}

int submitSlurm(const nlohmann::json& index, const fs::path& out, const SweepOptions& options) {
  const std::size_t n = index["cases"].size();
  const fs::path script = out / "sweep.sbatch";
  {
    std::ostringstream s;
    s << "#!/bin/bash\n"
      << "#SBATCH --job-name=quern-" << index["name"].get<std::string>() << "\n"
      << "#SBATCH --array=0-" << n - 1 << "\n"
      << "#SBATCH --ntasks=1\n"
      << "#SBATCH --cpus-per-task=" << options.slurm_cpus << "\n"
      << "#SBATCH --output=" << fs::absolute(out / "cases").string() << "/slurm-%A_%a.out\n";
    if (!options.slurm_partition.empty())
      s << "#SBATCH --partition=" << options.slurm_partition << "\n";
    if (!options.slurm_time.empty()) s << "#SBATCH --time=" << options.slurm_time << "\n";
    s << "# One case per array task; every case writes into its own folder of the shared sweep "
         "folder.\n"
      << "set -eu\n"
      << "case_dir=$(printf '" << fs::absolute(out / "cases").string()
      << "/case_%03d' \"$SLURM_ARRAY_TASK_ID\")\n"
      << "exec " << selfPath() << " run \"$case_dir/scenario.yaml\" --out \"$case_dir\" --threads "
      << options.slurm_cpus << " --quiet --overwrite\n";
    io::writeFileAtomically(script.string(), s.str());
  }
  fs::permissions(script, fs::perms::owner_exec, fs::perm_options::add);
  std::vector<std::string> args{"sbatch", "--parsable"};
  if (options.wait) args.push_back("--wait");
  args.push_back(script.string());
  std::string job;
  const int rc = capture(args, job);
  if (rc != 0)
    throw std::runtime_error("sbatch failed (exit " + std::to_string(rc) + ") for " +
                             script.string());
  while (!job.empty() && (job.back() == '\n' || job.back() == '\r')) job.pop_back();
  std::printf("Submitted job array %s (%zu tasks): %s\n", job.c_str(), n, script.string().c_str());
  if (!options.wait) {
    std::printf("When it has finished: quern sweep --collect %s\n", out.string().c_str());
    return 0;
  }
  return 0;
}

}  // namespace

int sweepCommand(const SweepOptions& options) {
  if (!options.collect_dir.empty()) {
    const int collected = collect(options.collect_dir);
    if (collected == 0) {
      PlotOptions plot;
      plot.sweep_dir = options.collect_dir;
      plotCommand(plot);
    }
    return collected;
  }
  if (options.study.empty())
    throw InputError("", "sweep", -1, "give a study file, or --collect DIR");
  const io::SweepStudy study = io::loadSweepStudy(options.study);
  const fs::path out =
      options.out_dir.empty() ? fs::path("runs") / study.name : fs::path(options.out_dir);
  const nlohmann::json index = prepare(study, out);
  if (interruptSignal()) return interruptExitCode();  // stopped while the cases were checked
  int rc = 0;
  if (options.slurm) {
    rc = submitSlurm(index, out, options);
    if (!options.wait) return rc;
  } else {
    rc = runLocal(index, options);
  }
  const int collected = collect(out);
  // Stopped: sweep.csv holds what the cases reached; no plots of a partial sweep.
  if (interruptSignal()) return interruptExitCode();
  // As with --collect: plots of a sweep whose cases all have results (the plot script would
  // otherwise add its own error about missing rows to the case's).
  if (collected == 0) {
    PlotOptions plot;
    plot.sweep_dir = out.string();
    plotCommand(plot);
  }
  return rc ? rc : collected;
}

}  // namespace quern::cli
