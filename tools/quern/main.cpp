// quern: run, inspect and plot mastication contact studies.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "quern/error.h"
#include "tools/generators/registry.h"
#include "tools/quern/commands.h"
#include "tools/quern/interrupt.h"
#include "tools/quern/suggest.h"
#include "tools/quern/thread_count.h"

int main(int argc, char** argv) {
  CLI::App app{"Quern: rigid-jaw penalty-contact mechanics of mastication"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "quern " QUERN_VERSION);

  // --threads of run, compare and sweep: a count, with a short message for anything else.
  const CLI::Validator threads_check(quern::cli::checkThreadCount, "0..1024", "threads");
  quern::cli::RunOptions run;
  CLI::App* run_cmd =
      app.add_subcommand("run", "Run a scenario and write resultants, pose, VTK and summary");
  run_cmd->add_option("scenario", run.scenario, "Scenario YAML file")->required();
  run_cmd->add_option("--out,-o", run.out_dir, "Output folder")->required();
  run_cmd
      ->add_option(
          "--threads,-j", run.threads,
          "Threads for the contact kernel (default 0: the cores not busy, from the load average)")
      ->check(threads_check);
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress bar");
  run_cmd->add_flag("--overwrite", run.overwrite,
                    "Write into a folder that holds other files than an earlier run's (its *.csv, "
                    "*.json, *.png files and contacts/ are replaced)");

  quern::cli::InfoOptions info;
  CLI::App* info_cmd = app.add_subcommand(
      "info", "Describe a scenario's model: parts, regions, nodes, mass, dt, sphere fits");
  info_cmd->add_option("scenario", info.scenario, "Scenario YAML file")->required();
  info_cmd->add_flag("--json", info.json,
                     "Print only the effective scenario as JSON (every default resolved, as in "
                     "summary.json)");

  quern::cli::PlotOptions plot;
  CLI::App* plot_cmd = app.add_subcommand(
      "plot",
      "Draw the seed's Figs 4, 5 and 6 (and the occlusal map) from a run folder, the overlays of a "
      "compare folder, or shares against the parameter from a sweep folder, as PNG");
  plot_cmd->add_option("run_dir", plot.run_dir, "Run, compare or sweep folder")->required();
  plot_cmd->add_option("--out,-o", plot.out_dir,
                       "Folder for the PNG files (default: the run folder)");
  plot_cmd->add_option("--times", plot.times,
                       "Comma-separated dimensionless times at which to print shares");
  plot_cmd
      ->add_option("--point", plot.point,
                   "The point drawn for each region: pierce (default; where the central axis "
                   "meets the region's surface), centroid (of the contact points) or seed (the "
                   "seed's action point, nearest the origin on the central axis)")
      ->check(CLI::IsMember({"pierce", "centroid", "seed"}));

  quern::cli::ReportOptions report;
  CLI::App* report_cmd = app.add_subcommand(
      "report",
      "Write one self-contained report.html (tables from the folder's files, figures embedded) "
      "for a run, compare or sweep folder");
  report_cmd->add_option("dir", report.dir, "Run, compare or sweep folder")->required();
  report_cmd->add_option("--out,-o", report.out_dir,
                         "Folder for report.html (default: the folder itself)");

  quern::cli::CompareOptions compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "Compare cases phase by phase (run folders, or scenarios run first)");
  compare_cmd->add_option("inputs", compare.inputs, "Run folders or scenario files")
      ->required()
      ->expected(2, -1);
  compare_cmd->add_option("--out,-o", compare.out_dir,
                          "Folder for compare.json, compare.md and the plots");
  compare_cmd
      ->add_option("--threads,-j", compare.threads,
                   "Threads for the scenarios it runs (0: the cores not busy, see quern run)")
      ->check(threads_check);

  quern::cli::SweepOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Run a parameter study locally or as a Slurm job array, and collect sweep.csv");
  sweep_cmd->add_option("study", sweep.study, "Sweep study YAML");
  sweep_cmd->add_option("--out,-o", sweep.out_dir, "Sweep folder (default: runs/<study name>)");
  sweep_cmd->add_option("--jobs,-j", sweep.jobs, "Cases at a time (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  sweep_cmd
      ->add_option("--threads", sweep.threads,
                   "Threads per case (default: the cores shared among the jobs)")
      ->check(threads_check);
  sweep_cmd->add_flag("--slurm", sweep.slurm,
                      "Write and submit an sbatch job array (one case per task)");
  sweep_cmd->add_flag("--wait", sweep.wait,
                      "With --slurm: wait for the array to finish, then collect");
  sweep_cmd->add_option("--cpus-per-task", sweep.slurm_cpus, "With --slurm: CPUs per task")
      ->check(CLI::PositiveNumber);
  sweep_cmd->add_option("--partition", sweep.slurm_partition, "With --slurm: the partition");
  sweep_cmd->add_option("--time", sweep.slurm_time, "With --slurm: the time limit (HH:MM:SS)");
  sweep_cmd->add_option("--collect", sweep.collect_dir,
                        "Only collect a sweep folder's results into sweep.csv");

  quern::cli::RehabOptions rehab;
  CLI::App* rehab_cmd = app.add_subcommand(
      "rehab", "Find restoration parameters that restore a target load distribution (NLopt)");
  rehab_cmd->add_option("study", rehab.study, "Rehabilitation study YAML")->required();
  rehab_cmd->add_option("--out,-o", rehab.out_dir,
                        "Folder for the evaluations, rehab.json and rehab_path.csv");

  quern::cli::GenerateOptions gen;
  CLI::App* gen_cmd = app.add_subcommand("generate", "Write a generated jaw's parts as mesh files");
  gen_cmd->add_option("generator", gen.generator, "Generator name (goat_jaw, human_jaw)")
      ->required();
  gen_cmd->add_option("--recipe", gen.recipe, "Recipe YAML (default: the generator's in assets/)");
  gen_cmd->add_option("--edge-mm", gen.edge_mm, "Mesh spacing in mm (default: the recipe's)")
      ->check(CLI::PositiveNumber);
  gen_cmd->add_option("--out,-o", gen.out_dir, "Output folder")->required();
  gen_cmd->add_option("--format", gen.format, "stl, obj or ply")
      ->check(CLI::IsMember({"stl", "obj", "ply"}));

  // A mistyped subcommand: name the nearest one (CLI11 alone says only "not expected").
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      const std::string near = quern::cli::closestName(argv[1], names);
      std::fprintf(stderr, "quern: error: unknown subcommand '%s'%s (quern --help lists them)\n",
                   argv[1], near.empty() ? "" : ("; did you mean '" + near + "'?").c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2, as the README says (CLI11's own
    // codes, 105 to 114, tell a script nothing it can rely on).
    return app.exit(e) == 0 ? 0 : 2;
  }
  quern::generators::registerProjectGenerators();
  // The commands that run cases stop cleanly on Ctrl-C and SIGTERM and keep what they computed.
  if (*run_cmd || *compare_cmd || *sweep_cmd || *rehab_cmd) quern::cli::installInterruptHandlers();
  try {
    if (*run_cmd) return quern::cli::runCommand(run);
    if (*info_cmd) return quern::cli::infoCommand(info);
    if (*plot_cmd) return quern::cli::plotCommand(plot);
    if (*report_cmd) return quern::cli::reportCommand(report);
    if (*gen_cmd) return quern::cli::generateCommand(gen);
    if (*compare_cmd) return quern::cli::compareCommand(compare);
    if (*sweep_cmd) return quern::cli::sweepCommand(sweep);
    if (*rehab_cmd) return quern::cli::rehabCommand(rehab);
  } catch (const quern::InputError& e) {
    std::fprintf(stderr, "quern: error: %s\n", e.what());
    return 2;
  } catch (const quern::ScenarioError& e) {  // from the public API (quern run)
    std::fprintf(stderr, "quern: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quern: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
