// Readers of `muscles`, `groups` and `excitation` (engine/io/scenario_readers.h; the keys in
// docs/scenarios.md).
#include <algorithm>

#include "engine/io/scenario_readers.h"

namespace quern::io {

namespace {

BodySide readSide(YamlMap& m, const std::string& key, const std::string& default_value) {
  const std::string side = m.choice(key, {"left", "right", "midline"}, default_value);
  return side == "left" ? BodySide::kLeft : side == "right" ? BodySide::kRight : BodySide::kMidline;
}

// `bodies: {hyoid: fixed, jaw: mandible, thyroid: drop}` over the default roles.
void readBodies(YamlMap& mu, MusclesSettings& out) {
  auto bodies = mu.map("bodies");
  if (!bodies) return;
  for (const auto& kv : bodies->raw()) {
    const std::string body = kv.first.as<std::string>();
    const std::string role = bodies->choice(body, {"fixed", "mandible", "drop"}, "drop");
    out.bodies[body] = role == "fixed"      ? BodyRole::kFixed
                       : role == "mandible" ? BodyRole::kMandible
                                            : BodyRole::kAbsent;
  }
  bodies->rejectUnknown();
}

// One muscle written in the scenario: origin fixed, insertion on the mandible (world frame).
MuscleTableRow readInlineMuscle(YamlMap& m) {
  MuscleTableRow row;
  row.line = m.line();
  row.tag.name = m.requiredString("name");
  row.tag.side = readSide(m, "side", "midline");
  const std::string role = m.choice("role", {"closer", "opener", "other"}, "other");
  row.tag.role = role == "closer"   ? MuscleRole::kCloser
                 : role == "opener" ? MuscleRole::kOpener
                                    : MuscleRole::kOther;
  row.full_name = row.tag.name;
  row.origin_body = m.string("origin_body", "cranium");
  row.insertion_body = m.string("insertion_body", "jaw");
  const auto origin = m.vector("origin", Dimension::kLength);
  const auto insertion = m.vector("insertion", Dimension::kLength);
  if (!origin || !insertion) throw m.error("", "a muscle needs origin_mm and insertion_mm");
  row.p_origin_m = *origin;
  row.p_insertion_m = *insertion;
  row.length_m = (row.p_insertion_m - row.p_origin_m).norm();
  row.max_force_N = m.requiredQuantity("max_force", Dimension::kForce, Range::nonNegative());
  row.optimal_length_m =
      m.quantity("optimal_length", Dimension::kLength, row.length_m, Range::positive());
  row.max_length_m =
      m.quantity("max_length", Dimension::kLength, 1.3 * row.optimal_length_m, Range::positive());
  row.tendon_ratio = m.number("tendon_ratio", 0.0, {0.0, 1.0, true});
  if (!(row.max_length_m > row.optimal_length_m))
    throw m.error(m.givenKey("max_length", Dimension::kLength),
                  "the maximal length must exceed the optimal length");
  m.rejectUnknown();
  return row;
}

}  // namespace

void readMuscles(YamlMap& root, Scenario& s, const std::string& dir) {
  auto mu = root.map("muscles");
  if (!mu) return;
  MusclesSettings out = s.muscles;
  out.present = true;
  out.file = s.file;
  out.line = mu->line();
  if (mu->has("table")) out.table_path = readPath(*mu, "table", dir);
  if (mu->has("list")) {
    out.inline_rows.clear();
    for (YamlMap m : mu->mapList("list")) out.inline_rows.push_back(readInlineMuscle(m));
  }
  readBodies(*mu, out);
  if (mu->has("only")) out.only = mu->stringList("only");
  const std::string law = mu->choice("law", {"peck", "hill", "given"}, muscleLawName(out.law));
  out.law = law == "peck"   ? MuscleLaw::Kind::kPeck
            : law == "hill" ? MuscleLaw::Kind::kHill
                            : MuscleLaw::Kind::kGiven;
  out.given_pressure_Pa = mu->quantity("given_pressure", Dimension::kPressure,
                                       out.given_pressure_Pa, Range::nonNegative());
  if (auto a = mu->map("activation")) {
    out.activation.activation_time_s = a->quantity(
        "activation_time", Dimension::kTime, out.activation.activation_time_s, Range::positive());
    out.activation.deactivation_time_s =
        a->quantity("deactivation_time", Dimension::kTime, out.activation.deactivation_time_s,
                    Range::positive());
    a->rejectUnknown();
  }
  out.follow_geometry_scaling = mu->boolean("follow_geometry_scaling", out.follow_geometry_scaling);
  if (mu->has("working_side")) out.working_side = readSide(*mu, "working_side", "right");
  if (out.working_side == BodySide::kMidline)
    throw mu->error("working_side", "the working side is left or right");
  if (out.table_path.empty() && out.inline_rows.empty())
    throw mu->error("", "muscles need a table or a list");
  mu->rejectUnknown();
  s.muscles = std::move(out);
}

void readGroups(YamlMap& root, Scenario& s) {
  auto groups = root.map("groups");
  if (!groups) return;
  for (const auto& kv : groups->raw()) {
    const std::string name = kv.first.as<std::string>();
    MuscleGroupSettings g{name, groups->stringList(name)};
    if (g.members.empty()) throw groups->error(name, "a group needs at least one member");
    std::erase_if(s.groups, [&](const MuscleGroupSettings& e) { return e.name == name; });
    s.groups.push_back(std::move(g));
  }
  groups->rejectUnknown();
}

void readExcitation(YamlMap& root, Scenario& s, const std::string& dir) {
  if (!root.has("excitation")) return;
  s.excitations.clear();
  for (YamlMap e : root.mapList("excitation")) {
    ExcitationSettings ex;
    ex.line = e.line();
    if (e.has("table")) {
      ex.table_path = readPath(e, "table", dir);
      e.rejectUnknown();
    } else {
      ex.target = e.requiredString("muscles");
      ex.law = readLoadLaw(e, Dimension::kDimensionless, "u");  // rejects unknown keys
    }
    s.excitations.push_back(std::move(ex));
  }
}

}  // namespace quern::io
