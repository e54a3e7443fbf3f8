#include "engine/io/run_folder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/io/csv_table.h"

namespace quern::io {

namespace fs = std::filesystem;

namespace {

Vec3 vec(const nlohmann::json& j) {
  return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

std::optional<PhasePeak> peak(const nlohmann::json& j, const char* teeth_key) {
  if (!j.is_object()) return std::nullopt;
  PhasePeak p;
  p.max_pct = j.at("max_pct").get<double>();
  p.time_s = j.at("time_s").get<double>();
  if (teeth_key && j.contains(teeth_key)) p.teeth = j.at(teeth_key).get<std::vector<int>>();
  return p;
}

void readMaxima(const nlohmann::json& m, PhaseResult& phase) {
  phase.max_balancing_side =
      peak(m.value("balancing_side_pct", nlohmann::json()), "balancing_contacts");
  phase.max_interference = peak(m.value("interference_pct", nlohmann::json()), "interfering_teeth");
  if (m.contains("regions"))
    for (const auto& [name, r] : m.at("regions").items())
      if (const std::optional<PhasePeak> p = peak(r, nullptr)) phase.max_share[name] = *p;
}

RegionAtPhase regionAtPhase(const nlohmann::json& r) {
  RegionAtPhase rp;
  rp.vertical_share_pct = r.at("vertical_share_pct").get<double>();
  const nlohmann::json& ratio = r.at("F_over_clench");  // null: no clench springs
  rp.F_over_clench =
      ratio.is_number() ? ratio.get<double>() : std::numeric_limits<double>::quiet_NaN();
  rp.F_N = vec(r.at("F_N"));
  rp.contact_nodes = r.at("contact_nodes").get<int>();
  if (r.contains("action_point_mm")) rp.action_point_mm = vec(r.at("action_point_mm"));
  if (r.contains("centroid_mm")) rp.centroid_mm = vec(r.at("centroid_mm"));
  if (r.contains("pierce_mm")) rp.pierce_mm = vec(r.at("pierce_mm"));
  return rp;
}

void readSummary(RunFolder& run, const std::string& path) {
  std::ifstream in(path);
  std::error_code ec;
  if (!in || !fs::is_regular_file(path, ec))
    throw InputError(path, "", -1,
                     "not a run folder: summary.json is missing (run the scenario first)");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    run.name = j.at("scenario").at("name").get<std::string>();
    run.clench_N = j.at("clench").at("total_N").get<double>();
    run.completed = j.value("completed", true);
    run.status = j.value("status", run.completed ? "completed" : "failed");
    run.stopped_by = j.value("stopped_by", "");
    run.failure = j.value("failure", "");
    if (j.contains("run")) run.simulated_s = j.at("run").value("simulated_s", 0.0);
    for (const auto& r : j.at("model").at("regions")) run.regions.push_back(r.get<std::string>());
    for (const auto& p : j.at("phases")) {
      PhaseResult phase;
      phase.name = p.at("name").get<std::string>();
      phase.end_s = p.at("end_s").get<double>();
      phase.reached = p.value("reached", true);
      if (phase.reached && p.contains("regions"))
        for (const auto& [name, r] : p.at("regions").items())
          phase.regions[name] = regionAtPhase(r);
      if (phase.reached && p.contains("teeth"))
        for (const auto& [name, t] : p.at("teeth").items())
          phase.tooth_share_pct[name] = t.at("share_pct").get<double>();
      if (phase.reached && p.contains("maxima")) readMaxima(p.at("maxima"), phase);
      run.phases.push_back(phase);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "", -1, std::string("malformed: ") + e.what());
  }
}

// The time series of resultants.csv; an incomplete run's last output time may be short of some
// regions (or cut mid-line), and is dropped then.
void readResultants(RunFolder& run, const std::string& path) {
  const CsvTable csv = readCsvTable(path, run.completed ? CutLastLine::kKeep : CutLastLine::kDrop);
  const std::size_t c_time = csv.column("time_s"), c_region = csv.column("region"),
                    c_share = csv.column("vertical_share_pct"),
                    c_nodes = csv.column("contact_nodes"), c_Fx = csv.column("Fx_N"),
                    c_Fy = csv.column("Fy_N"), c_Fz = csv.column("Fz_N");
  std::size_t rows = csv.rows.size();
  if (!run.completed) {
    std::size_t whole = 0;  // rows up to the end of the last output time with every region
    for (std::size_t k = 0, per_time = 0; k < csv.rows.size(); ++k) {
      if (k > 0 && csv.rows[k].fields[c_time] != csv.rows[k - 1].fields[c_time]) per_time = 0;
      if (++per_time == run.regions.size()) whole = k + 1;
    }
    rows = whole;
  }
  std::map<std::string, int> last_nodes;
  for (std::size_t k = 0; k < rows; ++k) {
    const CsvTable::Row& row = csv.rows[k];
    const double t = csv.number(row, c_time);
    const std::string& region = row.fields[c_region];
    const int nodes = static_cast<int>(csv.integer(row, c_nodes));
    if (run.times_s.empty() || run.times_s.back() != t) run.times_s.push_back(t);
    run.share_series[region].push_back(csv.number(row, c_share));
    run.nodes_series[region].push_back(nodes);
    run.force_series[region].push_back(
        std::hypot(csv.number(row, c_Fx), csv.number(row, c_Fy), csv.number(row, c_Fz)));
    ContactHistory& h = run.contact[region];
    auto it = last_nodes.find(region);
    if (it == last_nodes.end()) {
      h.in_contact_at_start = nodes > 0;
    } else {
      if (it->second == 0 && nodes > 0) h.gained_s.push_back(t);
      if (it->second > 0 && nodes == 0) h.lost_s.push_back(t);
    }
    last_nodes[region] = nodes;
  }
  // Every region at every output time: compare reads the series by time index.
  for (const std::string& region : run.regions)
    if (run.share_series[region].size() != run.times_s.size())
      throw InputError(path, "region", -1,
                       "region '" + region + "' has " +
                           std::to_string(run.share_series[region].size()) + " rows for " +
                           std::to_string(run.times_s.size()) + " output times");
}

}  // namespace

const PhaseResult* RunFolder::phase(const std::string& phase_name) const {
  for (const PhaseResult& p : phases)
    if (p.name == phase_name) return &p;
  return nullptr;
}

RunFolder readRunFolder(const std::string& dir) {
  RunFolder run;
  run.dir = dir;
  readSummary(run, (fs::path(dir) / "summary.json").string());
  readResultants(run, (fs::path(dir) / "resultants.csv").string());
  return run;
}

std::string incompleteReason(const RunFolder& run) {
  if (run.completed) return "";
  char t[64];
  std::snprintf(t, sizeof t, "t = %.4g s", run.simulated_s);
  if (run.status == "stopped") return "stopped by " + run.stopped_by + " at " + t;
  if (run.status == "failed") return "failed at " + std::string(t) + ": " + run.failure;
  return "did not finish (killed, or still running; the results end at the last output time)";
}

}  // namespace quern::io
