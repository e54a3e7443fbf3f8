// quern compare: cases side by side, phase by phase (the goat seed's healthy vs displaced-arch
// comparison, and rehabilitation cases generally).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/analysis/occlusion_report.h"
#include "engine/core/error.h"
#include "engine/io/run_folder.h"
#include "tools/quern/commands.h"

namespace quern::cli {

namespace fs = std::filesystem;

namespace {

// The first output time at which the contact carries half of the clench force, and which regions
// carry load then (contact zones "at first").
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
  FirstLoad f;
  for (std::size_t k = 0; k < run.times_s.size(); ++k) {
    double total = 0;
    for (const std::string& r : zones)
      if (!isUpperTooth(r)) total += run.force_series.at(r)[k];
    if (total < 0.5) continue;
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
      std::printf("running %s into %s\n", arg.c_str(), dir.c_str());
      if (const int rc = runCommand(run); rc != 0) return rc;
    }
    runs.push_back(io::readRunFolder(dir));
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
  md << "# Comparison\n\n| case | folder | clench |\n|---|---|---|\n";
  for (const io::RunFolder& r : runs) {
    j["cases"].push_back(
        {{"name", r.name}, {"dir", r.dir}, {"clench_N", r.clench_N}, {"completed", r.completed}});
    md << "| " << r.name << " | " << r.dir << " | " << r.clench_N << " N |\n";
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

  for (const io::PhaseResult& phase : ref.phases) {
    std::printf(
        "\nPhase %s (shares of the vertical contact force; shifts of the action points against "
        "%s)\n",
        phase.name.c_str(), ref.name.c_str());
    md << "\n## Phase " << phase.name << "\n\n| region |";
    for (const io::RunFolder& r : runs) md << " " << r.name << " share % | " << r.name << " F_N |";
    for (std::size_t k = 1; k < runs.size(); ++k) md << " shift vs " << ref.name << " mm |";
    md << "\n|---|";
    for (std::size_t k = 0; k < 2 * runs.size() + runs.size() - 1; ++k) md << "---|";
    md << "\n";
    std::printf("  %-10s", "region");
    for (const io::RunFolder& r : runs) std::printf(" %14.14s", r.name.c_str());
    for (std::size_t k = 1; k < runs.size(); ++k) std::printf(" %10s", "shift_mm");
    std::printf("\n");
    for (const std::string& region : ref.regions) {
      md << "| " << region << " |";
      std::printf("  %-10s", region.c_str());
      nlohmann::json jr;
      const io::RegionAtPhase* a =
          phase.regions.count(region) ? &phase.regions.at(region) : nullptr;
      for (const io::RunFolder& r : runs) {
        const io::PhaseResult* p = r.phase(phase.name);
        const io::RegionAtPhase* x =
            p && p->regions.count(region) ? &p->regions.at(region) : nullptr;
        const double share = x ? x->vertical_share_pct : 0.0, force = x ? x->F_N.norm() : 0.0;
        jr[r.name] = {{"vertical_share_pct", share},
                      {"F_N", force},
                      {"contact_nodes", x ? x->contact_nodes : 0}};
        if (x && x->action_point_mm)
          jr[r.name]["action_point_mm"] = {x->action_point_mm->x(), x->action_point_mm->y(),
                                           x->action_point_mm->z()};
        std::printf(" %14.1f", share);
        char cell[64];
        std::snprintf(cell, sizeof cell, " %.1f | %.1f |", share, force);
        md << cell;
      }
      for (std::size_t k = 1; k < runs.size(); ++k) {
        const io::PhaseResult* p = runs[k].phase(phase.name);
        const io::RegionAtPhase* b =
            p && p->regions.count(region) ? &p->regions.at(region) : nullptr;
        if (a && b && a->action_point_mm && b->action_point_mm) {
          const double shift = (*b->action_point_mm - *a->action_point_mm).norm();
          jr["shift_mm"][runs[k].name] = shift;
          std::printf(" %10.2f", shift);
          char cell[32];
          std::snprintf(cell, sizeof cell, " %.2f |", shift);
          md << cell;
        } else {
          std::printf(" %10s", "-");
          md << " - |";
        }
      }
      std::printf("\n");
      md << "\n";
      j["phases"][phase.name][region] = jr;
    }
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
  std::ofstream(fs::path(options.out_dir) / "compare.json") << j.dump(2) << "\n";
  std::ofstream(fs::path(options.out_dir) / "compare.md") << md.str();
  std::printf("\nWrote %s/compare.json and compare.md\n", options.out_dir.c_str());

  // Overlaid Figs 5 and 6, when the plotting tool is there.
  PlotOptions plot;
  plot.out_dir = options.out_dir;
  for (const io::RunFolder& r : runs) plot.compare.push_back(r.dir);
  return plotCommand(plot);
}

}  // namespace quern::cli
