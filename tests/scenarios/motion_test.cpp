// Tier 3: the jaw driven by motion (issue 12, docs/motion.md). The kinematic interference case on
// the parametric human jaw, and on the real F1 jaw (../shared/anatomy): the curve's occlusal end
// points where the first contact really is, the recorded motion end to end, and the guided mode
// against the force-driven clench.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/analysis/initial_penetration.h"
#include "engine/geometry/tooth_numbering.h"
#include "engine/io/model_builder.h"
#include "engine/io/run_recorder.h"
#include "tests/support/anatomy_dir.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"
#include "tools/generators/landmark_trajectory.h"

namespace quern {
namespace {

using testing::readCsv;
using testing::runScenarioFile;
using testing::sourcePath;

std::size_t rowsOf(const std::string& csv) {
  return readCsv(csv).size();
}

nlohmann::json readSummary(const std::string& dir) {
  std::ifstream in(std::filesystem::path(dir) / "summary.json");
  return nlohmann::json::parse(in);
}

// A crown on 46 built to touch its antagonist, raised 0.3 mm, the jaw held at rest: only T46 (and
// the upper teeth it meets) interfere, by 0.3 mm along the clench axis. 0.02 mm: the crown's touch
// height is found on the antagonist's facets, and the deepest node samples the crown's 0.25 mm
// mesh near, not at, the first contact point; the depth along the cusp's normal is less (0.23 mm:
// the contact sits on a slope of about 40 degrees), which is why the vertical depth is the check.
TEST(Motion, RaisedCrownInterferesOnItsToothOnlyByTheRaise) {
  testing::TempDir dir;
  runScenarioFile(sourcePath("tests/scenarios/data/human_crown_46_raised_0p3.yaml"),
                  dir.file("run"));
  const auto rows = readCsv(dir.file("run/interference.csv"));
  ASSERT_FALSE(rows.empty());
  std::set<double> times;
  for (const auto& r : rows) {
    times.insert(std::stod(r.at("time_s")));
    const int fdi = std::stoi(r.at("tooth_fdi"));
    if (r.at("jaw") == "lower") {
      EXPECT_EQ(fdi, 46) << "a lower tooth other than the crown interferes";
      EXPECT_NEAR(std::stod(r.at("vertical_mm")), 0.3, 0.02);
    } else {
      EXPECT_TRUE(fdi == 16 || fdi == 15 || fdi == 17) << "T" << fdi << " is no antagonist of 46";
    }
  }
  EXPECT_EQ(times.size(), 6u);  // every output time of the 5 ms at 1 ms
}

class MotionF1 : public ::testing::Test {
 protected:
  void SetUp() override {
    generators::registerProjectGenerators();
    if (!std::filesystem::exists(testing::anatomyDir() / "human-f1"))
      GTEST_FAIL() << "the F1 meshes are not at " << testing::anatomyDir();
  }
};

// The teeth alone (the joints' seated layers touch by rounding): the independent check of the
// pass's kernel clearance by the brute-force initial-penetration scan.
Model teethOnly(const Model& model) {
  Model m = model;
  std::erase_if(m.pairs, [](const ContactPairModel& p) { return p.name != "teeth"; });
  for (std::size_t i = 0; i < m.pairs.size(); ++i)
    for (ContactPassModel& pass : m.pairs[i].passes) pass.region = static_cast<int>(i);
  return m;
}

TEST_F(MotionF1, EndPointsAreWhereTheTeethFirstMeet) {
  const io::BuiltModel built =
      io::buildModel(io::loadScenario(sourcePath("scenarios/human_f1_mastication_curve.yaml")));
  const MotionModel& m = built.model.motion;
  ASSERT_TRUE(m.end_points.found);
  EXPECT_EQ(m.end_points.contact_runs, 1);
  const Model teeth = teethOnly(built.model);
  const double skin = 1e-6;  // the scenario's end_points.skin_um
  for (const OcclusalEndPoint* e : {&m.end_points.closing, &m.end_points.opening}) {
    const auto at = [&](double phase) {
      return initialPenetration(
          teeth, m.joint_as_given.X_WL(curveDofValues(m.joint_as_given, m.curve, phase)));
    };
    const PenetrationReport end = at(e->phase), free = at(e->phase_free);
    EXPECT_GT(end.deepest_m, 0.0) << "no contact at the end point " << e->phase;
    EXPECT_LE(end.deepest_m, skin);
    EXPECT_EQ(free.nodes, 0u) << "the teeth overlap one step before the end point";
  }
}

// The shipped recording drives F1 end to end: every sample fits within the axiograph's noise, the
// recording splits into its four strokes (opening, protrusion, right, left; 2 s each) at the rests
// between them, and each stroke's incisor path matches the generated (noise-free) motion's over
// the same interval within 0.3 mm (three times the +-0.1 mm noise, as the fit's own rejection
// tolerance). A boundary may fall 0.1 s off the true 2 s joint: within that window the excursion
// is under the noise (tests/motion/stroke_split_test.cpp).
TEST_F(MotionF1, RecordedMotionDrivesTheJawEndToEnd) {
  testing::TempDir dir;
  runScenarioFile(sourcePath("scenarios/human_f1_recorded_motion.yaml"), dir.file("run"));
  const nlohmann::json j = readSummary(dir.file("run"))["motion"];
  EXPECT_EQ(j["recorded"]["rejected"], 0);
  EXPECT_LT(j["recorded"]["max_residual_mm"].get<double>(), 0.3);
  const generators::GeneratedLandmarkMotion truth = generators::generateF1LandmarkMotion();
  const Vec3 p_incisor_L = truth.p_L[0];
  ASSERT_EQ(j["cycles"].size(), 4u);
  for (std::size_t c = 0; c < 4; ++c) {
    const nlohmann::json& cj = j["cycles"][c];
    const double begin = cj["begin_s"], end = cj["end_s"];
    EXPECT_NEAR(begin, 2.0 * static_cast<double>(c), 0.1) << "stroke " << c;
    EXPECT_NEAR(end, 2.0 * static_cast<double>(c + 1), 0.1) << "stroke " << c;
    Vec3 lo = Vec3::Constant(1e9), hi = -lo;
    for (std::size_t k = 0; k < truth.X_WL.size(); ++k) {
      const double t = truth.recording.t_s[k];
      if (t < begin || t > end) continue;
      const Vec3 p = truth.X_WL[k] * p_incisor_L;
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    EXPECT_NEAR(cj["incisor"]["height_mm"].get<double>(), (hi - lo).z() * 1e3, 0.3) << c;
    EXPECT_NEAR(cj["incisor"]["width_mm"].get<double>(), (hi - lo).x() * 1e3, 0.3) << c;
  }
  EXPECT_GT(rowsOf(dir.file("run/pose.csv")), 1600u);

  // The run's own pose.csv drives the jaw again (motion: {poses}, io/pose_file.h): at the same
  // output times the jaw is where it was, within what 10 significant digits carry (1e-6 mm of a
  // ~50 mm coordinate), and the recording splits into the same strokes.
  const std::string derived = dir.write(
      "poses.yaml", "base: " + sourcePath("scenarios/human_f1_recorded_motion.yaml") +
                        "\nmotion: {mode: kinematic, poses: {file: " + dir.file("run/pose.csv") +
                        "}}\n");
  runScenarioFile(derived, dir.file("again"));
  const auto first = readCsv(dir.file("run/pose.csv")), again = readCsv(dir.file("again/pose.csv"));
  ASSERT_EQ(first.size(), again.size());
  for (std::size_t k = 0; k < first.size(); ++k)
    for (const char* c : {"NCx_mm", "NCy_mm", "NCz_mm", "qw", "qx", "qy", "qz"})
      ASSERT_NEAR(std::stod(again[k].at(c)), std::stod(first[k].at(c)), 1e-6)
          << c << " at t = " << first[k].at("time_s");
  const nlohmann::json cycles = readSummary(dir.file("again"))["motion"]["cycles"];
  ASSERT_EQ(cycles.size(), 4u);
  for (std::size_t c = 0; c < 4; ++c)
    EXPECT_NEAR(cycles[c]["begin_s"].get<double>(), j["cycles"][c]["begin_s"].get<double>(), 0.021);
}

// The guide pulling toward a pose inside the teeth, with the wrench the clench springs exert at the
// start and their translational stiffness (3 x 10000 N/m; the rotational 75 N m/rad is about
// theirs, 2 x 10000 N/m x (66 mm)^2 = 87 N m/rad): the bite settles as under the springs. 2 pp:
// the springs' wrench changes with the jaw's settling (0.1 mm against 10 mm of pre-strain: 1 %)
// differently from the guide's, and the shares of a 300 N bite follow the wrench.
TEST_F(MotionF1, GuidedModeMatchesTheForceDrivenClench) {
  testing::TempDir dir;
  const io::Scenario s = io::loadScenario(sourcePath("tests/validation/human_f1_clench.yaml"));
  const testing::RunResult clench = testing::runScenario(s, dir.file("clench"));

  io::BuiltModel guided = io::buildModel(s);
  Model& model = guided.model;
  const Iso3 X0 = model.lower_body.X_WL0;
  Vec3 F = Vec3::Zero(), T = Vec3::Zero();
  for (const ClenchSpring& sp : model.springs) {
    const Vec3 f = sp.force_W(X0);
    F += f;
    T += (X0 * sp.p_LN - X0.translation()).cross(f);
  }
  model.springs.clear();
  MotionModel& m = model.motion;
  m.mode = MotionModel::Mode::kGuided;
  m.source = MotionModel::Source::kRecorded;
  m.guide.stiffness_N_per_m = Vec3::Constant(3e4);
  RecordedPose target;
  target.accepted = true;
  target.X_WL = X0;
  target.X_WL.translation() += F / 3e4;
  const Vec3 e = T.cwiseQuotient(m.guide.stiffness_N_m_per_rad);
  target.X_WL.linear() =
      Eigen::AngleAxisd(e.norm(), e.normalized()).toRotationMatrix() * X0.linear();
  m.recorded.samples = {target};
  io::RunRecorder recorder(guided, s, dir.file("guided"));
  Simulation sim(model, &recorder);
  io::runToEnd(sim, recorder);

  const io::PhaseSnapshot& a = clench.phase("clench");
  const io::PhaseSnapshot& b = recorder.phases().front();
  int teeth = 0;
  for (const RegionResult& r : a.regions) {
    if (!toothNumber(r.region)) continue;
    ++teeth;
    EXPECT_NEAR(testing::share(b, r.region), r.vertical_share_pct, 2.0) << r.region;
  }
  EXPECT_EQ(teeth, 32);
  // The split between the teeth and the joints too, and the teeth carry a real bite in both.
  for (const char* r : {"teeth", "LJ", "RJ"})
    EXPECT_NEAR(testing::share(b, r), testing::share(a, r), 2.0) << r;
  EXPECT_GT(testing::share(a, "teeth"), 10.0);
  EXPECT_TRUE(std::filesystem::exists(dir.file("guided/guide.csv")));
}

}  // namespace
}  // namespace quern
