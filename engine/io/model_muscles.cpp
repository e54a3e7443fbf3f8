#include "engine/io/model_muscles.h"

#include <algorithm>
#include <cstdio>

#include "engine/core/error.h"
#include "engine/dynamics/muscle_groups.h"
#include "engine/dynamics/musculature.h"
#include "engine/io/excitation_table.h"

namespace quern::io {

namespace {

MuscleLaw lawOf(const MusclesSettings& ms, const MuscleTableRow& row, double l0) {
  MuscleLaw law;
  law.kind = ms.law;
  law.peck = rebasedToInitialLength(
      {row.max_force_N, row.optimal_length_m, row.max_length_m, row.tendon_ratio}, l0);
  // Hill: the same re-basing, the tendon its share of the start length (inextensible).
  law.hill.max_force_N = row.max_force_N;
  law.hill.tendon_length_m = row.tendon_ratio * l0;
  law.hill.optimal_fibre_length_m = (1.0 - row.tendon_ratio) * l0;
  law.given.force_N = ms.given_pressure_Pa > 0
                          ? row.max_force_N / kHillSpecificTension_Pa * ms.given_pressure_Pa
                          : row.max_force_N;
  return law;
}

std::string describe(const SkippedMuscle& m) {
  return m.name + " (line " + std::to_string(m.line) + "): " + m.reason;
}

// The table's points carried by the generated jaw's scaling, which quern info reports.
void followScaling(const Eigen::Affine3d& template_to_W, MuscleTable& table, BuiltModel& out) {
  for (MuscleTableRow& row : table.muscles) {
    row.p_origin_m = template_to_W * row.p_origin_m;
    row.p_insertion_m = template_to_W * row.p_insertion_m;
  }
  const Eigen::Matrix3d A = template_to_W.linear();
  char factors[96];
  std::snprintf(factors, sizeof factors, "(%.4f, %.4f, %.4f)", A(0, 0), A(1, 1), A(2, 2));
  out.muscle_notes.push_back("the table's points follow the geometry's scaling " +
                             std::string(factors) + " (muscles.follow_geometry_scaling)");
}

// The attached muscles the scenario keeps (muscles.only), the rest noted.
std::vector<AttachedMuscle> keptMuscles(const MusclesSettings& ms, BuiltModel& out) {
  MuscleTable table;
  if (!ms.table_path.empty()) table = readMuscleTable(ms.table_path);
  if (ms.follow_geometry_scaling) followScaling(out.parts.template_to_W, table, out);
  for (const MuscleTableRow& row : ms.inline_rows) table.muscles.push_back(row);
  const MuscleAttachment a = attachMuscles(table, ms.bodies);
  for (const SkippedMuscle& m : a.skipped) out.muscle_notes.push_back(describe(m) + ": left out");
  std::vector<AttachedMuscle> kept;
  std::vector<MuscleTag> tags;
  for (const AttachedMuscle& m : a.attached) tags.push_back(m.row.tag);
  std::vector<char> keep(tags.size(), ms.only.empty());
  const MuscleGroups groups(tags, ms.working_side);
  for (const std::string& e : ms.only) {
    try {
      for (int i : groups.resolve(e)) keep[i] = 1;
    } catch (const InputError& err) {
      throw InputError(ms.file, "muscles.only", ms.line, err.what());
    }
  }
  for (std::size_t i = 0; i < a.attached.size(); ++i) {
    const AttachedMuscle& m = a.attached[i];
    if (!keep[i]) {
      out.muscle_notes.push_back(m.row.tag.name + ": not in muscles.only, left out");
      continue;
    }
    if (m.swapped)
      out.muscle_notes.push_back(m.row.tag.name + " (line " + std::to_string(m.row.line) +
                                 "): its origin is on the mandible and its insertion fixed; "
                                 "ends swapped");
    kept.push_back(m);
  }
  return kept;
}

// Each excitation in order sets the muscles its expression (or table column) names.
void setExcitations(const Scenario& s, Musculature& mus) {
  std::vector<MuscleTag> tags;
  for (const Muscle& m : mus.muscles) tags.push_back(m.tag);
  MuscleGroups groups(tags, s.muscles.working_side);
  for (const MuscleGroupSettings& g : s.groups) {
    try {
      groups.define(g.name, g.members);
    } catch (const InputError& e) {
      throw InputError(s.file, "groups." + g.name, -1, e.what());
    }
  }
  for (const ExcitationSettings& ex : s.excitations) {
    std::vector<std::pair<std::string, LoadLaw>> laws;
    if (ex.table_path.empty()) {
      laws.push_back({ex.target, ex.law.resolve(s.time.duration_s)});
    } else {
      for (ExcitationColumn& c : readExcitationTable(ex.table_path))
        laws.push_back({c.name, std::move(c.law)});
    }
    for (const auto& [target, law] : laws) {
      std::vector<int> which;
      try {
        which = groups.resolve(target);
      } catch (const InputError& e) {
        throw InputError(s.file, ex.table_path.empty() ? "excitation.muscles" : "excitation.table",
                         ex.line, e.what());
      }
      for (int i : which) mus.muscles[i].excitation = law;
    }
  }
}

}  // namespace

void addMuscles(const Scenario& s, BuiltModel& out) {
  const MusclesSettings& ms = s.muscles;
  if (!ms.present) {
    if (!s.excitations.empty())
      throw InputError(s.file, "excitation", s.excitations.front().line,
                       "an excitation needs muscles (the muscles key)");
    return;
  }
  Model& model = out.model;
  // The table's points belong to the rest pose, before the opening; the optimal lengths to the
  // closed start pose (a bite plate's opening stretches them).
  Iso3 X_WL_rest = out.X_WL_closed;
  X_WL_rest.translation() += out.opened_m * model.vertical_W;
  auto mus = std::make_shared<Musculature>();
  for (const AttachedMuscle& m : keptMuscles(ms, out)) {
    Muscle mu{m.row.tag, straightPath(m, X_WL_rest.inverse()), {}, ms.activation, {}};
    const double l0 = mu.path.evaluate(out.X_WL_closed, Vec3::Zero(), Vec3::Zero(), false).length_m;
    mu.law = lawOf(ms, m.row, l0);
    mus->muscles.push_back(std::move(mu));
  }
  if (mus->muscles.empty())
    throw InputError(ms.file, "muscles", ms.line, "no muscle could be attached to the jaw");
  setExcitations(s, *mus);
  model.musculature = std::move(mus);
}

}  // namespace quern::io
