// quern report DIR: one self-contained report.html for a run, compare or sweep folder, written
// by the plotting package (tools/plot/quern_plot/report.py).
#include <filesystem>

#include "engine/core/error.h"
#include "tools/quern/commands.h"
#include "tools/quern/python_package.h"

namespace quern::cli {

int reportCommand(const ReportOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(options.dir))
    throw InputError(options.dir, "", -1, "not a folder (give a run, compare or sweep folder)");
  // `quern run` writes summary.json when the run starts (status "running"), so an interrupted
  // run folder has one and is reported as incomplete; a folder without any of the three is none.
  const bool known = fs::exists(fs::path(options.dir) / "summary.json") ||
                     fs::exists(fs::path(options.dir) / "compare.json") ||
                     fs::exists(fs::path(options.dir) / "sweep.json");
  if (!known)
    throw InputError(options.dir, "", -1,
                     "no summary.json (a run folder), compare.json (a compare folder) or "
                     "sweep.json (a sweep folder): nothing to report");
  std::vector<std::string> args{"--report", options.dir};
  if (!options.out_dir.empty()) args.insert(args.end(), {"--out", options.out_dir});
  return runPlotPackage(args);
}

}  // namespace quern::cli
