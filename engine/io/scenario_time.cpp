// Readers of `time`, `phases` and `output` (engine/io/scenario_readers.h).
#include "engine/dynamics/stop_times.h"
#include "engine/io/read_integrator.h"
#include "engine/io/scenario_readers.h"

namespace quern::io {

namespace {

// Where the quantity `name` of map m is written, if it is.
void noteWhere(const YamlMap& m, const std::string& name, Dimension d, WrittenAt& at) {
  if (m.hasQuantity(name, d)) at = {m.file(), m.lineOf(m.givenKey(name, d))};
}

InputError errorAt(const WrittenAt& at, const std::string& key, const std::string& message) {
  return InputError(at.file, key, at.line, message);
}

}  // namespace

void readTime(YamlMap& root, Scenario& s) {
  auto t = root.map("time");
  if (!t) return;
  TimeSettings& ts = s.time;
  noteWhere(*t, "duration", Dimension::kTime, ts.duration_at);
  noteWhere(*t, "dt", Dimension::kTime, ts.dt_at);
  if (t->has("dt")) ts.dt_at = {t->file(), t->lineOf("dt")};
  noteWhere(*t, "output_interval", Dimension::kTime, ts.output_interval_at);
  ts.duration_s = t->quantity("duration", Dimension::kTime, ts.duration_s, Range::positive());
  readIntegrator(*t, ts);
  if (t->has("dt")) {
    if (t->string("dt") != "auto")
      throw t->error("dt", "write 'dt: auto' or give the step with its unit, e.g. dt_s: 1e-5");
    ts.dt_s.reset();
  } else if (auto dt = t->quantity("dt", Dimension::kTime, Range::positive())) {
    ts.dt_s = *dt;
  }
  ts.dt_safety = t->number("dt_safety", ts.dt_safety, {0.0, 1.0, false});
  ts.output_interval_s =
      t->quantity("output_interval", Dimension::kTime, ts.output_interval_s, Range::positive());
  ts.mass_damping_per_s =
      t->quantity("mass_damping", Dimension::kRate, ts.mass_damping_per_s, Range::nonNegative());
  ts.gravity_W = t->vector("gravity", Dimension::kAcceleration, ts.gravity_W);
  t->rejectUnknown();
}

void readPhases(YamlMap& root, Scenario& s) {
  if (!root.has("phases")) return;
  s.phases.clear();
  const std::vector<YamlMap> list = root.mapList("phases");
  if (list.empty())
    throw root.error("phases", "the list of phases is empty: leave 'phases' out for none");
  for (YamlMap p : list) {
    PhaseSettings phase;
    phase.name = p.requiredString("name");
    const auto end = readTimeValue(p, "end");
    if (!end) throw p.error("", "a phase needs its end as end_s or end_t_dimless");
    phase.end = *end;
    phase.at = {p.file(), p.line()};
    p.rejectUnknown();
    for (const PhaseSettings& other : s.phases)
      if (other.name == phase.name)
        throw p.error("name", "a second phase named '" + phase.name + "' (phase names are unique)");
    s.phases.push_back(phase);
  }
}

void readOutput(YamlMap& root, Scenario& s) {
  auto o = root.map("output");
  if (!o) return;
  if (o->has("vtk_frames")) s.output.vtk_frames_at = {o->file(), o->lineOf("vtk_frames")};
  // Below 2^31: the count is an int (the frames written are at most one per output,
  // io/run_recorder).
  s.output.vtk_frames = static_cast<int>(
      o->integer("vtk_frames", s.output.vtk_frames, Range::closed(0, 2147483647.0)));
  o->rejectUnknown();
}

// Phase ends are checked against the duration of the whole chain: a derived file may change
// either. Half a nanosecond of slack: times are written in decimal.
void checkTimes(const Scenario& s) {
  const TimeSettings& t = s.time;
  const double T = t.duration_s;
  if (t.dt_s && *t.dt_s > T)
    throw errorAt(t.dt_at, "time.dt_s",
                  "the time step " + std::to_string(*t.dt_s) + " s is longer than the duration " +
                      std::to_string(T) + " s");
  if (t.output_interval_s > T * (1 + 1e-12))
    throw errorAt(t.output_interval_at, "time.output_interval_s",
                  "the output interval " + std::to_string(t.output_interval_s) +
                      " s is longer than the duration " + std::to_string(T) +
                      " s: the run would record only its start and end");
  double previous_s = 0;
  for (std::size_t k = 0; k < s.phases.size(); ++k) {
    const PhaseSettings& p = s.phases[k];
    const double end_s = p.end.seconds(T);
    const std::string key = "phases[" + std::to_string(k) + "]";
    if (end_s > T + kStopMerge_s)
      throw errorAt(p.at, key,
                    "phase '" + p.name + "' ends at " + std::to_string(end_s) +
                        " s, after the end of the run (" + std::to_string(T) + " s)");
    if (end_s <= previous_s + kStopMerge_s)
      throw errorAt(p.at, key,
                    "phase '" + p.name + "' ends at " + std::to_string(end_s) + " s, not after " +
                        (k == 0 ? std::string("the start") : "the phase before it") +
                        ": phases are listed in time order");
    previous_s = end_s;
  }
}

}  // namespace quern::io
