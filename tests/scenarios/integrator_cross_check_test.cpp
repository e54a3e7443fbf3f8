// Tier 3: the implicit integrators against the explicit reference (Bullet's semi-implicit Euler at
// the scenario's dt_s) on every shipped scenario (scenarios/*.yaml). At the end of each phase
// every region's share of the vertical contact force agrees within 0.5 percentage points and its
// |F| within 1 % (the bounds). The implicit integrator is checked on every scenario with
// the scenario's own settings, and the scenario's default integrator whatever it is.
//
// Quasi-static stepping meets the bounds only where friction leaves no trace of the path: where
// the jaw lands or slides under friction the end state depends on how it got there (the human
// jaw's impact at mu = 0.1, the lowered goat arch's stroke), and the static path is not the
// dynamic one. Without friction the end state is unique and quasi-static agrees (the last test).
// Runs are bitwise the same on one and two threads for each integrator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/model/integrator_settings.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using testing::RunResult;
using testing::sourcePath;

constexpr double kShareBound_pp = 0.5;  // the bounds
constexpr double kForceBound = 0.01;

// A region carrying less than the Newton solver's absolute force tolerance (NewtonSettings'
// force_tolerance_N, 1 mN) carries nothing the implicit solvers resolve. Before the muscles of
// the F1 bites switch on, the explicit reference rests one joint node on its fossa at 5e-15 mm
// (a force of ~1e-16 N) where the implicit run has none: the reference's vertical share of that
// region is 100 % of a total that is itself ~1e-16 N. Such regions are compared by neither share
// nor |F|; every region that carries a load is.
constexpr double kUnresolved_N = NewtonSettings{}.force_tolerance_N;

std::vector<std::string> scenarioNames() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("scenarios")))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

io::Scenario scenarioWith(const std::string& name, IntegratorKind kind) {
  generators::registerProjectGenerators();
  io::Scenario s = io::loadScenario(sourcePath("scenarios/" + name + ".yaml"));
  s.time.integrator = kind;
  s.output.vtk_frames = 0;
  return s;
}

RunResult run(const io::Scenario& s, const testing::TempDir& dir, const std::string& tag,
              int threads = 2) {
  return testing::runScenario(s, dir.file(s.name + "_" + tag), threads);
}

// Every region at every phase end; returns the largest share difference (pp).
double expectAgreement(const RunResult& ref, const RunResult& other, const std::string& what) {
  double worst_pp = 0;
  EXPECT_EQ(ref.phases.size(), other.phases.size());
  for (std::size_t p = 0; p < ref.phases.size() && p < other.phases.size(); ++p) {
    const io::PhaseSnapshot& a = ref.phases[p];
    const io::PhaseSnapshot& b = other.phases[p];
    EXPECT_TRUE(a.reached() && b.reached()) << what << ": " << a.name;
    EXPECT_EQ(a.regions.size(), b.regions.size()) << what;
    if (!a.reached() || !b.reached() || a.regions.size() != b.regions.size()) continue;
    for (std::size_t r = 0; r < a.regions.size(); ++r) {
      const RegionResult& x = a.regions[r];
      const RegionResult& y = b.regions[r];
      if (x.axis.F.norm() < kUnresolved_N && y.axis.F.norm() < kUnresolved_N) continue;
      const double d_pp = std::abs(x.vertical_share_pct - y.vertical_share_pct);
      worst_pp = std::max(worst_pp, d_pp);
      EXPECT_LE(d_pp, kShareBound_pp) << what << ": " << a.name << " " << x.region << " share "
                                      << x.vertical_share_pct << " vs " << y.vertical_share_pct;
      const double F_ref = x.axis.F.norm(), F = y.axis.F.norm();
      EXPECT_LE(std::abs(F - F_ref), kForceBound * F_ref)
          << what << ": " << a.name << " " << x.region << " |F| " << F_ref << " N vs " << F << " N";
    }
  }
  return worst_pp;
}

// Scenarios that ask for static equilibrium under loads too small for a dynamic run to settle
// within the scenario's own duration: the bite plate's passive muscle forces (~0.5 N) against the
// jaw's mass damping. Their dynamic runs are compared with each other (implicit against explicit)
// and their quasi-static equilibrium with a dynamic run given time to settle (the test below).
const std::vector<std::string> kStaticOnly = {"human_f1_bite_plate"};

// The largest difference of any loaded region's share at any phase end (pp).
double maxShareDiff_pp(const RunResult& a, const RunResult& b) {
  double worst = 0;
  for (std::size_t p = 0; p < a.phases.size() && p < b.phases.size(); ++p)
    for (std::size_t r = 0; r < a.phases[p].regions.size(); ++r) {
      const RegionResult& x = a.phases[p].regions[r];
      const RegionResult& y = b.phases[p].regions[r];
      if (x.axis.F.norm() < kUnresolved_N && y.axis.F.norm() < kUnresolved_N) continue;
      worst = std::max(worst, std::abs(x.vertical_share_pct - y.vertical_share_pct));
    }
  return worst;
}

class CrossCheck : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossCheck, ImplicitIntegratorsAgreeWithTheExplicitReference) {
  testing::TempDir dir;
  const std::string name = GetParam();
  const RunResult ref = run(scenarioWith(name, IntegratorKind::kExplicit), dir, "explicit");
  const RunResult imp = run(scenarioWith(name, IntegratorKind::kImplicit), dir, "implicit");
  RecordProperty("implicit_max_pp", std::to_string(expectAgreement(ref, imp, name + " implicit")));
  const IntegratorKind chosen =
      io::loadScenario(sourcePath("scenarios/" + name + ".yaml")).time.integrator;
  const bool static_only =
      std::find(kStaticOnly.begin(), kStaticOnly.end(), name) != kStaticOnly.end();
  if (chosen == IntegratorKind::kQuasiStatic && !static_only) {
    const RunResult qs = run(scenarioWith(name, chosen), dir, "quasi_static");
    RecordProperty("quasi_static_max_pp",
                   std::to_string(expectAgreement(ref, qs, name + " quasi_static")));
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, CrossCheck, ::testing::ValuesIn(scenarioNames()));

TEST(CrossCheck, BitePlateEquilibriumIsWhereTheDynamicRunSettles) {
  // The bite plate's 0.1 s is its quasi-static load path; the explicit run is still far from rest
  // then (29 pp on the plate's share, measured) and approaches the equilibrium as it is given
  // time: within 1.3 pp at 3 s, still moving (passive forces of ~0.5 N against mass damping, and
  // friction on the plate keeps some of the path). Bounds: at 3 s at least 5 times closer than
  // at 0.1 s, and within 2 pp.
  testing::TempDir dir;
  const RunResult qs =
      run(scenarioWith("human_f1_bite_plate", IntegratorKind::kQuasiStatic), dir, "quasi_static");
  io::Scenario early = scenarioWith("human_f1_bite_plate", IntegratorKind::kExplicit);
  io::Scenario late = early;
  late.time.duration_s = 3.0;
  late.time.output_interval_s = 0.1;
  const double d_early = maxShareDiff_pp(qs, run(early, dir, "explicit_0.1s"));
  const double d_late = maxShareDiff_pp(qs, run(late, dir, "explicit_3s"));
  RecordProperty("explicit_vs_quasi_static_pp_at_0.1s_and_3s",
                 std::to_string(d_early) + " " + std::to_string(d_late));
  EXPECT_LT(d_late, d_early / 5) << d_early << " pp at 0.1 s, " << d_late << " pp at 3 s";
  EXPECT_LT(d_late, 2.0);
}

TEST(CrossCheck, EveryShippedScenarioIsChecked) {
  // Every scenarios/*.yaml is an instance above; the muscle-driven F1 cases among them.
  const std::vector<std::string> all = scenarioNames();
  EXPECT_GE(all.size(), 10u);
  for (const char* name : {"human_f1_chewing", "human_f1_implants_46_47", "human_f1_molar_bite",
                           "human_f1_muscle_clench", "human_f1_premolar_bite_no_46_47"})
    EXPECT_NE(std::find(all.begin(), all.end(), name), all.end()) << name;
}

TEST(CrossCheck, RunsAreBitwiseIdenticalOnOneAndTwoThreadsForEveryIntegrator) {
  testing::TempDir dir;
  for (IntegratorKind kind :
       {IntegratorKind::kExplicit, IntegratorKind::kImplicit, IntegratorKind::kQuasiStatic}) {
    const io::Scenario s = scenarioWith("human_grinding", kind);
    const std::string tag = kIntegratorNames[static_cast<int>(kind)];
    const RunResult one = run(s, dir, tag + "_1", 1);
    const RunResult two = run(s, dir, tag + "_2", 2);
    const std::string a = testing::readFile(one.dir + "/resultants.csv");
    ASSERT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == testing::readFile(two.dir + "/resultants.csv")) << tag;
    EXPECT_TRUE(testing::readFile(one.dir + "/pose.csv") ==
                testing::readFile(two.dir + "/pose.csv"))
        << tag;
  }
}

TEST(CrossCheck, WithoutFrictionQuasiStaticAgreesWhereFrictionKeepsThePath) {
  // The human jaw's clench at mu = 0.1 ends 0.5 pp away from the dynamic reference when stepped
  // quasi-statically (its premolars: 7.3 against 7.8 %), because where friction holds the teeth
  // depends on how they landed. At mu = 0 the end state is the same whatever the path.
  testing::TempDir dir;
  io::Scenario ref = scenarioWith("human_grinding", IntegratorKind::kExplicit);
  for (io::PairSettings& p : ref.pairs) p.law.friction.mu = 0;
  io::Scenario qs = ref;
  qs.time.integrator = IntegratorKind::kQuasiStatic;
  expectAgreement(run(ref, dir, "explicit_mu0"), run(qs, dir, "quasi_static_mu0"),
                  "human_grinding quasi_static, mu = 0");
}

}  // namespace
}  // namespace quern
