// The quern command line: one function per subcommand.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace quern::cli {

struct RunOptions {
  std::string scenario;
  std::string out_dir;
  int threads = 0;  // 0: the cores not busy (thread_count.h)
  bool quiet = false;
  bool overwrite = false;  // write into a folder that holds other files than an earlier run's
};
// 0; or 128 + the signal when SIGINT or SIGTERM stopped the run (tools/quern/interrupt.h).
int runCommand(const RunOptions& options);

struct InfoOptions {
  std::string scenario;
  bool json = false;  // only the effective scenario as JSON
};
int infoCommand(const InfoOptions& options);

struct PlotOptions {
  std::string run_dir;
  std::string out_dir;
  std::string times;
  std::string point;                 // pierce, centroid or seed (empty: the plot's default)
  std::vector<std::string> compare;  // run folders to overlay (quern compare)
  std::string sweep_dir;             // a sweep folder: shares against the swept parameters
};
int plotCommand(const PlotOptions& options);

struct ReportOptions {
  std::string dir;      // a run, compare or sweep folder
  std::string out_dir;  // where report.html goes (default: dir)
};
int reportCommand(const ReportOptions& options);

struct CompareOptions {
  std::vector<std::string> inputs;  // run folders, or scenarios to run first
  std::string out_dir = "runs/compare";
  int threads = 0;  // for the scenarios it runs (0: as quern run)
};
int compareCommand(const CompareOptions& options);

struct SweepOptions {
  std::string study;
  std::string out_dir;
  int jobs = 0;        // cases at a time (0: one per core)
  int threads = 0;     // threads per case (0: the cores shared among the jobs)
  bool slurm = false;  // submit a Slurm job array instead of running locally
  bool wait = false;   // with --slurm: wait for the array, then collect
  int slurm_cpus = 1;
  std::string slurm_partition, slurm_time;
  std::string collect_dir;  // only collect the results of a sweep folder
};
int sweepCommand(const SweepOptions& options);

struct RehabOptions {
  std::string study;
  std::string out_dir;
};
int rehabCommand(const RehabOptions& options);
// A functional-crown study (engine/io/functional_crown_study.h), which rehabCommand hands over.
int functionalCrownCommand(const std::string& study_file, const std::filesystem::path& out);

struct GenerateOptions {
  std::string generator = "goat_jaw";
  std::string recipe;
  double edge_mm = 0;  // 0: the recipe's
  std::string out_dir;
  std::string format = "stl";
};
int generateCommand(const GenerateOptions& options);

}  // namespace quern::cli
