// The quern command line: one function per subcommand.
#pragma once

#include <string>
#include <vector>

namespace quern::cli {

struct RunOptions {
  std::string scenario;
  std::string out_dir;
  int threads = 0;        // 0: all cores
  bool quiet = false;
};
int runCommand(const RunOptions& options);

int infoCommand(const std::string& scenario);

struct PlotOptions {
  std::string run_dir;
  std::string out_dir;
  std::string times;
};
int plotCommand(const PlotOptions& options);

struct GenerateOptions {
  std::string generator = "goat_jaw";
  std::string recipe;
  double edge_mm = 0;     // 0: the recipe's
  std::string out_dir;
  std::string format = "stl";
};
int generateCommand(const GenerateOptions& options);

}  // namespace quern::cli
