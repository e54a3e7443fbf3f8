// Tier 3: the real F1 jaw (../shared/anatomy/human-f1, read where QUERN_ANATOMY_DIR points or from
// the shared folder beside the repository): FDI numbering, the initial overlap, a static clench
// against the individualized seed's T-Scan finding, and a lateral excursion.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "engine/analysis/functional_surface.h"
#include "engine/analysis/occlusion_report.h"
#include "engine/io/model_builder.h"
#include "tests/support/bite_pattern.h"
#include "tests/support/run_scenario.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using testing::RunResult;
using testing::runScenarioFile;
using testing::sourcePath;

const char* kClench = "tests/validation/human_f1_clench.yaml";
const char* kGrinding = "tests/validation/human_f1_grinding.yaml";

using testing::region;
using testing::share;

class HumanF1 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    generators::registerProjectGenerators();
    const std::string anatomy =
        std::filesystem::path(QUERN_SOURCE_DIR).parent_path() / "shared" / "anatomy" / "human-f1";
    if (!std::getenv("QUERN_ANATOMY_DIR")) {
      ASSERT_TRUE(std::filesystem::exists(anatomy))
          << "the F1 meshes are not at " << anatomy << " (set QUERN_ANATOMY_DIR)";
    }
    dir_ = std::make_unique<testing::TempDir>();
    clench_ = runScenarioFile(sourcePath(kClench), dir_->file("clench"));
    grinding_ = runScenarioFile(sourcePath(kGrinding), dir_->file("grinding"));
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::unique_ptr<testing::TempDir> dir_;
  static RunResult clench_, grinding_;
};
std::unique_ptr<testing::TempDir> HumanF1::dir_;
RunResult HumanF1::clench_, HumanF1::grinding_;

TEST_F(HumanF1, TeethAreNumberedByQuadrantAndPlaceInTheArch) {
  const io::BuiltModel built = io::buildModel(io::loadScenario(sourcePath(kClench)));
  // F1 frame: x the subject's left, y posterior, z superior; the incisors lie at y ~ -48 mm.
  std::map<int, Vec3> centroid;
  for (const Part& p : built.parts.parts) {
    const auto fdi = toothNumber(p.region);
    if (!fdi) continue;
    Vec3 c = Vec3::Zero();
    for (const Vec3& v : p.mesh_W.vertices) c += v;
    centroid[*fdi] = c / static_cast<double>(p.mesh_W.vertexCount());
  }
  ASSERT_EQ(centroid.size(), 32u);
  for (const auto& [fdi, c] : centroid) {
    const int quadrant = fdi / 10, position = fdi % 10;
    EXPECT_EQ(c.x() > 0, quadrant == 2 || quadrant == 3) << "T" << fdi << " on the wrong side";
    if (position > 1) {
      // Along the arch from the midline: each tooth lies behind its mesial neighbour.
      EXPECT_GT(c.y(), centroid.at(fdi - 1).y()) << "T" << fdi << " not distal of T" << fdi - 1;
    }
  }
  // Upper teeth above their lower antagonists.
  for (int q : {1, 2})
    for (int pos = 1; pos <= 8; ++pos)
      EXPECT_GT(centroid.at(10 * q + pos).z(), centroid.at(10 * (q == 1 ? 4 : 3) + pos).z());
}

TEST_F(HumanF1, TheInitialOverlapIsFoundAndCleared) {
  const io::BuiltModel built = io::buildModel(io::loadScenario(sourcePath(kClench)));
  const PenetrationReport& rest = built.penetration_at_rest;
  // The anatomy README: 1,298 of the 8,067 lower-tooth vertices lie inside upper teeth, up to
  // about 1.5 mm deep (by nearest-vertex and inside tests). Exact point-to-surface distance and
  // inside test: within 5 % of that count; depth 1.0-1.6 mm (the distance to the surface is never
  // more than the distance to the nearest vertex).
  std::size_t lower_in_upper = 0;
  for (const auto& [pass, n] : rest.per_pass)
    if (pass == "teeth: lower nodes") lower_in_upper = n;
  EXPECT_NEAR(static_cast<double>(lower_in_upper), 1298.0, 0.05 * 1298.0);
  EXPECT_GE(rest.deepest_m, 1.0e-3);
  EXPECT_LE(rest.deepest_m, 1.6e-3);
  EXPECT_EQ(rest.deepest_label.substr(0, 2),
            "T2");                            // an upper-left tooth (the F1 overlap is posterior)
  EXPECT_GT(built.opened_m, rest.deepest_m);  // along the clench axis it takes more than the depth
  EXPECT_EQ(built.penetration_at_start.nodes, 0u);
}

TEST_F(HumanF1, OcclusalSurfacesAndCondylesLieOnMonsonsSphereAboveTheJaw) {
  // Monson (1920): the lower occlusal surfaces and the condyles lie on one sphere of about four
  // inches (101.6 mm) centred above the occlusal plane; adult measurements span 90-110 mm. The
  // goat seed (its Fig. 7) finds its joint surfaces on a sphere too, so the two can be compared.
  const Model& model = clench_.model();
  constexpr double kFunctionalBand_m = 2e-3;  // nodes this close to the antagonist, as quern info
  const SphereFit teeth =
      fitFunctionalSphere(model, Jaw::kLower, {"T3?", "T4?"}, kFunctionalBand_m);
  const SphereFit monson =
      fitFunctionalSphere(model, Jaw::kLower, {"T3?", "T4?", "LJ", "RJ"}, kFunctionalBand_m);
  ASSERT_TRUE(teeth.valid && monson.valid);
  EXPECT_GE(monson.radius_m, 90e-3);
  EXPECT_LE(monson.radius_m, 110e-3);
  // Above the jaw (z superior): higher than the condyles' tops (~85 mm), over the midline.
  EXPECT_GT(monson.centre.z(), 100e-3);
  EXPECT_NEAR(monson.centre.x(), 0.0, 5e-3);
  RecordProperty("monson_radius_mm", std::to_string(monson.radius_m * 1e3));
}

TEST_F(HumanF1, StaticClenchIsCarriedByThePosteriorTeeth) {
  // The individualized seed's T-Scan: premolars and molars carry the bite, incisors about none;
  // left and right within 20 % of each other (the bound for a real, asymmetric jaw).
  testing::expectPosteriorClench(clench_.phase("clench"), 0.20);
}

TEST_F(HumanF1, RightExcursionLoadsTheWorkingSideAndNamesTheGuidingTeeth) {
  const io::PhaseSnapshot& p = grinding_.phase("excursion");
  const double left = share(p, "LDA"), right = share(p, "RDA");
  ASSERT_GT(left + right, 5.0);
  EXPECT_GE(right / (left + right),
            0.70);                         // the working (right) side carries most of the arch load
  EXPECT_LE(left / (left + right), 0.05);  // the balancing side loses contact or nearly so
  const Guidance g = classifyGuidance(reduceOcclusion(grinding_.model(), p.regions),
                                      leftDirection(grinding_.model()), p.control_displacement_W);
  EXPECT_EQ(g.working_side, "right");
  ASSERT_FALSE(g.guiding_teeth.empty());
  for (int fdi : g.guiding_teeth)
    EXPECT_EQ(fdi / 10, 4) << "T" << fdi << " is not a lower right tooth";
  RecordProperty("guidance", g.kind);
}

}  // namespace
}  // namespace quern
