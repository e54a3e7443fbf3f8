// quern rehab on the functional-crown study (studies/human_crown_46_functional.yaml): the generic
// crown on F1's 46, built proud, is carved by the envelope its antagonists sweep along the
// mastication curve. Along the same motion the carved crown must not interfere past the study's
// tolerance at any output time (its kinematic run's interference.csv), where the uncarved one
// does; in the muscle clench it must keep at least half of 36's share; the carved mesh must be a
// valid solid, and the removed material must be written per vertex.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/cli.h"
#include "tests/support/run_scenario.h"

namespace quern {
namespace {

using testing::sourcePath;

// One run of the study (22 s on the 2-core host) for all the checks: each TEST of a discovered
// gtest file runs in its own process.
TEST(FunctionalCrownCommand, CarvesTheCrownFreeOfInterferenceAndKeepsItsClenchShare) {
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "rehab " + sourcePath("studies/human_crown_46_functional.yaml") + " --out " + dir.file("fgp"),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j =
      nlohmann::json::parse(testing::readFile(dir.file("fgp/functional_crown.json")));

  const nlohmann::json& m = j["motion"];
  // The uncarved crown, 0.61 mm proud at rest, interferes by more than a tenth of a millimetre
  // along the curve: the check below could fail.
  EXPECT_GT(m["generic_max_depth_mm"].get<double>(), 0.1);
  // The study's tolerance (0.01 mm), at every output time of the carved case's kinematic run.
  EXPECT_LE(m["carved_max_depth_mm"].get<double>(), m["tolerance_mm"].get<double>());

  const nlohmann::json& c = j["clench"];
  const double contralateral = c["carved_T36_share_pct"].get<double>();
  EXPECT_GT(contralateral, 0.0);
  // The bound: the carved crown keeps >= 50 % of 36's share in the clench.
  EXPECT_GE(c["carved_share_pct"].get<double>(), 0.5 * contralateral);

  const nlohmann::json& k = j["carving"];
  EXPECT_TRUE(k["closed_solid"].get<bool>());
  EXPECT_EQ(k["flipped_triangles"].get<int>(), 0);
  EXPECT_GT(k["volume_removed_mm3"].get<double>(), 0.0);
  EXPECT_GT(k["carved_vertices"].get<int>(), 0);
  EXPECT_LT(k["carved_vertices"].get<int>(), k["vertices"].get<int>());  // the base stays
  const std::string vtk = testing::readFile(dir.file("fgp/carved_T46.vtk"));
  EXPECT_NE(vtk.find("SCALARS removed_mm double 1"), std::string::npos);
  // The derived scenarios for quern compare are written beside the mesh.
  EXPECT_FALSE(testing::readFile(dir.file("fgp/carved_clench.yaml")).empty());
}

}  // namespace
}  // namespace quern
