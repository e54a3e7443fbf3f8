// Tier 3: scenarios/human_grinding.yaml on the project's parametric human jaw: the static clench
// against the individualized seed's T-Scan pattern and against static equilibrium, the lateral
// excursion's working side and guidance report, and the per-tooth outputs (teeth.csv, the
// virtual T-Scan) a user reads.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/analysis/occlusion_report.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using testing::RunResult;
using testing::sourcePath;

const RegionResult& region(const io::PhaseSnapshot& p, const std::string& name) {
  for (const RegionResult& r : p.regions)
    if (r.region == name) return r;
  throw std::runtime_error("no region " + name);
}
double share(const io::PhaseSnapshot& p, const std::string& name) { return region(p, name).vertical_share_pct; }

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
  const io::PhaseSnapshot& p = run_.phase("clench");
  const double teeth = share(p, "incisors") + share(p, "canines") + share(p, "premolars") + share(p, "molars");
  ASSERT_GT(teeth, 5.0);
  EXPECT_GE((share(p, "premolars") + share(p, "molars")) / teeth, 0.85);
  EXPECT_LE(share(p, "incisors") / teeth, 0.01);
  // The generated jaw is an exact mirror image: left and right agree to the solver's symmetry
  // (1 % of their mean covers the summation order of the forces).
  const double left = share(p, "LDA"), right = share(p, "RDA");
  EXPECT_NEAR(left, right, 0.01 * 0.5 * (left + right));
  EXPECT_GT(share(p, "LJ"), 10.0);
  EXPECT_GT(share(p, "RJ"), 10.0);
}

TEST_F(HumanGrinding, ClenchIsInStaticEquilibriumWithTheSprings) {
  // Settled, the contact forces (teeth and both joints) balance the three springs' 300 N along the
  // clench axis. The springs relax by k x (closure) while the jaw settles: 3 x 10 kN/m over well
  // under 0.1 mm is under 3 N, 1 % of the force, the tolerance here.
  const io::PhaseSnapshot& p = run_.phase("clench");
  // The reported forces are those the lower jaw exerts on the upper (docs/outputs.md): along the
  // clench axis, the springs' pull passed on through the contacts.
  const Vec3 axis = run_.model().vertical_W;
  const double contact_N = (region(p, "teeth").axis.F + region(p, "LJ").axis.F + region(p, "RJ").axis.F).dot(axis);
  EXPECT_NEAR(contact_N, run_.model().initialClenchForce_N(), 0.01 * run_.model().initialClenchForce_N());
}

TEST_F(HumanGrinding, ExcursionToTheRightMakesItTheWorkingSideAndNamesItsGuidance) {
  const io::PhaseSnapshot& p = run_.phase("excursion");
  const Guidance g = classifyGuidance(reduceOcclusion(run_.model(), p.regions), leftDirection(run_.model()), p.control_displacement_W);
  EXPECT_EQ(g.working_side, "right");
  ASSERT_FALSE(g.guiding_teeth.empty());
  for (int fdi : g.guiding_teeth) EXPECT_EQ(fdi / 10, 4) << "T" << fdi << " is not a lower right tooth";
  // The right joint, on the working side, carries more than the left.
  EXPECT_GT(share(p, "RJ"), share(p, "LJ"));
  // Every balancing contact the report names is a loaded lower-left tooth.
  for (int fdi : g.balancing_contacts) {
    EXPECT_EQ(fdi / 10, 3) << "T" << fdi;
    EXPECT_GT(share(p, "T" + std::to_string(fdi)), 0.0) << "T" << fdi;
  }
}

TEST_F(HumanGrinding, TeethCsvIsTheVirtualTScan) {
  const auto rows = testing::readCsv(dir_->file("run/teeth.csv"));
  ASSERT_FALSE(rows.empty());
  for (const char* column : {"time_s", "tooth_fdi", "jaw", "Fx_N", "Fy_N", "Fz_N", "F_N", "share_pct", "contact_nodes"})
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
