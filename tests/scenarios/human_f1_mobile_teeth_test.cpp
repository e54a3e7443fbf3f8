// Tier 3: the F1 muscle clench with the lower premolars and molars on their PDL
// (scenarios/human_f1_muscle_clench_mobile.yaml) against the rigid clench
// (human_f1_muscle_clench.yaml): the intrusions, the shift of the bite, the jaw's equilibrium,
// determinism across thread counts, and mobility off giving today's bytes. Read back from the
// runs' CSV files.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "engine/dynamics/pdl_law.h"
#include "engine/dynamics/tooth_roots.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using testing::RunResult;
using testing::share;
using testing::sourcePath;

double number(const std::map<std::string, std::string>& row, const std::string& column) {
  return std::stod(row.at(column));
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class HumanF1MobileTeeth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<testing::TempDir>();
    const std::string rigid = sourcePath("scenarios/human_f1_muscle_clench.yaml");
    const std::string mobile = sourcePath("scenarios/human_f1_muscle_clench_mobile.yaml");
    runs_["rigid"] = testing::runScenarioFile(rigid, dir_->file("rigid"));
    runs_["mobile_1"] = testing::runScenarioFile(mobile, dir_->file("mobile_1"), 1);
    runs_["mobile_2"] = testing::runScenarioFile(mobile, dir_->file("mobile_2"), 2);
    io::Scenario explicit_run = io::loadScenario(mobile);
    explicit_run.time.integrator = IntegratorKind::kExplicit;  // the base's dt_s: 20 us
    runs_["explicit"] = testing::runScenario(explicit_run, dir_->file("explicit"));
    // The key given with no tooth: mobility off.
    io::Scenario off = io::loadScenario(rigid);
    io::applyScenarioKeys(off, YAML::Load("teeth: {mobile: []}"), "<test>", sourcePath("."));
    runs_["off"] = testing::runScenario(off, dir_->file("off"));
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static const RunResult& run(const std::string& name) { return runs_.at(name); }
  static std::unique_ptr<testing::TempDir> dir_;
  static std::map<std::string, RunResult> runs_;
};
std::unique_ptr<testing::TempDir> HumanF1MobileTeeth::dir_;
std::map<std::string, RunResult> HumanF1MobileTeeth::runs_;

TEST_F(HumanF1MobileTeeth, EachLoadedToothIntrudesAsItsPdlCarriesItsLoad) {
  ASSERT_EQ(run("mobile_1").model().mobile_teeth.size(), 10u);
  int loaded = 0;
  for (const auto& row : testing::readCsv(run("mobile_1").dir + "/teeth.csv")) {
    if (number(row, "time_s") != 0.2 || row.at("intrusion_um").empty()) continue;
    const double F = number(row, "F_N"), delta = number(row, "intrusion_um") * 1e-6;
    const int fdi = static_cast<int>(number(row, "tooth_fdi"));
    if (F < 10.0) continue;
    ++loaded;
    // The PDL carries the load's axial part: at most the whole load (1e-3 for the tooth's
    // residual of 1e-6 N and the CSV's digits), and at least half of it (the F1 bite is within
    // 60 degrees of the teeth's axes; measured 0.85-1.0).
    const double F_pdl = pdlIntrusionForce(lowerToothPdl(fdi), delta).value;
    EXPECT_LE(F_pdl, F * (1 + 1e-3)) << "T" << fdi;
    EXPECT_GE(F_pdl, 0.5 * F) << "T" << fdi;
    // Tens of micrometres: the exponential Ogden law holds 30-160 N within 16-22 um; 10 and 30 um
    // bound it by more than its stiffening length (2 h / alpha = 2.2 um) each side.
    EXPECT_GT(delta, 10e-6) << "T" << fdi;
    EXPECT_LT(delta, 30e-6) << "T" << fdi;
    RecordProperty("T" + std::to_string(fdi) + "_intrusion_um", std::to_string(delta * 1e6));
  }
  EXPECT_GE(loaded, 8);
  // Every tooth solve of the run converged (to 1e-6 N and 1e-9 N m, mobile_tooth.h).
  const nlohmann::json summary =
      nlohmann::json::parse(bytes(run("mobile_1").dir + "/summary.json"));
  EXPECT_EQ(summary.at("mobile_teeth").at("unconverged_solves").get<long>(), 0);
}

TEST_F(HumanF1MobileTeeth, IntrudingPosteriorTeethShiftTheBiteForward) {
  const io::PhaseSnapshot& r = run("rigid").phase("clench");
  const io::PhaseSnapshot& m = run("mobile_1").phase("clench");
  auto posterior = [](const io::PhaseSnapshot& p) {
    return (share(p, "premolars") + share(p, "molars")) / share(p, "teeth");
  };
  // Measured: the posterior teeth's part of the bite falls from 97.9 % to 92.6 % and the rigid
  // incisors' rises from 2.0 % to 7.4 %: the molars and premolars sink ~19 um into their sockets
  // and the rigid incisors take up the difference. Bounds: a fall of 2 to 10 pp, about the
  // measured 5.3 pp, keeping the 85 % posterior bound.
  const double fall_pp = 100 * (posterior(r) - posterior(m));
  EXPECT_GT(fall_pp, 2.0);
  EXPECT_LT(fall_pp, 10.0);
  EXPECT_GE(posterior(m), 0.85);
  EXPECT_GT(share(m, "incisors"), share(r, "incisors"));
  RecordProperty("posterior_fall_pp", std::to_string(fall_pp));
}

TEST_F(HumanF1MobileTeeth, ClenchingJawIsInEquilibriumOnceTheLoadIsHeld) {
  // As for the rigid clench (human_f1_muscles_test): the teeth are massless, so the contact the
  // jaw gets from its displaced teeth balances the muscles within 1 % once the load is held.
  int held = 0;
  for (const auto& row : testing::readCsv(run("mobile_1").dir + "/pose.csv")) {
    if (number(row, "time_s") < 0.1) continue;
    ++held;
    Vec3 F_m, F_c;
    for (int k = 0; k < 3; ++k) {
      const std::string a(1, "xyz"[k]);
      F_m[k] = number(row, "muscles_F" + a + "_N");
      F_c[k] = number(row, "contact_F" + a + "_N");
    }
    EXPECT_LE((F_m + F_c).norm(), 0.01 * F_m.norm()) << "t = " << row.at("time_s");
  }
  EXPECT_GT(held, 40);
}

double intrusionAtEnd_um(const RunResult& r, const std::string& tooth) {
  const nlohmann::json summary = nlohmann::json::parse(bytes(r.dir + "/summary.json"));
  return summary.at("mobile_teeth").at("at_end").at(tooth).at("intrusion_um").get<double>();
}

TEST_F(HumanF1MobileTeeth, ExplicitPathAgreesWithTheImplicit) {
  // The teeth settled per step on Bullet's path against the implicit one with the teeth condensed
  // out of its Jacobian: the bounds the rigid integrator cross-check holds (0.5 pp per region;
  // measured under 0.1 pp), and the intrusion within 1 % (measured under 0.5 %).
  const io::PhaseSnapshot& i = run("mobile_1").phase("clench");
  const io::PhaseSnapshot& e = run("explicit").phase("clench");
  for (const char* region : {"incisors", "premolars", "molars", "LJ", "RJ"})
    EXPECT_NEAR(share(e, region), share(i, region), 0.5) << region;
  EXPECT_NEAR(intrusionAtEnd_um(run("explicit"), "T46"), intrusionAtEnd_um(run("mobile_1"), "T46"),
              0.01 * intrusionAtEnd_um(run("mobile_1"), "T46"));
}

TEST_F(HumanF1MobileTeeth, MobileRunIsTheSameOnOneAndTwoThreads) {
  for (const char* file : {"/teeth.csv", "/resultants.csv", "/pose.csv"})
    EXPECT_EQ(bytes(run("mobile_1").dir + file), bytes(run("mobile_2").dir + file)) << file;
}

TEST_F(HumanF1MobileTeeth, MobilityOffGivesTheRigidRunsBytes) {
  for (const char* file : {"/teeth.csv", "/resultants.csv", "/pose.csv", "/steps.csv"}) {
    const std::string rigid = bytes(run("rigid").dir + file);
    EXPECT_FALSE(rigid.empty()) << file;
    EXPECT_EQ(rigid, bytes(run("off").dir + file)) << file;
  }
}

}  // namespace
}  // namespace quern
