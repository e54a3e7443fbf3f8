// Reading back what `quern run` wrote: the phases of summary.json and the time series of
// resultants.csv. Used by compare, sweep and rehab, which work on run folders, and which mark a
// run that did not complete as such rather than pass it off as finished.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/types.h"

namespace quern::io {

struct RegionAtPhase {
  double vertical_share_pct = 0;
  double F_over_clench = 0;
  Vec3 F_N = Vec3::Zero();
  std::optional<Vec3> action_point_mm, centroid_mm, pierce_mm;
  int contact_nodes = 0;
};

// The largest value over a phase's outputs and the first time it was reached (summary.json
// phases[].maxima), with the teeth involved then (balancing contacts, interfering teeth).
struct PhasePeak {
  double max_pct = 0;
  double time_s = -1;
  std::vector<int> teeth;
};

struct PhaseResult {
  std::string name;
  double end_s = 0;
  bool reached = true;  // false: the run stopped before this phase's end (no results then)
  std::map<std::string, RegionAtPhase> regions;
  std::map<std::string, double> tooth_share_pct;  // T36 -> share, when the model has teeth
  // Over the phase's excursion outputs; absent without one (or from an older run folder).
  std::optional<PhasePeak> max_balancing_side, max_interference;
  std::map<std::string, PhasePeak> max_share;  // per region
};

// One region's contact history: the times at which it gains and loses contact.
struct ContactHistory {
  std::vector<double> gained_s, lost_s;
  bool in_contact_at_start = false;
};

struct RunFolder {
  std::string dir;
  std::string name;  // the scenario's
  double clench_N = 0;
  bool completed = true;
  // summary.json's status: "completed"; "stopped" (by `stopped_by`, a signal), "failed" (for
  // `failure`) or "running" (the run is under way, or was killed before it could say).
  std::string status = "completed";
  std::string stopped_by, failure;
  double simulated_s = 0;            // the time the run reached
  std::vector<std::string> regions;  // in output order
  std::vector<PhaseResult> phases;
  std::map<std::string, ContactHistory> contact;
  std::vector<double> times_s;
  // region -> per output time: vertical share, contact nodes
  std::map<std::string, std::vector<double>> share_series;
  std::map<std::string, std::vector<int>> nodes_series;
  std::map<std::string, std::vector<double>> force_series;  // |F| (unit: N)
  const PhaseResult* phase(const std::string& name) const;
};

// Throws InputError naming the file when a run folder's outputs are missing or malformed. An
// incomplete run's resultants.csv is read up to its last whole output time (a power loss may
// have cut its last line).
RunFolder readRunFolder(const std::string& dir);

// "stopped by SIGINT at t = 0.158 s", "failed at t = ...: why", "did not finish (killed, or still
// running) ...": for warnings and reports; empty for a completed run.
std::string incompleteReason(const RunFolder& run);

}  // namespace quern::io
