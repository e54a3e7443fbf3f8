#include "engine/io/run_length.h"

#include <cmath>
#include <sstream>

#include "engine/core/error.h"
#include "engine/dynamics/stop_times.h"

namespace quern::io {

namespace {

std::string count(double n) {
  std::ostringstream o;
  o.precision(3);
  o << n;
  return o.str();
}

InputError errorAt(const WrittenAt& at, const Scenario& s, const std::string& key,
                   const std::string& message) {
  return InputError(at.file.empty() ? s.file : at.file, key, at.line, message);
}

// On the explicit path outputs fall on whole multiples of stepsPerOutput steps (and at the end):
// a phase ending between two is reported at the output before it, perhaps at t = 0.
void checkPhaseEnds(const Scenario& s, const IntegratorSettings& in) {
  const double period_s = static_cast<double>(in.stepsPerOutput()) * in.dt_s;
  for (std::size_t k = 0; k < s.phases.size(); ++k) {
    const PhaseSettings& p = s.phases[k];
    const double end_s = p.end.seconds(in.duration_s);
    const double off_s = end_s - std::round(end_s / period_s) * period_s;
    if (std::abs(off_s) <= 0.5 * in.dt_s || std::abs(end_s - in.duration_s) <= 0.5 * in.dt_s)
      continue;
    std::ostringstream m;
    m << "phase '" << p.name << "' ends at " << end_s << " s, between two outputs (every "
      << period_s << " s): its results would be those of the output before, at "
      << std::floor(end_s / period_s) * period_s
      << " s. End it at a whole number of output intervals, or shorten time.output_interval";
    throw errorAt(p.at, s, "phases[" + std::to_string(k) + "]", m.str());
  }
}

}  // namespace

void checkRunLength(const Scenario& s, BuiltModel& out) {
  const IntegratorSettings& in = out.model.integrator;
  const bool stepped = in.kind == IntegratorKind::kExplicit;
  const double steps = in.duration_s / in.dt_s;
  if (stepped && steps > kMaxSteps)
    throw errorAt(s.time.dt_at.line > 0 ? s.time.dt_at : s.time.duration_at, s, "time.dt",
                  "the run asks for " + count(steps) +
                      " steps (duration / dt = " + count(in.duration_s) + " s / " + count(in.dt_s) +
                      " s), more than " + count(kMaxSteps) + ": is the time step's unit right?");
  const double outputs = in.duration_s / in.output_interval_s;
  if (outputs > kMaxOutputs)
    throw errorAt(s.time.output_interval_at, s, "time.output_interval",
                  "the run asks for " + count(outputs) + " outputs (duration / output interval), " +
                      "more than " + count(kMaxOutputs) + ": is the interval's unit right?");
  if (stepped) checkPhaseEnds(s, in);
  const long written = stepped ? in.stepCount() / in.stepsPerOutput() + 1
                               : static_cast<long>(stopTimes(out.model).size()) + 1;
  // Only a count the file wrote: the default (40) on a short run is not the user's doing.
  const WrittenAt& at = s.output.vtk_frames_at;
  if (at.line > 0 && s.output.vtk_frames > written) {
    out.warnings.push_back(at.file + ":" + std::to_string(at.line) +
                           ": output.vtk_frames: " + std::to_string(s.output.vtk_frames) +
                           " frames asked for, but " + "the run has " + std::to_string(written) +
                           " outputs: one frame per output is written (" + std::to_string(written) +
                           " frames)");
  }
}

}  // namespace quern::io
