// Speed of the contact kernel at the seed model's size (Skirbutis et al. 2015: ~280,000 nodes,
// ~550,000 triangles), measured beside the same per-node query done with Bullet's own
// btBvhTriangleMeshShape::processAllTriangles on the same meshes, in one run so the ratio holds
// on a shared machine.
//
// Both benchmarks drive the goat model (scenarios/goat_grinding.yaml at edge 0.2 mm) through the
// same prescribed motion: the lower jaw lifted 15 um into clench and swaying laterally (0.2 mm
// amplitude, up to 20 mm/s), one step of 10 us per iteration over one full sway. The kernel's
// candidate lists rebuild as the motion requires. The Bullet benchmark queries, every step, the
// same candidate nodes (those the kernel keeps within the skin), with an AABB of each node's
// contact reach, and computes the exact closest point on the triangles Bullet returns. The
// kernel's step is the one a run takes: the wrench every step, per-node records at output steps.
// BM_ContactStep_SeedSize_OneCoreBusy repeats it with a competing thread on one of the cores.
//
// The integrators at the seed's size: BM_SeedSizeGoat_Explicit (the reference at the critical
// step's 4 us, over a shorter interval), BM_SeedSizeGoat_Implicit and BM_SeedSizeGoat_QuasiStatic
// (the whole study), each with `wall_s_per_simulated_s`; the implicit ones also with
// `max_share_diff_pp`, the largest difference of a region's share from the explicit reference's
// at the phase ends (the reference runs once, untimed, the first time it is needed).
// BM_DefaultGoat_* time the shipped goat study as `quern run` does (explicit against its default).
#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "engine/contact/contact_kernel.h"
#include "engine/core/units.h"
#include "engine/dynamics/simulation.h"
#include "engine/io/model_builder.h"
#include "engine/io/motion_report.h"
#include "engine/io/run_recorder.h"
#include "tools/generators/registry.h"

namespace quern {
namespace {

constexpr double kSeedEdge_mm = 0.2;
constexpr double kLift_m = 15e-6;  // into clench: penetrations of the order of the seed's
constexpr double kSwayAmplitude_m = 0.2e-3;
constexpr double kSwaySpeed_m_per_s = 0.02;
constexpr double kStep_s = 1e-5;
// One full sway: 2 pi A / v_max = 62.8 ms, 6283 steps.
const long kStepsPerSway =
    std::lround(2.0 * units::kPi * kSwayAmplitude_m / kSwaySpeed_m_per_s / kStep_s);
// Bullet takes about a second per step: it samples the same sway at 20 evenly spaced poses.
constexpr long kBulletSamples = 20;

struct SeedModel {
  io::BuiltModel built;
  std::size_t nodes = 0, triangles = 0;
};

const SeedModel& seedModel() {
  static const SeedModel model = [] {
    generators::registerProjectGenerators();
    io::Scenario s = io::loadScenario(
        (std::filesystem::path(QUERN_SOURCE_DIR) / "scenarios" / "goat_grinding.yaml").string());
    YAML::Node overrides;
    overrides["edge_mm"] = kSeedEdge_mm;
    s.generator->overrides = overrides;
    SeedModel m{io::buildModel(s)};
    for (const SurfaceModel& sm : m.built.model.surfaces) {
      m.nodes += sm.surface.nodeCount();
      m.triangles += sm.surface.mesh().triangleCount();
    }
    return m;
  }();
  return model;
}

// The prescribed pose at step n: lifted into contact, swaying along z.
JawKinematics poseAt(const Model& model, long n) {
  const double omega = kSwaySpeed_m_per_s / kSwayAmplitude_m;
  const double t = static_cast<double>(n) * kStep_s;
  JawKinematics k;
  k.X_WL = model.lower_body.X_WL0;
  k.X_WL.translation() += Vec3(0, kLift_m, kSwayAmplitude_m * std::sin(omega * t));
  k.v_com_W = Vec3(0, 0, kSwaySpeed_m_per_s * std::cos(omega * t));
  return k;
}

void reportModel(benchmark::State& state, const SeedModel& m) {
  state.counters["nodes"] = static_cast<double>(m.nodes);
  state.counters["triangles"] = static_cast<double>(m.triangles);
  state.counters["threads"] = omp_get_max_threads();
}

void contactSteps(benchmark::State& state) {
  const SeedModel& m = seedModel();
  const Model& model = m.built.model;
  ContactKernel kernel(model);
  long n = 0;
  kernel.gatherCandidates(poseAt(model, n));
  kernel.computeContactForces();
  const int rebuilds0 = kernel.candidateRebuilds();
  double active = 0, candidates = 0, counted = 0, searched = 0, pass_rebuilds = 0;
  std::vector<std::vector<int>> rebuilds_seen;
  for (const auto& pair : kernel.passStates()) {
    rebuilds_seen.emplace_back();
    for (const ContactPassState& pass : pair)
      rebuilds_seen.back().push_back(pass.candidates.rebuildCount());
  }
  constexpr long kCountEvery = 64;  // counting walks every entry: sample it, outside the timing
  for (auto _ : state) {
    ++n;
    // Per-node records at every 64th step, as at the output steps of a run (the goat writes one
    // every 200 steps); the wrench on the jaw at every step.
    const bool output_step = n % kCountEvery == 0;
    kernel.gatherCandidates(poseAt(model, n));
    kernel.computeContactForces(output_step ? ContactDetail::kPerNode : ContactDetail::kSumsOnly);
    benchmark::DoNotOptimize(kernel.force_W());
    for (std::size_t i = 0; i < kernel.passStates().size(); ++i)
      for (std::size_t k = 0; k < kernel.passStates()[i].size(); ++k) {
        const CandidateList& list = kernel.passStates()[i][k].candidates;
        int& seen = rebuilds_seen[i][k];
        if (list.rebuildCount() != seen)
          searched += list.searchedAtLastRebuild(), ++pass_rebuilds, seen = list.rebuildCount();
      }
    if (output_step) {
      state.PauseTiming();
      active += static_cast<double>(kernel.activeCount());
      candidates += static_cast<double>(kernel.candidateCount());
      ++counted;
      state.ResumeTiming();
    }
  }
  reportModel(state, m);
  const double steps = static_cast<double>(state.iterations());
  state.counters["active_nodes"] = active / counted;
  state.counters["candidates"] = candidates / counted;
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * (kernel.candidateRebuilds() - rebuilds0) / steps;
  // Slave nodes one pass's rebuild searched (the others' clearance held), against its node count.
  state.counters["searched_per_pass_rebuild"] = pass_rebuilds > 0 ? searched / pass_rebuilds : 0;
  long walks = 0, shortcuts = 0;
  for (const auto& pair : kernel.passStates())
    for (const ContactPassState& pass : pair)
      walks += pass.searches.walks, shortcuts += pass.searches.shortcuts;
  state.counters["walk_fraction"] =
      static_cast<double>(walks) / static_cast<double>(walks + shortcuts);
}

void BM_ContactStep_SeedSize(benchmark::State& state) {
  contactSteps(state);
}

// The same steps while another thread (as another process would) keeps one of the two cores
// busy: a step must not wait for a descheduled OpenMP thread at a barrier per pass.
void BM_ContactStep_SeedSize_OneCoreBusy(benchmark::State& state) {
  std::atomic<bool> stop{false};
  std::thread competitor([&] {
    volatile double x = 1.0;
    while (!stop.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
  });
  contactSteps(state);
  stop = true;
  competitor.join();
}

// Bullet's mesh shape over one master surface, in the surface's own frame.
class BulletSurface {
 public:
  BulletSurface(const ContactSurface& s, bool quantized) : surface_(s) {
    const TriMesh& mesh = s.mesh();
    vertices_.reserve(3 * mesh.vertexCount());
    for (const Vec3& v : mesh.vertices) vertices_.insert(vertices_.end(), {v.x(), v.y(), v.z()});
    indices_.reserve(3 * mesh.triangleCount());
    for (const Tri& t : mesh.triangles) indices_.insert(indices_.end(), {t[0], t[1], t[2]});
    btIndexedMesh part;
    part.m_numTriangles = static_cast<int>(mesh.triangleCount());
    part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(indices_.data());
    part.m_triangleIndexStride = 3 * sizeof(int);
    part.m_numVertices = static_cast<int>(mesh.vertexCount());
    part.m_vertexBase = reinterpret_cast<const unsigned char*>(vertices_.data());
    part.m_vertexStride = 3 * sizeof(double);
    part.m_indexType = PHY_INTEGER;
    part.m_vertexType = PHY_DOUBLE;
    array_.addIndexedMesh(part, PHY_INTEGER);
    shape_ = std::make_unique<btBvhTriangleMeshShape>(&array_, quantized, true);
  }

  // The exact closest point among the triangles Bullet reports within the box p +- reach.
  struct Closest : btTriangleCallback {
    Vec3 p;
    double best_d2 = std::numeric_limits<double>::infinity();
    int triangle = -1;
    long tested = 0;
    void processTriangle(btVector3* t, int, int index) override {
      ++tested;
      const ClosestOnTriangle q = closestPointOnTriangle(p, Vec3(t[0].x(), t[0].y(), t[0].z()),
                                                         Vec3(t[1].x(), t[1].y(), t[1].z()),
                                                         Vec3(t[2].x(), t[2].y(), t[2].z()));
      const double d2 = (q.point - p).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, triangle = index;
    }
  };
  Closest query(const Vec3& p_M, double reach) const {
    Closest c;
    c.p = p_M;
    const btVector3 lo(p_M.x() - reach, p_M.y() - reach, p_M.z() - reach);
    const btVector3 hi(p_M.x() + reach, p_M.y() + reach, p_M.z() + reach);
    shape_->processAllTriangles(&c, lo, hi);
    return c;
  }
  const ContactSurface& surface() const { return surface_; }

 private:
  const ContactSurface& surface_;
  std::vector<double> vertices_;
  std::vector<int> indices_;
  btTriangleIndexVertexArray array_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
};

void bulletPerNodeQuery(benchmark::State& state, bool quantized) {
  const long stride = kStepsPerSway / kBulletSamples;
  const SeedModel& m = seedModel();
  const Model& model = m.built.model;
  std::vector<std::unique_ptr<BulletSurface>> shapes;
  for (const SurfaceModel& sm : model.surfaces)
    shapes.push_back(std::make_unique<BulletSurface>(sm.surface, quantized));
  // The kernel supplies the candidate nodes (the same set the contact step examines).
  ContactKernel kernel(model);
  long n = 0;
  double tested = 0, queries = 0, active = 0;
  for (auto _ : state) {
    n += stride;
    const JawKinematics jaw = poseAt(model, n);
    state.PauseTiming();
    kernel.gatherCandidates(jaw);
    state.ResumeTiming();
    const Iso3 X_LW = jaw.X_WL.inverse();
    for (std::size_t i = 0; i < model.pairs.size(); ++i)
      for (std::size_t k = 0; k < model.pairs[i].passes.size(); ++k) {
        const ContactPassModel& pass = model.pairs[i].passes[k];
        const ContactSurface& slave = model.surfaces[pass.slave_surface].surface;
        const BulletSurface& master = *shapes[pass.master_surface];
        const Iso3 X_MS = pass.slave_jaw == Jaw::kLower ? jaw.X_WL : X_LW;
        const auto& entries = kernel.passStates()[i][k].candidates.entries;
        const int count = static_cast<int>(entries.size());
        long tested_here = 0;
        int active_here = 0;
#pragma omp parallel for schedule(static) reduction(+ : tested_here, active_here)
        for (int e = 0; e < count; ++e) {
          const int node = entries[e].node;
          const Vec3 p_M = X_MS * slave.node(node);
          const double reach =
              slave.nodeOffset(node) + master.surface().maxOffset() + model.integrator.skin_m;
          const BulletSurface::Closest c = master.query(p_M, reach);
          tested_here += c.tested;
          if (c.triangle < 0) continue;
          const double gap =
              std::sqrt(c.best_d2) - slave.nodeOffset(node) - master.surface().maxOffset();
          active_here += gap < 0;
        }
        tested += static_cast<double>(tested_here);
        queries += count;
        active += active_here;
      }
    benchmark::DoNotOptimize(active);
  }
  reportModel(state, m);
  const double steps = static_cast<double>(state.iterations());
  state.counters["queries"] = queries / steps;
  state.counters["triangles_per_query"] = queries > 0 ? tested / queries : 0;
  state.counters["active_nodes"] = active / steps;
}

void BM_BulletPerNodeQuery_SeedSize(benchmark::State& state) {
  bulletPerNodeQuery(state, true);
}
void BM_BulletPerNodeQuery_SeedSize_NonQuantized(benchmark::State& state) {
  bulletPerNodeQuery(state, false);
}

// A scenario run whole with all its outputs, as `quern run` does it, into a temporary folder.
void runWithAllOutputs(benchmark::State& state, const io::Scenario& scenario,
                       const std::string& folder) {
  const io::BuiltModel built = io::buildModel(scenario);
  const std::filesystem::path out = std::filesystem::temp_directory_path() / folder;
  double simulated = 0;
  for (auto _ : state) {
    io::RunRecorder recorder(built, scenario, out.string());
    Simulation sim(built.model, &recorder);
    while (!sim.done()) sim.step();
    sim.finish();
    simulated += sim.time_s();
  }
  std::filesystem::remove_all(out);
  state.counters["simulated_s_per_iteration"] = simulated / static_cast<double>(state.iterations());
  state.counters["sim_per_wall"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

// The F1 grinding run (real CT jaw, 27k + 18k triangles, tests/validation/human_f1_grinding.yaml):
// one simulated second with all its outputs, as `quern run` does it. Target: under 20 s.
void BM_F1Grinding_OneSecond(benchmark::State& state) {
  generators::registerProjectGenerators();
  const io::Scenario scenario = io::loadScenario(
      (std::filesystem::path(QUERN_SOURCE_DIR) / "tests" / "validation" / "human_f1_grinding.yaml")
          .string());
  runWithAllOutputs(state, scenario, "quern_bench_f1_grinding");
}

// One simulated second of the F1 chewing cycle (scenarios/human_f1_chewing.yaml, its
// muscles and the bolus; its 0.75 s stretched to 1 s), with all its outputs. Target: under 2 s
// wall.
void BM_F1Chewing1s(benchmark::State& state) {
  generators::registerProjectGenerators();
  io::Scenario scenario = io::loadScenario(
      (std::filesystem::path(QUERN_SOURCE_DIR) / "scenarios" / "human_f1_chewing.yaml").string());
  scenario.time.duration_s = 1.0;
  runWithAllOutputs(state, scenario, "quern_bench_f1_chew");
}

// F1 driven kinematically by the TMJ seed's curve (scenarios/human_f1_mastication_curve.yaml with
// 10 cycles of 1 s at 1 ms output: 10001 poses): one contact evaluation and the per-tooth
// interference (interference.csv) per output step, without the other per-output reports of
// `quern run` (resultants, teeth, guidance, VTK). The pre-processing pass is part of the build,
// outside the timing. Target: under 5 s.
class InterferenceOnly : public StepObserver {
 public:
  InterferenceOnly(const Model& model, const std::string& dir) : report_(model, dir) {}
  void observe(const Simulation& sim) override { report_.observe(sim); }

 private:
  io::MotionReport report_;
};

void BM_F1Kinematic10Cycles(benchmark::State& state) {
  generators::registerProjectGenerators();
  io::Scenario scenario = io::loadScenario(
      (std::filesystem::path(QUERN_SOURCE_DIR) / "scenarios" / "human_f1_mastication_curve.yaml")
          .string());
  scenario.motion->curve->cycle_time_s = 1.0;
  scenario.motion->curve->cycles = 10;
  scenario.time.duration_s = 10.0;
  scenario.time.output_interval_s = 1e-3;
  const io::BuiltModel built = io::buildModel(scenario);
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "quern_bench_f1_kin";
  std::filesystem::create_directories(out);
  long poses = 0;
  for (auto _ : state) {
    InterferenceOnly observer(built.model, out.string());
    Simulation sim(built.model, &observer);
    while (!sim.done()) sim.step();
    sim.finish();
    poses += sim.stepIndex() + 1;
  }
  std::filesystem::remove_all(out);
  state.counters["poses_per_iteration"] =
      static_cast<double>(poses) / static_cast<double>(state.iterations());
}

// A 9-case sweep (studies/goat_rda_offset_sweep.yaml) run by `quern sweep`, one thread per case,
// with one case at a time and with two: parallel efficiency = T(1 job) / (2 T(2 jobs)), target
// >= 80 % on 2 cores.
double sweepSeconds(int jobs) {
  const std::string out =
      (std::filesystem::temp_directory_path() / ("quern_bench_sweep_" + std::to_string(jobs)))
          .string();
  const std::string command = std::string(QUERN_BINARY_DIR) + "/quern sweep " + QUERN_SOURCE_DIR +
                              "/studies/goat_rda_offset_sweep.yaml --threads 1 --jobs " +
                              std::to_string(jobs) + " --out " + out + " > /dev/null 2>&1";
  const auto start = std::chrono::steady_clock::now();
  if (std::system(command.c_str()) != 0) throw std::runtime_error("the sweep failed: " + command);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::filesystem::remove_all(out);
  return s;
}

void BM_Sweep9_ParallelEfficiency(benchmark::State& state) {
  double one = 0, two = 0;
  for (auto _ : state) {
    one += sweepSeconds(1);
    two += sweepSeconds(2);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["jobs1_s"] = one / n;
  state.counters["jobs2_s"] = two / n;
  state.counters["parallel_efficiency"] = one / (2.0 * two);
}

// One run of the goat study as `quern run` does it (no VTK frames), into a scratch folder.
struct GoatRun {
  std::vector<io::PhaseSnapshot> phases;
  double wall_s = 0, simulated_s = 0;
  long steps = 0;
};

GoatRun runGoat(io::BuiltModel& built, const io::Scenario& scenario, IntegratorKind kind,
                double duration_s, double dt_s) {
  IntegratorSettings& in = built.model.integrator;
  const IntegratorSettings saved = in;
  in.kind = kind;
  in.dt_s = dt_s;
  in.duration_s = duration_s;
  const std::string out =
      (std::filesystem::temp_directory_path() / "quern_bench_goat_run").string();
  GoatRun run;
  {
    io::RunRecorder recorder(built, scenario, out);
    Simulation sim(built.model, &recorder);
    const io::RunStats stats = io::runToEnd(sim, recorder);
    run = {recorder.phases(), stats.wall_s, sim.time_s(), stats.steps};
  }
  in = saved;
  std::filesystem::remove_all(out);
  return run;
}

struct GoatCase {
  io::Scenario scenario;
  io::BuiltModel built;
};

// The shipped goat study, at the seed's size (edge 0.2 mm) or its own (0.5 mm).
GoatCase& goatCase(bool seed_size) {
  static std::unique_ptr<GoatCase> cases[2];
  std::unique_ptr<GoatCase>& c = cases[seed_size ? 1 : 0];
  if (!c) {
    generators::registerProjectGenerators();
    io::Scenario s = io::loadScenario(
        (std::filesystem::path(QUERN_SOURCE_DIR) / "scenarios" / "goat_grinding.yaml").string());
    if (seed_size) {
      YAML::Node overrides;
      overrides["edge_mm"] = kSeedEdge_mm;
      s.generator->overrides = overrides;
    }
    s.output.vtk_frames = 0;
    c = std::make_unique<GoatCase>(GoatCase{s, io::buildModel(s)});
  }
  return *c;
}

// The explicit step at the seed's size: 4 us, under the 4.4 us critical step `quern info` gives
// (the shipped 10 us goes unstable at 0.19 ms).
constexpr double kSeedExplicitStep_s = 4e-6;

const std::vector<io::PhaseSnapshot>& seedReference() {
  static const std::vector<io::PhaseSnapshot> phases = [] {
    GoatCase& g = goatCase(true);
    return runGoat(g.built, g.scenario, IntegratorKind::kExplicit, g.scenario.time.duration_s,
                   kSeedExplicitStep_s)
        .phases;
  }();
  return phases;
}

double maxShareDiff_pp(const std::vector<io::PhaseSnapshot>& a,
                       const std::vector<io::PhaseSnapshot>& b) {
  double worst = 0;
  for (std::size_t p = 0; p < a.size() && p < b.size(); ++p)
    for (std::size_t r = 0; r < a[p].regions.size() && r < b[p].regions.size(); ++r)
      worst = std::max(
          worst, std::abs(a[p].regions[r].vertical_share_pct - b[p].regions[r].vertical_share_pct));
  return worst;
}

void reportGoatRun(benchmark::State& state, const GoatRun& run) {
  state.counters["wall_s_per_simulated_s"] = run.wall_s / run.simulated_s;
  state.counters["simulated_s"] = run.simulated_s;
  state.counters["steps"] = static_cast<double>(run.steps);
}

void BM_SeedSizeGoat_Explicit(benchmark::State& state) {
  GoatCase& g = goatCase(true);
  GoatRun run;
  for (auto _ : state)  // the first 10 ms of the clench: 2,500 steps
    run = runGoat(g.built, g.scenario, IntegratorKind::kExplicit, 0.01, kSeedExplicitStep_s);
  reportGoatRun(state, run);
}

void seedSizeGoat(benchmark::State& state, IntegratorKind kind) {
  GoatCase& g = goatCase(true);
  // Before the loop, so untimed (PauseTiming is only valid inside it: Google Benchmark aborts).
  const std::vector<io::PhaseSnapshot>& reference = seedReference();
  GoatRun run;
  for (auto _ : state)
    run = runGoat(g.built, g.scenario, kind, g.scenario.time.duration_s,
                  g.scenario.time.dt_s.value_or(1e-5));
  reportGoatRun(state, run);
  state.counters["max_share_diff_pp"] = maxShareDiff_pp(reference, run.phases);
}

void BM_SeedSizeGoat_Implicit(benchmark::State& state) {
  seedSizeGoat(state, IntegratorKind::kImplicit);
}
void BM_SeedSizeGoat_QuasiStatic(benchmark::State& state) {
  seedSizeGoat(state, IntegratorKind::kQuasiStatic);
}

// The shipped goat study (0.5 mm, 43k nodes), explicit at its 10 us and with its default.
void defaultGoat(benchmark::State& state, IntegratorKind kind) {
  GoatCase& g = goatCase(false);
  GoatRun run;
  for (auto _ : state)
    run = runGoat(g.built, g.scenario, kind, g.scenario.time.duration_s, *g.scenario.time.dt_s);
  reportGoatRun(state, run);
  state.counters["wall_s"] = run.wall_s;
}
void BM_DefaultGoat_Explicit(benchmark::State& state) {
  defaultGoat(state, IntegratorKind::kExplicit);
}
void BM_DefaultGoat_Default(benchmark::State& state) {
  defaultGoat(state, goatCase(false).scenario.time.integrator);
}

// Fixed iteration counts: every run measures the same path, rebuilds included.
BENCHMARK(BM_ContactStep_SeedSize)->Unit(benchmark::kMillisecond)->Iterations(kStepsPerSway);
BENCHMARK(BM_ContactStep_SeedSize_OneCoreBusy)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kStepsPerSway)
    ->UseRealTime();
BENCHMARK(BM_BulletPerNodeQuery_SeedSize)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kBulletSamples);
BENCHMARK(BM_BulletPerNodeQuery_SeedSize_NonQuantized)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kBulletSamples);
BENCHMARK(BM_F1Grinding_OneSecond)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_F1Chewing1s)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_F1Kinematic10Cycles)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_Sweep9_ParallelEfficiency)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_DefaultGoat_Explicit)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_DefaultGoat_Default)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SeedSizeGoat_Explicit)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SeedSizeGoat_Implicit)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SeedSizeGoat_QuasiStatic)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace quern

BENCHMARK_MAIN();
