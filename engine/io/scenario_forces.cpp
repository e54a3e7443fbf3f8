// Readers of `nodes`, `clench` and `loads` (engine/io/scenario_readers.h), and the load laws'
// resolution at the run's duration.
#include <algorithm>

#include "engine/io/scenario_readers.h"

namespace quern::io {

LoadLaw LawSettings::resolve(double duration_s) const {
  LoadLaw law;
  law.kind = kind;
  law.start_s = start.seconds(duration_s);
  law.value = value_N;
  law.t0_s = t0.seconds(duration_s);
  law.t1_s = t1.seconds(duration_s);
  if (kind == LoadLaw::Kind::kRamp && law.t1_s < law.t0_s)
    throw InputError(at.file, "", at.line,
                     "the ramp ends at " + std::to_string(law.t1_s) + " s, before it starts at " +
                         std::to_string(law.t0_s) + " s (t1 < t0)");
  law.v0 = from_N;
  law.v1 = to_N;
  law.amplitude = amplitude_N;
  law.frequency_Hz = frequency_Hz;
  law.phase_rad = phase_rad;
  law.offset = offset_N;
  for (double t : table_t) law.table_t_s.push_back(table_dimless ? t * duration_s : t);
  law.table_value = table_F_N;
  return law;
}

namespace {

void readTable(YamlMap& m, LawSettings& law, Dimension d, const std::string& values) {
  const auto dimless = m.quantityList("t_dimless", Dimension::kDimensionless);
  const auto seconds = m.quantityList("t", Dimension::kTime);
  if (dimless && seconds)
    throw m.error("t_dimless", "give the table times either as t_dimless or as t_s");
  if (!dimless && !seconds) throw m.error("", "a table needs its times as t_s or t_dimless");
  law.table_t = dimless ? *dimless : *seconds;
  law.table_dimless = dimless.has_value();
  const auto given = m.quantityList(values, d);
  const std::string key = d == Dimension::kForce ? m.givenKey(values, d) : values;
  if (!given)
    throw m.error(
        "", "a table needs its values as " + (d == Dimension::kForce ? values + "_N" : values));
  law.table_F_N = *given;
  if (law.table_t.size() != law.table_F_N.size() || law.table_t.empty())
    throw m.error(key, std::string("the table needs as many ") +
                           (d == Dimension::kForce ? "forces" : "values") +
                           " as times, at least one");
  for (std::size_t i = 1; i < law.table_t.size(); ++i)
    if (!(law.table_t[i] > law.table_t[i - 1]))
      throw m.error(dimless ? "t_dimless" : "t_s", "table times must increase");
}

}  // namespace

LawSettings readLoadLaw(YamlMap m, Dimension d, const std::string& table_values) {
  LawSettings law;
  const std::string kind =
      m.choice("law", {"zero", "constant", "ramp", "sinusoid", "table"}, "constant");
  if (kind == "zero") {
    law.kind = LoadLaw::Kind::kZero;
  } else if (kind == "constant") {
    law.kind = LoadLaw::Kind::kConstant;
    law.value_N = m.requiredQuantity("value", d);
    law.start = readTimeValue(m, "start").value_or(TimeValue{});
  } else if (kind == "ramp") {
    law.kind = LoadLaw::Kind::kRamp;
    law.from_N = m.quantity("from", d, 0.0);
    law.to_N = m.requiredQuantity("to", d);
    const auto t0 = readTimeValue(m, "t0");
    const auto t1 = readTimeValue(m, "t1");
    if (!t0 || !t1)
      throw m.error("", "a ramp needs t0 and t1 (in s or as t0_t_dimless, t1_t_dimless)");
    law.t0 = *t0;
    law.t1 = *t1;
    law.at = {m.file(), m.line()};
    // Both in seconds or both fractions of the duration compare here; a mixed pair once the
    // duration is known (LawSettings::resolve).
    if (t0->dimless == t1->dimless && t1->value < t0->value)
      throw m.error(m.has("t1_t_dimless") ? "t1_t_dimless" : m.givenKey("t1", Dimension::kTime),
                    "the ramp ends before it starts (t1 < t0)");
  } else if (kind == "sinusoid") {
    law.kind = LoadLaw::Kind::kSinusoid;
    law.amplitude_N = m.requiredQuantity("amplitude", d);
    law.frequency_Hz = m.requiredQuantity("frequency", Dimension::kFrequency, Range::positive());
    law.phase_rad = m.quantity("phase", Dimension::kAngle, 0.0);
    law.offset_N = m.quantity("offset", d, 0.0);
    law.start = readTimeValue(m, "start").value_or(TimeValue{});
  } else {
    law.kind = LoadLaw::Kind::kTable;
    readTable(m, law, d, table_values);
  }
  m.rejectUnknown();
  return law;
}

void readNodes(YamlMap& root, Scenario& s) {
  auto nodes = root.map("nodes");
  if (!nodes) return;
  for (const auto& kv : nodes->raw()) {
    const std::string name = kv.first.as<std::string>();
    YamlMap n = *nodes->map(name);
    NodeSettings node;
    node.name = name;
    node.landmark = n.string("at", "");
    node.p_W = n.vector("point", Dimension::kLength);
    node.written = {s.file, n.line()};
    if (node.landmark.empty() == !node.p_W.has_value())
      throw n.error("", "a node needs either 'at: <landmark>' or 'point_mm: [x, y, z]'");
    n.rejectUnknown();
    std::erase_if(s.nodes, [&](const NodeSettings& e) { return e.name == name; });
    s.nodes.push_back(node);
  }
}

void readClench(YamlMap& root, Scenario& s) {
  auto cl = root.map("clench");
  if (!cl) return;
  if (auto axis = cl->vector("axis", Dimension::kDimensionless)) {
    if (axis->norm() == 0) throw cl->error("axis", "the clench axis must not be zero");
    s.clench_axis_W = axis->normalized();
  }
  if (cl->has("springs")) {
    s.springs.clear();
    for (YamlMap sp : cl->mapList("springs")) {
      SpringSettings spring;
      spring.node = sp.requiredString("node");
      spring.at = {sp.file(), sp.lineOf("node")};
      spring.stiffness_N_per_m = sp.quantity("stiffness", Dimension::kStiffness,
                                             spring.stiffness_N_per_m, Range::nonNegative());
      spring.prestrain_m =
          sp.quantity("prestrain", Dimension::kLength, spring.prestrain_m, Range::nonNegative());
      sp.rejectUnknown();
      s.springs.push_back(spring);
    }
  }
  cl->rejectUnknown();
}

void readLoads(YamlMap& root, Scenario& s) {
  if (!root.has("loads")) return;
  s.loads.clear();
  for (YamlMap l : root.mapList("loads")) {
    LoadSettings load;
    load.node = l.requiredString("node");
    load.at = {l.file(), l.lineOf("node")};
    const char* axes[3] = {"Fx", "Fy", "Fz"};
    for (int k = 0; k < 3; ++k)
      if (auto law = l.map(axes[k])) load.force[k] = readLoadLaw(*law, Dimension::kForce, "F");
    l.rejectUnknown();
    s.loads.push_back(load);
  }
}

}  // namespace quern::io
