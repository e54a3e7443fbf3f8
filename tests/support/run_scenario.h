// Runs a scenario file the way `quern run` does, into a folder, and reads its results back.
#pragma once

#include <omp.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "engine/io/model_builder.h"
#include "engine/io/run_recorder.h"
#include "tests/support/temp_dir.h"
#include "tools/generators/registry.h"

namespace quern::testing {

inline std::string sourcePath(const std::string& relative) {
  return (std::filesystem::path(QUERN_SOURCE_DIR) / relative).string();
}

struct RunResult {
  std::string dir;
  std::vector<io::PhaseSnapshot> phases;
  std::shared_ptr<io::BuiltModel> built;
  const Model& model() const { return built->model; }
  const io::PhaseSnapshot& phase(const std::string& name) const {
    for (const io::PhaseSnapshot& p : phases)
      if (p.name == name) return p;
    throw std::runtime_error("no phase " + name);
  }
};

// A region's result in a phase snapshot, and its share of the vertical contact force.
inline const RegionResult& region(const io::PhaseSnapshot& phase, const std::string& name) {
  for (const RegionResult& r : phase.regions)
    if (r.region == name) return r;
  throw std::runtime_error("no region " + name);
}
inline double share(const io::PhaseSnapshot& phase, const std::string& name) {
  return region(phase, name).vertical_share_pct;
}

// threads = 0 leaves OpenMP's default.
inline RunResult runScenario(const io::Scenario& scenario, const std::string& out_dir,
                             int threads = 0) {
  generators::registerProjectGenerators();
  const int saved = omp_get_max_threads();
  if (threads > 0) omp_set_num_threads(threads);
  auto built = std::make_shared<io::BuiltModel>(io::buildModel(scenario));
  io::RunRecorder recorder(*built, scenario, out_dir);
  Simulation sim(built->model, &recorder);
  io::runToEnd(sim, recorder);
  omp_set_num_threads(saved);
  return {out_dir, recorder.phases(), built};
}

inline RunResult runScenarioFile(const std::string& file, const std::string& out_dir,
                                 int threads = 0) {
  generators::registerProjectGenerators();
  return runScenario(io::loadScenario(file), out_dir, threads);
}

// resultants.csv as rows of column -> text.
inline std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream ls(line);
    std::string field;
    for (std::size_t i = 0; i < header.size(); ++i) {
      std::getline(ls, field, ',');
      row[header[i]] = field;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace quern::testing
