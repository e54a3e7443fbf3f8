// quern compare: cases side by side, phase by phase (the goat seed's healthy vs displaced-arch
// comparison, and rehabilitation cases generally).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "engine/core/error.h"
#include "engine/geometry/tooth_numbering.h"
#include "engine/io/atomic_file.h"
#include "engine/io/run_folder.h"
#include "engine/io/scenario_json.h"
#include "tools/quern/commands.h"
#include "tools/quern/compare_findings.h"

namespace quern::cli {

namespace fs = std::filesystem;

namespace {

// The first output time at which the contact carries half of the clench force (without clench
// springs, half of its own peak: a muscle-driven run), and which regions carry load then (contact
// zones "at first").
struct FirstLoad {
  double time_s = -1;
  std::vector<std::string> zones;
};

// Regions that are unions of others (LDA of teeth, "molars", ...) would count twice as zones; the
// zones are the regions whose contact is their own. The load counts each contact once: over the
// lower teeth (an upper tooth carries the same contacts as its antagonists) and the joints.
bool isTooth(const std::string& r) {
  return toothNumber(r).has_value();
}
bool isUpperTooth(const std::string& r) {
  return isTooth(r) && toothJaw(*toothNumber(r)) == Jaw::kUpper;
}

FirstLoad firstLoad(const io::RunFolder& run, const std::vector<std::string>& zones) {
  std::vector<double> total(run.times_s.size(), 0.0);  // each contact once (N)
  for (std::size_t k = 0; k < total.size(); ++k)
    for (const std::string& r : zones)
      if (!isUpperTooth(r)) total[k] += run.force_series.at(r)[k];
  const double peak_N = total.empty() ? 0.0 : *std::max_element(total.begin(), total.end());
  const double half_N = 0.5 * (run.clench_N > 0 ? run.clench_N : peak_N);
  FirstLoad f;
  for (std::size_t k = 0; k < total.size(); ++k) {
    if (total[k] < half_N || total[k] <= 0) continue;
    f.time_s = run.times_s[k];
    for (const std::string& r : zones)
      if (run.nodes_series.at(r)[k] > 0) f.zones.push_back(r);
    break;
  }
  return f;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "none" : s;
}

bool hasRegion(const io::RunFolder& run, const std::string& region) {
  return std::find(run.regions.begin(), run.regions.end(), region) != run.regions.end();
}

// Every case's regions, so that a region the reference lacks (a tooth it has removed) still gets
// a row: the reference's order, then the others' new regions; a new tooth goes before the first
// tooth of higher FDI number, so the teeth stay in the order the runs write them.
std::vector<std::string> allRegions(const std::vector<io::RunFolder>& runs) {
  std::vector<std::string> all = runs.front().regions;
  for (const io::RunFolder& run : runs)
    for (const std::string& r : run.regions) {
      if (std::find(all.begin(), all.end(), r) != all.end()) continue;
      auto at = all.end();
      if (const std::optional<int> n = toothNumber(r)) {
        auto last_tooth = all.end();
        for (auto it = all.begin(); it != all.end(); ++it) {
          const std::optional<int> m = toothNumber(*it);
          if (!m) continue;
          last_tooth = it;
          if (*m > *n) {
            at = it;
            break;
          }
        }
        if (at == all.end() && last_tooth != all.end()) at = last_tooth + 1;
      }
      all.insert(at, r);
    }
  return all;
}

// A case's region at a phase end; null when the case lacks the region or the phase.
const io::RegionAtPhase* regionAt(const io::RunFolder& run, const std::string& phase,
                                  const std::string& region) {
  const io::PhaseResult* p = run.phase(phase);
  if (!p || !hasRegion(run, region) || !p->regions.count(region)) return nullptr;
  return &p->regions.at(region);
}

bool inContactAt(const io::RunFolder& run, const std::string& phase, const std::string& region) {
  const io::RegionAtPhase* x = regionAt(run, phase, region);
  return x && x->contact_nodes > 0;
}

// The first output time at which the region has contact nodes; none if never or absent.
std::optional<double> firstContact_s(const io::RunFolder& run, const std::string& region) {
  if (!hasRegion(run, region) || !run.nodes_series.count(region)) return std::nullopt;
  const std::vector<int>& nodes = run.nodes_series.at(region);
  for (std::size_t k = 0; k < nodes.size() && k < run.times_s.size(); ++k)
    if (nodes[k] > 0) return run.times_s[k];
  return std::nullopt;
}

// Two runs' output times of the same instant agree to resultants.csv's 10 significant digits,
// far below any output step.
constexpr double kSameOutputTime_s = 1e-9;

nlohmann::json orNull(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

std::string seconds(double t) {
  char s[32];
  std::snprintf(s, sizeof s, "%.4g s", t);
  return s;
}

}  // namespace

int compareCommand(const CompareOptions& options) {
  std::vector<io::RunFolder> runs;
  for (const std::string& arg : options.inputs) {
    std::string dir = arg;
    if (fs::path(arg).extension() == ".yaml" || fs::path(arg).extension() == ".yml") {
      dir = (fs::path(options.out_dir) / fs::path(arg).stem()).string();
      RunOptions run;
      run.scenario = arg;
      run.out_dir = dir;
      run.quiet = true;
      run.threads = options.threads;
      std::printf("running %s into %s\n", arg.c_str(), dir.c_str());
      if (const int rc = runCommand(run); rc != 0) return rc;
    }
    runs.push_back(io::readRunFolder(dir));
    // A run that stopped early is compared as far as it got, and said to be incomplete.
    if (!runs.back().completed)
      std::fprintf(stderr, "quern: warning: %s is an incomplete run: %s\n", dir.c_str(),
                   io::incompleteReason(runs.back()).c_str());
  }
  if (runs.size() < 2)
    throw InputError("", "compare", -1, "give at least two run folders or scenarios");
  const io::RunFolder& ref = runs.front();

  // Two cases of the same name (one scenario run twice, say) are told apart by a suffix.
  for (std::size_t k = 1; k < runs.size(); ++k) {
    int copies = 1;
    for (std::size_t i = 0; i < k; ++i)
      copies += runs[i].name == runs[k].name || runs[i].name.rfind(runs[k].name + "#", 0) == 0;
    if (copies > 1) runs[k].name += "#" + std::to_string(copies);
  }

  // Zones: with teeth, the teeth and the joints (the arches and groups are unions of teeth);
  // without, every region (the goat's LDA, RDA, LJ, RJ are labels of their own).
  auto zonesOf = [](const io::RunFolder& run) {
    std::vector<std::string> z;
    const bool teeth = std::any_of(run.regions.begin(), run.regions.end(), isTooth);
    for (const std::string& r : run.regions)
      if (!teeth || isTooth(r) || r == "LJ" || r == "RJ") z.push_back(r);
    return z;
  };

  nlohmann::json j;
  std::ostringstream md;
  md << "# Comparison\n\n| case | folder | clench | run |\n|---|---|---|---|\n";
  for (const io::RunFolder& r : runs) {
    j["cases"].push_back({{"name", r.name},
                          {"dir", r.dir},
                          {"clench_N", r.clench_N},
                          {"completed", r.completed},
                          {"status", r.status}});
    if (!r.completed) j["cases"].back()["incomplete"] = io::incompleteReason(r);
    md << "| " << r.name << " | " << r.dir << " | " << r.clench_N << " N | "
       << (r.completed ? "complete" : "**incomplete**: " + io::incompleteReason(r)) << " |\n";
  }

  std::printf("\nAt first (when the contacts carry half the clench force)\n");
  md << "\n## At first\n\n";
  for (const io::RunFolder& r : runs) {
    const FirstLoad f = firstLoad(r, zonesOf(r));
    j["first_load"][r.name] = {
        {"time_s", f.time_s}, {"zones", f.zones}, {"zone_count", f.zones.size()}};
    std::printf("  %-28s t = %.4f s: %zu contact zones (%s)\n", r.name.c_str(), f.time_s,
                f.zones.size(), joined(f.zones).c_str());
    md << "- **" << r.name << "**: at t = " << f.time_s << " s, " << f.zones.size()
       << " contact zones: " << joined(f.zones) << "\n";
  }

  md << "\n## Contact gained and lost\n\n";
  for (const io::RunFolder& r : runs)
    for (const std::string& region : r.regions) {
      const io::ContactHistory& h = r.contact.at(region);
      j["contact"][r.name][region] = {
          {"at_start", h.in_contact_at_start}, {"gained_s", h.gained_s}, {"lost_s", h.lost_s}};
      if (h.gained_s.empty() && h.lost_s.empty()) continue;
      md << "- " << r.name << ", " << region << ":";
      for (double t : h.gained_s) md << " gains at " << t << " s;";
      for (double t : h.lost_s) md << " loses at " << t << " s;";
      md << "\n";
    }

  const std::vector<std::string> regions = allRegions(runs);

  // Contact against the reference: which regions touch at each phase end in the case but not in
  // the reference (gains) or the other way round (loses), and whose first contact comes at
  // another time. A region a case lacks has no contact there.
  std::printf("\nContact against %s (at each phase end, and the first contact)\n",
              ref.name.c_str());
  md << "\n## Contact against " << ref.name << "\n\n";
  for (std::size_t k = 1; k < runs.size(); ++k) {
    const io::RunFolder& run = runs[k];
    nlohmann::json jc;
    std::vector<std::string> missing, extra;
    for (const std::string& region : regions) {
      if (hasRegion(ref, region) && !hasRegion(run, region)) missing.push_back(region);
      if (!hasRegion(ref, region) && hasRegion(run, region)) extra.push_back(region);
    }
    jc["missing_regions"] = missing;
    jc["extra_regions"] = extra;
    std::printf("  %s\n", run.name.c_str());
    md << "- **" << run.name << "**";
    if (!missing.empty()) md << " (without " << joined(missing) << ")";
    if (!extra.empty()) md << " (with " << joined(extra) << ", which " << ref.name << " lacks)";
    md << "\n";
    for (const io::PhaseResult& phase : ref.phases) {
      std::vector<std::string> gains, loses;
      for (const std::string& region : regions) {
        const bool in_ref = inContactAt(ref, phase.name, region),
                   in_case = inContactAt(run, phase.name, region);
        if (in_case && !in_ref) gains.push_back(region);
        if (in_ref && !in_case) loses.push_back(region);
      }
      jc["phases"][phase.name] = {{"gains", gains}, {"loses", loses}};
      std::string line = gains.empty() && loses.empty() ? "no change" : "";
      if (!gains.empty()) line += "gains " + joined(gains);
      if (!loses.empty()) line += (line.empty() ? "loses " : "; loses ") + joined(loses);
      std::printf("    %-22s %s\n", ("end of " + phase.name + ":").c_str(), line.c_str());
      md << "  - end of " << phase.name << ": " << line << "\n";
    }
    std::vector<std::string> first;
    for (const std::string& region : regions) {
      const std::optional<double> t_ref = firstContact_s(ref, region),
                                  t_case = firstContact_s(run, region);
      std::string change;
      if (t_case && !t_ref)
        change = "gains";
      else if (t_ref && !t_case)
        change = "loses";
      else if (t_ref && t_case && *t_case < *t_ref - kSameOutputTime_s)
        change = "earlier";
      else if (t_ref && t_case && *t_case > *t_ref + kSameOutputTime_s)
        change = "later";
      if (change.empty()) continue;
      jc["first_contact_s"][region] = {
          {"change", change}, {"reference_s", orNull(t_ref)}, {"case_s", orNull(t_case)}};
      std::string item = region + " " + change;
      if (t_case) item += " at " + seconds(*t_case);
      if (t_ref) item += (t_case ? " (reference " : " (reference from ") + seconds(*t_ref) + ")";
      first.push_back(item);
    }
    if (!jc.contains("first_contact_s")) jc["first_contact_s"] = nlohmann::json::object();
    std::printf("    %-22s %s\n",
                "first contact:", first.empty() ? "as in the reference" : joined(first).c_str());
    md << "  - first contact: " << (first.empty() ? "as in the reference" : joined(first)) << "\n";
    j["contact_vs_reference"][run.name] = jc;
  }

  for (const io::PhaseResult& phase : ref.phases) {
    std::printf(
        "\nPhase %s (shares %% of the vertical contact force; shifts against %s of the pierce "
        "point, p_shift_mm, and of the contact centroid, c_shift_mm; -: absent)\n",
        phase.name.c_str(), ref.name.c_str());
    md << "\n## Phase " << phase.name << "\n\n";
    for (const io::RunFolder& r : runs)
      if (const io::PhaseResult* p = r.phase(phase.name); p && !p->reached) {
        std::printf("  (%s did not reach the end of %s: its values are absent)\n", r.name.c_str(),
                    phase.name.c_str());
        md << "(" << r.name << " did not reach the end of this phase: its values are absent.)\n\n";
        j["not_reached"][phase.name].push_back(r.name);
      }
    md << "| region |";
    for (const io::RunFolder& r : runs)
      md << " " << r.name << " share % | " << r.name << " F_N | " << r.name << " F_xyz_N |";
    for (std::size_t k = 1; k < runs.size(); ++k)
      md << " " << runs[k].name << " pierce point shift mm | " << runs[k].name
         << " centroid shift mm |";
    md << "\n|---|";
    for (std::size_t k = 0; k < 3 * runs.size() + 2 * (runs.size() - 1); ++k) md << "---|";
    md << "\n";
    std::printf("  %-10s", "region");
    for (const io::RunFolder& r : runs) std::printf(" %14.14s", r.name.c_str());
    for (std::size_t k = 1; k < runs.size(); ++k)
      std::printf(" %10s %12s", "p_shift_mm", "c_shift_mm");
    std::printf("\n");
    for (const std::string& region : regions) {
      md << "| " << region << " |";
      std::printf("  %-10s", region.c_str());
      nlohmann::json jr;
      const io::RegionAtPhase* a = regionAt(ref, phase.name, region);
      for (const io::RunFolder& r : runs) {
        const io::RegionAtPhase* x = regionAt(r, phase.name, region);
        if (!x) {
          jr[r.name] = nullptr;
          std::printf(" %14s", "-");
          md << " - | - | - |";
          continue;
        }
        const double share = x->vertical_share_pct, force = x->F_N.norm();
        jr[r.name] = {{"vertical_share_pct", share},
                      {"F_N", force},
                      {"F_xyz_N", io::jsonVec(x->F_N)},
                      {"contact_nodes", x->contact_nodes}};
        if (x->action_point_mm) jr[r.name]["action_point_mm"] = io::jsonVec(*x->action_point_mm);
        if (x->centroid_mm) jr[r.name]["centroid_mm"] = io::jsonVec(*x->centroid_mm);
        std::printf(" %14.1f", share);
        char cell[160];
        std::snprintf(cell, sizeof cell, " %.1f | %.1f | %.1f, %.1f, %.1f |", share, force,
                      x->F_N.x(), x->F_N.y(), x->F_N.z());
        md << cell;
      }
      for (std::size_t k = 1; k < runs.size(); ++k) {
        const io::RegionAtPhase* b = regionAt(runs[k], phase.name, region);
        // The points at the contact: where the central axis pierces the region's surface, and
        // the force-weighted contact centroid. The seed's action point (of the central axis,
        // nearest the origin) goes to compare.json and, with its caveat, below the table.
        auto shift = [&](const std::optional<Vec3> io::RegionAtPhase::*point,
                         const char* key) -> std::optional<double> {
          if (!a || !b || !(a->*point) || !(b->*point)) return std::nullopt;
          const double d = (*(b->*point) - *(a->*point)).norm();
          jr[key][runs[k].name] = d;
          return d;
        };
        shift(&io::RegionAtPhase::action_point_mm, "shift_mm");
        const std::optional<double> pierce =
                                        shift(&io::RegionAtPhase::pierce_mm, "pierce_shift_mm"),
                                    cen =
                                        shift(&io::RegionAtPhase::centroid_mm, "centroid_shift_mm");
        // One column of the table and of the Markdown per shift; "-" where there is none.
        auto put = [&](const std::optional<double>& shift_mm, int width) {
          char cell[32];
          if (shift_mm)
            std::printf(" %*.2f", width, *shift_mm),
                std::snprintf(cell, sizeof cell, " %.2f |", *shift_mm);
          else
            std::printf(" %*s", width, "-"), std::snprintf(cell, sizeof cell, " - |");
          md << cell;
        };
        put(pierce, 10);
        put(cen, 12);
      }
      std::printf("\n");
      md << "\n";
      j["phases"][phase.name][region] = jr;
    }
    writeSeedActionPointShifts(runs, regions, phase.name, j["phases"][phase.name], md);
    writePhaseMaxima(runs, regions, phase.name, j["maxima"][phase.name], md);
    // Joint balance: the seed's "forces of approximately equal magnitude" in both joints.
    if (phase.regions.count("LJ") && phase.regions.count("RJ"))
      for (const io::RunFolder& r : runs) {
        const io::PhaseResult* p = r.phase(phase.name);
        if (!p || !p->regions.count("LJ") || !p->regions.count("RJ")) continue;
        const double lj = p->regions.at("LJ").F_N.norm(), rj = p->regions.at("RJ").F_N.norm();
        const double ratio = std::max(lj, rj) > 0 ? std::min(lj, rj) / std::max(lj, rj) : 0.0;
        j["joint_balance"][phase.name][r.name] = {{"LJ_N", lj}, {"RJ_N", rj}, {"ratio", ratio}};
        std::printf("  joints in %s: LJ %.1f N, RJ %.1f N (ratio %.2f)\n", r.name.c_str(), lj, rj,
                    ratio);
        md << "\nJoints in " << r.name << ": LJ " << lj << " N, RJ " << rj << " N (smaller/larger "
           << ratio << ").\n";
      }
  }

  fs::create_directories(options.out_dir);
  io::writeFileAtomically((fs::path(options.out_dir) / "compare.json").string(), j.dump(2) + "\n");
  io::writeFileAtomically((fs::path(options.out_dir) / "compare.md").string(), md.str());
  std::printf("\nWrote %s/compare.json and compare.md\n", options.out_dir.c_str());

  // Overlaid Figs 5 and 6, when the plotting tool is there.
  PlotOptions plot;
  plot.out_dir = options.out_dir;
  for (const io::RunFolder& r : runs) plot.compare.push_back(r.dir);
  return plotCommand(plot);
}

}  // namespace quern::cli
