// Tier 3: the unilateral molar bite of fe-kinetics-of-chewing-cycles.txt on the parametric human
// jaw and on its Table 5 subjects (studies/human_subjects_molar_bite.yaml: the jaw scaled, F1's
// muscle lines scaled with it), against the seed's figures: the 150 N bite of Table 4's final
// muscle forces, and the contralateral joint above the ipsilateral. Every figure is read back from
// the runs' CSV files. The seed's joint ratio at a 50 N bite (26 / 7.5) is recorded, not asserted:
// the README gives the figures (the original template's ratio is 37 % above the seed's).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/io/muscle_table.h"
#include "engine/io/study.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using testing::RunResult;
using testing::sourcePath;

// Each output time's force magnitude per region (on the upper jaw, N).
std::vector<std::map<std::string, double>> forcesThroughTime(const RunResult& run) {
  std::vector<std::map<std::string, double>> out;
  std::string last_t;
  for (const auto& row : testing::readCsv(run.dir + "/resultants.csv")) {
    if (out.empty() || row.at("time_s") != last_t) out.emplace_back(), last_t = row.at("time_s");
    out.back()[row.at("region")] =
        std::hypot(std::stod(row.at("Fx_N")), std::stod(row.at("Fy_N")), std::stod(row.at("Fz_N")));
  }
  return out;
}

class HumanSubjectsMolarBite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    generators::registerProjectGenerators();
    dir_ = std::make_unique<testing::TempDir>();
    const io::SweepStudy study =
        io::loadSweepStudy(sourcePath("studies/human_subjects_molar_bite.yaml"));
    for (const io::ParameterValues& values : study.combinations()) {
      const std::string name =
          "subject_" + std::to_string(static_cast<int>(values.at("subject").number));
      runs_.push_back(testing::runScenario(io::makeCase(study.cases, values), dir_->file(name)));
      names_.push_back(name);
    }
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::unique_ptr<testing::TempDir> dir_;
  static std::vector<RunResult> runs_;
  static std::vector<std::string> names_;
};
std::unique_ptr<testing::TempDir> HumanSubjectsMolarBite::dir_;
std::vector<RunResult> HumanSubjectsMolarBite::runs_;
std::vector<std::string> HumanSubjectsMolarBite::names_;

TEST_F(HumanSubjectsMolarBite, EverySubjectIsRun) {
  ASSERT_EQ(runs_.size(), 5u);  // the original and Table 5's four subjects
}

TEST_F(HumanSubjectsMolarBite, MuscleLinesScaleWithTheSubject) {
  // Subject 1 (60 x 106 x 69 mm against 87 x 117 x 71): every fixed origin is F1's table point
  // carried by the generator's scaling, to rounding.
  const RunResult& run = runs_.at(1);
  const Eigen::Affine3d& A = run.built->parts.template_to_W;
  ASSERT_LT(A.linear()(1, 1), 0.8);  // the length really shrinks (60 / 87)
  const io::MuscleTable table =
      io::readMuscleTable(std::string(QUERN_SHARED_DIR) + "/anatomy/human-f1/muscles_mm.csv");
  std::map<std::string, Vec3> origin;
  for (const io::MuscleTableRow& row : table.muscles) origin[row.tag.name] = row.p_origin_m;
  const Musculature& mus = *run.model().musculature;
  ASSERT_EQ(mus.muscles.size(), 12u);  // the closers of both sides
  for (const Muscle& m : mus.muscles) {
    const PathPoint& p = m.path.points().front();
    ASSERT_EQ(p.frame, PathFrame::kWorld) << m.tag.name;
    EXPECT_LT((p.p - A * origin.at(m.tag.name)).norm(), 1e-12) << m.tag.name;
  }
}

TEST_F(HumanSubjectsMolarBite, EachSubjectReachesTheSeedsBiteOnTheBolusAlone) {
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const auto f = forcesThroughTime(runs_[i]);
    const double bite = f.back().at("bolus");
    // Table 4's final forces give the seed a 150 N bite; the bound is 30 %.
    EXPECT_NEAR(bite, 150.0, 0.30 * 150.0) << names_[i];
    EXPECT_NEAR(f.back().at("teeth"), bite, 1e-6 * bite) << names_[i];  // no other tooth touches
    RecordProperty(names_[i] + "_bite_N", std::to_string(bite));
  }
}

TEST_F(HumanSubjectsMolarBite, TheContralateralJointCarriesMoreThroughoutTheBite) {
  // Section 7: the contralateral joint (left: the bolus is on 46) above the ipsilateral, at every
  // output once the bite carries 10 N, on every subject.
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    double ratio_at_50 = 0;
    int loaded = 0;
    for (const auto& x : forcesThroughTime(runs_[i])) {
      if (x.at("bolus") < 10.0) continue;
      ++loaded;
      EXPECT_GT(x.at("LJ"), x.at("RJ")) << names_[i];
      if (ratio_at_50 == 0 && x.at("bolus") >= 50.0) ratio_at_50 = x.at("LJ") / x.at("RJ");
    }
    EXPECT_GT(loaded, 50) << names_[i];
    ASSERT_GT(ratio_at_50, 0) << names_[i] << ": the bite never reaches 50 N";
    RecordProperty(names_[i] + "_contra_ipsi_ratio_at_50N", std::to_string(ratio_at_50));
  }
}

}  // namespace
}  // namespace quern
