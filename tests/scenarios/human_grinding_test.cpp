// Tier 3: scenarios/human_grinding.yaml on the project's parametric human jaw: the static clench
// against the individualized seed's T-Scan pattern and against static equilibrium, the lateral
// excursion's working side and guidance report, and the per-tooth outputs (teeth.csv, the
// virtual T-Scan) a user reads.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/analysis/occlusion_report.h"
#include "tests/support/bite_pattern.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using testing::RunResult;
using testing::sourcePath;

using testing::region;
using testing::share;

class HumanGrinding : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<testing::TempDir>();
    run_ = testing::runScenarioFile(sourcePath("scenarios/human_grinding.yaml"), dir_->file("run"));
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::unique_ptr<testing::TempDir> dir_;
  static RunResult run_;
};
std::unique_ptr<testing::TempDir> HumanGrinding::dir_;
RunResult HumanGrinding::run_;

TEST_F(HumanGrinding, StaticClenchIsCarriedByThePosteriorTeethAndBothJoints) {
  // The generated jaw is an exact mirror image: left and right agree to the solver's symmetry
  // (1 % of their mean covers the summation order of the forces).
  testing::expectPosteriorClench(run_.phase("clench"), 0.01);
}

TEST_F(HumanGrinding, ClenchIsInStaticEquilibriumWithTheSprings) {
  // Settled, the contact forces (teeth and both joints) balance the three springs' 300 N along the
  // clench axis. The springs relax by k x (closure) while the jaw settles: 3 x 10 kN/m over well
  // under 0.1 mm is under 3 N, 1 % of the force, the tolerance here.
  const io::PhaseSnapshot& p = run_.phase("clench");
  // The reported forces are those the lower jaw exerts on the upper (docs/outputs.md): along the
  // clench axis, the springs' pull passed on through the contacts.
  const Vec3 axis = run_.model().vertical_W;
  const double contact_N =
      (region(p, "teeth").axis.F + region(p, "LJ").axis.F + region(p, "RJ").axis.F).dot(axis);
  EXPECT_NEAR(contact_N, run_.model().initialClenchForce_N(),
              0.01 * run_.model().initialClenchForce_N());
}

TEST_F(HumanGrinding, ExcursionToTheRightIsCanineGuidedAndDiscludesTheBalancingSide) {
  // Laterotrusion with canine guidance (Okeson, Management of Temporomandibular Disorders and
  // Occlusion, ch. 5): the working canine carries the excursion and lifts the posterior teeth
  // apart, the balancing side most of all. 5 % allows a grazing contact.
  const io::PhaseSnapshot& p = run_.phase("excursion");
  const OcclusionReport o = reduceOcclusion(run_.model(), p.regions);
  const Guidance g = classifyGuidance(o, leftDirection(run_.model()), p.control_displacement_W);
  EXPECT_EQ(g.working_side, "right");
  EXPECT_EQ(g.kind, "canine guidance");
  EXPECT_EQ(g.guiding_teeth, std::vector<int>{43});
  EXPECT_TRUE(g.balancing_contacts.empty());
  ASSERT_GT(o.lower.total_vertical_N, 1.0);
  EXPECT_LE(o.lower.left_pct, 5.0);  // the balancing side loses contact or nearly so
  EXPECT_GE(o.lower.right_pct, 95.0);
  // The working joint carries more than the balancing one.
  EXPECT_GT(share(p, "RJ"), share(p, "LJ"));
}

TEST_F(HumanGrinding, TeethCsvIsTheVirtualTScan) {
  const auto rows = testing::readCsv(dir_->file("run/teeth.csv"));
  ASSERT_FALSE(rows.empty());
  for (const char* column :
       {"time_s", "tooth_fdi", "jaw", "Fx_N", "Fy_N", "Fz_N", "F_N", "share_pct", "contact_nodes"})
    ASSERT_TRUE(rows.front().count(column)) << column;
  // At every output time each jaw's shares add up to 100 % when it bites, else to 0; 32 teeth.
  std::map<std::pair<std::string, std::string>, double> sums;
  std::map<std::pair<std::string, std::string>, int> counts;
  for (const auto& row : rows) {
    sums[{row.at("time_s"), row.at("jaw")}] += std::stod(row.at("share_pct"));
    ++counts[{row.at("time_s"), row.at("jaw")}];
  }
  for (const auto& [key, sum] : sums) {
    EXPECT_EQ(counts[key], 16) << key.first << " " << key.second;
    if (sum != 0.0) {
      EXPECT_NEAR(sum, 100.0, 1e-6) << key.first << " " << key.second;
    }
  }
  // summary.json: the first tooth to touch, and each phase's balance and guidance.
  const nlohmann::json s = nlohmann::json::parse(testing::readFile(dir_->file("run/summary.json")));
  EXPECT_TRUE(s["occlusion"]["first_contact"].contains("tooth"));
  EXPECT_EQ(s["phases"][1]["guidance"]["working_side"], "right");
  EXPECT_GT(s["run"]["sim_per_wall"].get<double>(), 0.0);
}

}  // namespace
}  // namespace quern
