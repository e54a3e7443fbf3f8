// Readers of `regions`, `contact`, `report_regions` and `initial_penetration`
// (engine/io/scenario_readers.h).
#include <algorithm>

#include "engine/io/scenario_readers.h"

namespace quern::io {

// A surface offset is a layer: cartilage (the seed's 0.7 mm), a disc, a restoration. One thicker
// than 20 mm is none of these but a unit slip (1000 mm for 1 mm), which would sink the surfaces
// into each other and blow the run up.
const Range kOffsetRange = Range::closed(0.0, 0.02);

namespace {

void readContactLaw(YamlMap& m, ContactLaw& law) {
  PenaltySettings& p = law.penalty;
  if (m.has("law"))
    p.law = m.choice("law", {"per_node", "pressure"}, "per_node") == "pressure"
                ? StiffnessLaw::kPressure
                : StiffnessLaw::kPerNode;
  p.stiffness_N_per_m =
      m.quantity("stiffness", Dimension::kStiffness, p.stiffness_N_per_m, Range::positive());
  p.pressure_N_per_m3 = m.quantity("pressure", Dimension::kPressureModulus, p.pressure_N_per_m3,
                                   Range::nonNegative());
  p.damping_s = m.quantity("damping", Dimension::kTime, p.damping_s, Range::nonNegative());
  if (p.law == StiffnessLaw::kPressure && !(p.pressure_N_per_m3 > 0))
    throw m.error("pressure_N_per_m3", "a pressure law needs pressure_N_per_m3 > 0");
  if (auto f = m.map("friction")) {
    law.friction.mu = f->number("mu", law.friction.mu, Range::closed(0.0, 2.0));
    law.friction.stick_stiffness_ratio =
        f->number("stick_stiffness_ratio", law.friction.stick_stiffness_ratio, Range::positive());
    f->rejectUnknown();
  }
}

ContactMode readMode(YamlMap& m, ContactMode current) {
  if (!m.has("mode")) return current;
  const std::string v = m.choice("mode", {"two_way", "lower_nodes", "upper_nodes"}, "two_way");
  return v == "two_way"       ? ContactMode::kTwoWay
         : v == "lower_nodes" ? ContactMode::kLowerNodes
                              : ContactMode::kUpperNodes;
}

// One item of contact.pairs: a region's name, or {name (or region), upper, lower} with the
// pair's own contact keys, which resolvePairs reads over the defaults.
PairSettings readPair(const YAML::Node& item, std::size_t i, const Scenario& s) {
  PairSettings pair;
  pair.written = {s.file, item.Mark().line + 1};
  if (item.IsScalar()) {
    pair.name = item.Scalar();
    pair.upper = pair.lower = {pair.name};
    return pair;
  }
  YamlMap pm(item, s.file, "contact.pairs[" + std::to_string(i) + "]");
  const auto region = pm.string("region");
  pair.name = pm.string("name", region.value_or(""));
  if (pair.name.empty()) throw pm.error("", "a pair needs a name (or a region)");
  pair.upper = pm.stringList("upper");
  pair.lower = pm.stringList("lower");
  if (pair.upper.empty()) pair.upper = {region.value_or(pair.name)};
  if (pair.lower.empty()) pair.lower = {region.value_or(pair.name)};
  pair.overrides = item;
  return pair;
}

}  // namespace

void readRegions(YamlMap& root, Scenario& s) {
  auto regions = root.map("regions");
  if (!regions) return;
  for (const auto& kv : regions->raw()) {
    const std::string name = kv.first.as<std::string>();
    YamlMap r = *regions->map(name);
    auto existing = std::find_if(s.regions.begin(), s.regions.end(),
                                 [&](const RegionSettings& e) { return e.name == name; });
    if (existing == s.regions.end()) {
      s.regions.push_back(RegionSettings{});
      s.regions.back().name = name;
      existing = s.regions.end() - 1;
    }
    if (auto both = r.quantity("offset", Dimension::kLength, kOffsetRange))
      existing->offset_upper_m = existing->offset_lower_m = *both;
    existing->offset_upper_m =
        r.quantity("offset_upper", Dimension::kLength, existing->offset_upper_m, kOffsetRange);
    existing->offset_lower_m =
        r.quantity("offset_lower", Dimension::kLength, existing->offset_lower_m, kOffsetRange);
    existing->seat = r.boolean("seat", existing->seat);
    existing->seat_upper_fraction =
        r.number("seat_upper_fraction", existing->seat_upper_fraction, Range::closed(0.0, 1.0));
    existing->written = {s.file, r.line()};
    if (existing->seat && (existing->offset_upper_m > 0 || existing->offset_lower_m > 0))
      throw r.error("seat", "give either offsets or seat: true, not both");
    r.rejectUnknown();
  }
}

void readContact(YamlMap& root, Scenario& s) {
  auto c = root.map("contact");
  if (!c) return;
  s.default_mode = readMode(*c, s.default_mode);
  readContactLaw(*c, s.default_law);
  s.skin_m = c->quantity("skin", Dimension::kLength, s.skin_m, Range::positive());
  if (auto pairs = c->node("pairs")) {
    if (!pairs->IsSequence())
      throw c->error("pairs", "expected a list of regions or {name, upper, lower} maps");
    s.pairs.clear();
    for (std::size_t i = 0; i < pairs->size(); ++i) s.pairs.push_back(readPair((*pairs)[i], i, s));
  }
  c->rejectUnknown();
}

void readReportRegions(YamlMap& root, Scenario& s) {
  auto rr = root.map("report_regions");
  if (!rr) return;
  for (const auto& kv : rr->raw()) {
    const std::string name = kv.first.as<std::string>();
    const std::vector<std::string> labels = rr->stringList(name);
    if (labels.empty()) throw rr->error(name, "a reported region needs at least one label pattern");
    std::erase_if(s.report_regions, [&](const ReportRegionSettings& e) { return e.name == name; });
    s.report_regions.push_back({name, labels, {s.file, kv.second.Mark().line + 1}});
  }
  rr->rejectUnknown();
}

void readInitialPenetration(YamlMap& root, Scenario& s) {
  auto ip = root.map("initial_penetration");
  if (!ip) return;
  InitialPenetrationSettings& q = s.initial_penetration;
  q.written = {s.file, ip->line()};
  // A derived file that leaves the action out keeps its base's, as every other key does.
  const auto& names = InitialPenetrationSettings::kActionNames;
  const std::string action =
      ip->choice("action", {std::begin(names), std::end(names)}, names[static_cast<int>(q.action)]);
  q.action = static_cast<InitialPenetrationSettings::Action>(
      std::find(std::begin(names), std::end(names), action) - std::begin(names));
  q.open_m = ip->quantity("open", Dimension::kLength, q.open_m, Range::nonNegative());
  q.tolerance_m = ip->quantity("tolerance", Dimension::kLength, q.tolerance_m, Range::positive());
  if (q.action == InitialPenetrationSettings::Action::kOpen && !(q.open_m > 0))
    throw ip->error("open_mm", "action: open needs the opening, e.g. open_mm: 1.5");
  ip->rejectUnknown();
}

// Contact laws are resolved once the whole chain is read, so that a derived scenario's change
// of the contact defaults reaches every pair.
void resolvePairs(Scenario& s) {
  for (std::size_t i = 0; i < s.pairs.size(); ++i) {
    PairSettings& pair = s.pairs[i];
    pair.law = s.default_law;
    pair.mode = s.default_mode;
    if (!pair.overrides) continue;
    YamlMap m(pair.overrides, pair.written.file, "contact.pairs[" + std::to_string(i) + "]");
    m.string("region");
    m.string("name");
    m.stringList("upper");
    m.stringList("lower");
    pair.mode = readMode(m, pair.mode);
    readContactLaw(m, pair.law);
    m.rejectUnknown();
  }
}

}  // namespace quern::io
