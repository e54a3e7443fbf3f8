// Studies made of many cases of one base scenario: parameter sweeps (grid or list) and the
// rehabilitation optimiser's free parameters, read from YAML with the same strictness as a
// scenario (unknown keys, units, ranges: errors naming file, key and line).
//
//   name: goat_rda_offset
//   case: ../scenarios/goat_rda_lowered_4mm.yaml    # the base scenario of every case
//   parameters:
//     lift_mm: [0, 0.5, 1.0]                        # sweep: a list ...
//     mu: {from: 0, to: 0.1, step: 0.05}            # ... or a range
//     orientation: [vertical, incisor_axis]         # ... or words, substituted as written
//   mode: grid                                      # grid (every combination) or zip (in step)
//   plot_regions: [T31, T32]                        # the regions the plots draw (default: main)
//   changes:                                        # derived-scenario keys, ${parameter}
//   placeholders
//     edits: [{move: {jaw: lower, region: RDA, translate_mm: [0, "${lift_mm}", 0]}}]
//     contact: {friction: {mu: "${mu}"}}
#pragma once

#include <string>
#include <vector>

#include "engine/io/case_template.h"

namespace quern::io {

struct SweepStudy {
  std::string file;
  std::string name;
  CaseTemplate cases;
  std::vector<std::string> parameter_names;
  std::vector<std::vector<ParameterValue>> parameter_values;  // per parameter
  bool grid = true;
  std::vector<std::string> plot_regions;  // the regions the sweep's plots draw (empty: the main)
  // The cases in order: grid varies the last parameter fastest.
  std::vector<ParameterValues> combinations() const;
};

SweepStudy loadSweepStudy(const std::string& path);

struct RehabParameter {
  std::string name;
  double initial = 0, lower = 0, upper = 0;
  double step = 0;  // the optimiser's first step (0: a quarter of the range, or 1)
};

// Regions (or teeth) whose shares must agree within a tolerance, e.g. left and right joints
// balanced within 5 %: the residual is the spread of their shares (largest minus smallest, in
// percentage points) beyond `within_pct`, at every compared phase.
struct BalanceTarget {
  std::vector<std::string> regions;  // at least two
  double within_pct = 0;
  int line = -1;  // in the study file, for messages
};

// The target a rehabilitation must restore: a healthy scenario's shares (or a run folder's), or
// explicit shares and balances; compared per phase and region (teeth when `teeth` is set).
struct RehabTarget {
  std::string scenario;  // run first ...
  YAML::Node changes;    // ... with these (non-parametric) changes, e.g. the study's resolution
  std::string run_dir;   // or read
  std::map<std::string, double> shares;  // or given: region -> vertical share %, at every phase
  std::vector<BalanceTarget> balance;    // and (or only) balanced groups
  int shares_line = -1;                  // of `shares` in the study file, for messages
  std::vector<std::string> phases;       // empty: all phases of the case
  std::vector<std::string> regions;      // empty: every region
  bool teeth = false;                    // compare per-tooth shares (the virtual T-Scan) instead
};

struct RehabStudy {
  std::string file;
  std::string name;
  CaseTemplate cases;
  std::vector<RehabParameter> parameters;
  RehabTarget target;
  // NLopt's derivative-free optimisers: local bobyqa, cobyla, neldermead, sbplx; global direct
  // (DIRECT-L, deterministic, within the bounds), which `polish` (a local one) then refines.
  std::string algorithm = "bobyqa";
  std::string polish;         // after a global search: the local optimiser that refines
  double global_share = 0.6;  // the part of the evaluations the global search may take
  int max_evaluations = 100;
  double x_tolerance = 1e-3;  // in the parameters' own units
  double f_tolerance = 1e-6;  // on the residual
};

RehabStudy loadRehabStudy(const std::string& path);

}  // namespace quern::io
