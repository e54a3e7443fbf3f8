#include "engine/io/study.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/core/error.h"
#include "engine/io/yaml_fields.h"

namespace quern::io {

namespace fs = std::filesystem;

namespace {

CaseTemplate readCases(YamlMap& root, const std::string& file) {
  CaseTemplate t;
  t.file = file;
  t.dir = fs::path(file).parent_path().string();
  t.case_file = resolvePath(root.requiredString("case"), t.dir);
  if (!fs::exists(t.case_file)) throw root.error("case", "scenario not found: " + t.case_file);
  if (auto changes = root.node("changes")) {
    if (!changes->IsMap()) throw root.error("changes", "expected a map of scenario keys");
    t.changes = *changes;
    std::ifstream in(file);
    t.source_yaml.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return t;
}

}  // namespace

std::vector<ParameterValues> SweepStudy::combinations() const {
  std::vector<ParameterValues> out;
  if (parameter_names.empty()) return {ParameterValues{}};
  if (!grid) {
    for (std::size_t k = 0; k < parameter_values.front().size(); ++k) {
      ParameterValues v;
      for (std::size_t p = 0; p < parameter_names.size(); ++p)
        v[parameter_names[p]] = parameter_values[p][k];
      out.push_back(v);
    }
    return out;
  }
  std::vector<std::size_t> index(parameter_names.size(), 0);
  while (true) {
    ParameterValues v;
    for (std::size_t p = 0; p < parameter_names.size(); ++p)
      v[parameter_names[p]] = parameter_values[p][index[p]];
    out.push_back(v);
    std::size_t p = parameter_names.size();
    while (p > 0) {
      --p;
      if (++index[p] < parameter_values[p].size()) break;
      index[p] = 0;
      if (p == 0) return out;
    }
  }
}

SweepStudy loadSweepStudy(const std::string& path) {
  SweepStudy s;
  s.file = fs::absolute(path).lexically_normal().string();
  YamlMap root(loadYamlFile(s.file, "study file"), s.file);
  s.name = root.string("name", fs::path(s.file).stem().string());
  s.cases = readCases(root, s.file);
  s.grid = root.choice("mode", {"grid", "zip"}, "grid") == "grid";
  s.plot_regions = root.stringList("plot_regions");
  if (auto params = root.map("parameters")) {
    for (const auto& kv : params->raw()) {
      const std::string name = kv.first.as<std::string>();
      std::vector<ParameterValue> values;
      const YAML::Node n = *params->node(name);
      if (n.IsSequence()) {
        // All numbers, or all words (a choice of a scenario key).
        for (const auto& v : n) {
          if (!v.IsScalar()) throw params->error(name, "expected numbers or words");
          double x = 0;
          if (YAML::convert<double>::decode(v, x))
            values.emplace_back(x);
          else
            values.emplace_back(v.Scalar());
        }
        for (const ParameterValue& v : values)
          if (v.isWord() != values.front().isWord())
            throw params->error(name, "expected numbers or words, not both");
      } else if (n.IsMap()) {
        YamlMap r(n, s.file, "parameters." + name);
        const double from = r.number("from", 0.0), to = r.number("to", 0.0),
                     step = r.number("step", 1.0, Range::positive());
        r.rejectUnknown();
        if (to < from) throw r.error("to", "must not be below 'from'");
        const long count = std::lround(std::floor((to - from) / step + 1e-9)) + 1;
        for (long k = 0; k < count; ++k) values.push_back(from + static_cast<double>(k) * step);
      } else {
        throw params->error(name, "expected a list of values or {from, to, step}");
      }
      if (values.empty()) throw params->error(name, "has no values");
      s.parameter_names.push_back(name);
      s.parameter_values.push_back(values);
    }
  }
  if (!s.grid)
    for (const auto& v : s.parameter_values)
      if (v.size() != s.parameter_values.front().size())
        throw root.error("mode", "zip needs every parameter to have as many values");
  root.rejectUnknown();
  // A typo in a placeholder is found now, not after the first case ran.
  ParameterValues probe;
  for (std::size_t p = 0; p < s.parameter_names.size(); ++p)
    probe[s.parameter_names[p]] = s.parameter_values[p].front();
  substitute(s.cases, probe);
  return s;
}

namespace {

// What the case should match: a scenario's or a run's shares, or shares and balances given.
RehabTarget readRehabTarget(YamlMap& target, const std::string& dir) {
  RehabTarget t;
  if (auto sc = target.string("scenario")) t.scenario = resolvePath(*sc, dir);
  if (auto tc = target.node("changes")) t.changes = *tc;
  if (auto run = target.string("run")) t.run_dir = resolvePath(*run, dir);
  if (auto shares = target.map("shares")) {
    t.shares_line = shares->line();
    for (const auto& kv : shares->raw())
      t.shares[kv.first.as<std::string>()] = shares->number(kv.first.as<std::string>(), 0.0);
    shares->rejectUnknown();
  }
  for (YamlMap b : target.mapList("balance")) {
    BalanceTarget group;
    group.line = b.line();
    group.regions = b.stringList("regions");
    if (group.regions.size() < 2) throw b.error("regions", "a balance needs at least two regions");
    group.within_pct = b.number("within_pct", 0.0, Range::closed(0.0, 100.0));
    b.rejectUnknown();
    t.balance.push_back(group);
  }
  t.phases = target.stringList("phases");
  t.regions = target.stringList("regions");
  t.teeth = target.boolean("teeth", false);
  const bool given = !t.shares.empty() || !t.balance.empty();
  const int sources = !t.scenario.empty() + !t.run_dir.empty() + given;
  if (sources != 1)
    throw target.error("", "give exactly one of scenario, run or shares and/or balance");
  target.rejectUnknown();
  return t;
}

void readOptimizer(YamlMap& opt, RehabStudy& s) {
  s.algorithm =
      opt.choice("algorithm", {"bobyqa", "cobyla", "neldermead", "sbplx", "direct"}, s.algorithm);
  s.polish = opt.choice("polish", {"", "bobyqa", "cobyla", "neldermead", "sbplx"}, s.polish);
  s.global_share = opt.number("global_share", s.global_share, {0.0, 1.0, false});
  if (!s.polish.empty() && s.algorithm != "direct")
    throw opt.error("polish", "a polish follows a global search: it needs algorithm: direct");
  if (s.algorithm == "direct")
    for (const RehabParameter& p : s.parameters)
      if (!std::isfinite(p.lower) || !std::isfinite(p.upper))
        throw opt.error("algorithm",
                        "direct searches within the bounds: give every parameter lower and upper");
  s.max_evaluations =
      static_cast<int>(opt.integer("max_evaluations", s.max_evaluations, Range::positive()));
  s.x_tolerance = opt.number("x_tolerance", s.x_tolerance, Range::positive());
  s.f_tolerance = opt.number("f_tolerance", s.f_tolerance, Range::positive());
  opt.rejectUnknown();
}

}  // namespace

RehabStudy loadRehabStudy(const std::string& path) {
  RehabStudy s;
  s.file = fs::absolute(path).lexically_normal().string();
  YamlMap root(loadYamlFile(s.file, "study file"), s.file);
  s.name = root.string("name", fs::path(s.file).stem().string());
  s.cases = readCases(root, s.file);
  for (YamlMap p : root.mapList("parameters")) {
    RehabParameter q;
    q.name = p.requiredString("name");
    q.initial = p.number("initial", 0.0);
    q.lower = p.number("lower", -std::numeric_limits<double>::infinity());
    q.upper = p.number("upper", std::numeric_limits<double>::infinity());
    q.step = p.number("step", 0.0, Range::nonNegative());
    if (!(q.lower <= q.initial && q.initial <= q.upper))
      throw p.error("initial", "must lie within [lower, upper]");
    p.rejectUnknown();
    s.parameters.push_back(q);
  }
  if (s.parameters.empty())
    throw root.error("", "a rehabilitation needs at least one free parameter");
  auto target = root.map("target");
  if (!target) throw root.error("", "missing 'target'");
  s.target = readRehabTarget(*target, s.cases.dir);
  if (auto opt = root.map("optimizer")) readOptimizer(*opt, s);
  root.rejectUnknown();
  ParameterValues probe;
  for (const RehabParameter& p : s.parameters) probe[p.name] = p.initial;
  substitute(s.cases, probe);
  return s;
}

}  // namespace quern::io
