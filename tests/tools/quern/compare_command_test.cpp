// quern compare on the goat's healthy jaw against the lower right arch 4 mm too low must state
// the seed's findings (Skirbutis et al. 2015): three contact zones at first, then roughly equal
// joint forces, and joint action points moved by 3-4 mm.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/cli.h"
#include "tests/support/run_scenario.h"

namespace quern {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::sourcePath;

TEST(CompareCommand, GoatHealthyAgainstTheLoweredArch) {
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "compare " + sourcePath("scenarios/goat_grinding.yaml") + " " +
          sourcePath("scenarios/goat_rda_lowered_4mm.yaml") + " --out " + dir.file("cmp"),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("goat_rda_lowered_4mm"));
  EXPECT_THAT(r.out, HasSubstr("3 contact zones (LDA, LJ, RJ)"));
  EXPECT_THAT(r.out, HasSubstr("4 contact zones (LDA, RDA, LJ, RJ)"));
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("cmp/compare.json")));
  EXPECT_EQ(j["first_load"]["goat_rda_lowered_4mm"]["zone_count"], 3);
  // "In both joints forces of approximately equal magnitude": within 20 % (ratio >= 0.8).
  EXPECT_GE(j["joint_balance"]["static_clench"]["goat_rda_lowered_4mm"]["ratio"].get<double>(),
            0.8);
  // "the coordinates of the point of action of the resultant change through 3-4 mm": on average
  // over the two joints, each between 2 and 5 mm (as in tests/scenarios/goat_study_test.cpp).
  const double lj =
      j["phases"]["static_clench"]["LJ"]["shift_mm"]["goat_rda_lowered_4mm"].get<double>();
  const double rj =
      j["phases"]["static_clench"]["RJ"]["shift_mm"]["goat_rda_lowered_4mm"].get<double>();
  EXPECT_GE(0.5 * (lj + rj), 3.0);
  EXPECT_LE(0.5 * (lj + rj), 4.0);
  for (const double shift : {lj, rj}) {
    EXPECT_GE(shift, 2.0);
    EXPECT_LE(shift, 5.0);
  }
  // Against the healthy jaw, the lowered arch touches later, and the right joint keeps its contact
  // to the end of the stroke.
  const nlohmann::json& vs = j["contact_vs_reference"]["goat_rda_lowered_4mm"];
  EXPECT_EQ(vs["first_contact_s"]["RDA"]["change"], "later") << vs.dump();
  EXPECT_GT(vs["first_contact_s"]["RDA"]["case_s"].get<double>(),
            vs["first_contact_s"]["RDA"]["reference_s"].get<double>());
  EXPECT_EQ(vs["phases"]["stroke"]["gains"], nlohmann::json({"RJ"})) << vs.dump();
  EXPECT_EQ(vs["phases"]["stroke"]["loses"], nlohmann::json::array()) << vs.dump();
  EXPECT_THAT(r.out, HasSubstr("Contact against goat_grinding"));
  EXPECT_THAT(r.out, HasSubstr("RDA later at"));
  // The points at the contact move as the seed's joint action points do: the pierce points of
  // the joints' central axes (on the fossae) by 2-5 mm each, as their contact centroids.
  for (const char* joint : {"LJ", "RJ"}) {
    const nlohmann::json& c = j["phases"]["static_clench"][joint];
    const double pierce = c["pierce_shift_mm"]["goat_rda_lowered_4mm"].get<double>();
    EXPECT_GE(pierce, 2.0) << joint;
    EXPECT_LE(pierce, 5.0) << joint;
    // Both points lie on the patch: they move together, within the patch's width (~1 mm).
    EXPECT_NEAR(pierce, c["centroid_shift_mm"]["goat_rda_lowered_4mm"].get<double>(), 1.0) << joint;
  }
  // The maxima over each phase, per case: the stroke's RDA carries most near its end.
  const nlohmann::json& stroke = j["maxima"]["stroke"]["goat_grinding"];
  EXPECT_GE(stroke["regions"]["RDA"]["max_pct"].get<double>(), 66.0) << stroke.dump();
  EXPECT_TRUE(stroke["balancing_side_pct"].is_null());  // no teeth: no guidance
  // The Markdown report says the same; the seed's action point shift only with its caveat.
  const std::string md = testing::readFile(dir.file("cmp/compare.md"));
  EXPECT_THAT(md, HasSubstr("3 contact zones"));
  EXPECT_THAT(md, HasSubstr("## Phase static_clench"));
  EXPECT_THAT(md, HasSubstr("pierce point shift mm | goat_rda_lowered_4mm centroid shift mm"));
  EXPECT_THAT(md, Not(HasSubstr("| action point shift")));
  EXPECT_THAT(md, HasSubstr("The seed's action point shift at the end of static_clench (the point "
                            "of the central axis nearest the origin; far from the origin it "
                            "slides along the axis"));
  EXPECT_THAT(md, HasSubstr("Maxima over stroke"));
  // quern plot on the comparison folder redraws the overlays there.
  std::filesystem::remove(dir.file("cmp/compare_fig5_vertical_shares.png"));
  const testing::CliResult plot = testing::runQuern("plot " + dir.file("cmp"), dir);
  EXPECT_EQ(plot.exit_code, 0) << plot.out << plot.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("cmp/compare_fig5_vertical_shares.png")));
}

TEST(CompareCommand, MissingTeethAndTheirCrownsAgainstTheFullDentition) {
  // The human jaw without 46 and 47, and with mirrored crowns built to occlusion on them, against
  // the full dentition: the gap takes 46/47 and their antagonists 16/17 out of the bite and moves
  // their load to the other teeth; the crowns bring the bite back.
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "compare " + sourcePath("scenarios/human_grinding.yaml") + " " +
          sourcePath("scenarios/human_missing_46_47.yaml") + " " +
          sourcePath("scenarios/human_crowns_46_47.yaml") + " --out " + dir.file("cmp"),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("cmp/compare.json")));
  const nlohmann::json& clench = j["phases"]["clench"];
  ASSERT_TRUE(clench.is_object()) << j["phases"].dump();
  auto share = [&](const std::string& region, const std::string& run_case) {
    return clench[region][run_case]["vertical_share_pct"].get<double>();
  };
  for (const char* tooth : {"T46", "T47", "T16", "T17"})
    EXPECT_GT(share(tooth, "human_grinding"), 1.0)
        << tooth << " carries load in the full dentition";
  // 46 and 47 are not in that model (null: absent, not a zero share); 16 and 17 are, out of the
  // bite.
  for (const char* tooth : {"T46", "T47"})
    EXPECT_TRUE(clench[tooth]["human_missing_46_47"].is_null())
        << tooth << " is absent without 46/47";
  for (const char* tooth : {"T16", "T17"})
    EXPECT_EQ(share(tooth, "human_missing_46_47"), 0.0)
        << tooth << " is out of the bite without 46/47";
  // The load moves to the remaining right premolars.
  EXPECT_GT(share("T44", "human_missing_46_47"), share("T44", "human_grinding"));
  // Every tooth and region within 5 percentage points of the full dentition with the crowns (the
  // issue's criterion for a restoration).
  for (const auto& [region, cases] : clench.items()) {
    // The crowns restore every region of the full dentition.
    ASSERT_FALSE(cases["human_crowns_46_47"].is_null()) << region;
    ASSERT_FALSE(cases["human_grinding"].is_null()) << region;
    EXPECT_NEAR(share(region, "human_crowns_46_47"), share(region, "human_grinding"), 5.0)
        << region;
  }
  const std::string md = testing::readFile(dir.file("cmp/compare.md"));
  EXPECT_THAT(md, HasSubstr("human_missing_46_47"));
  EXPECT_THAT(md, HasSubstr("human_crowns_46_47"));
  // The full dentition's balancing contact early in the excursion (summary.json's maxima) is in
  // the comparison, with its time, though the excursion ends in canine guidance.
  const nlohmann::json& balancing =
      j["maxima"]["excursion"]["human_grinding"]["balancing_side_pct"];
  ASSERT_TRUE(balancing.is_object()) << j["maxima"].dump();
  EXPECT_GE(balancing["max_pct"].get<double>(), 90.0);
  EXPECT_THAT(md, HasSubstr("| balancing-side share |"));
}

// resultants.csv's row of a region at the output time of a phase end.
std::map<std::string, std::string> rowAt(
    const std::vector<std::map<std::string, std::string>>& rows, const std::string& region,
    double time_s) {
  // Output times are written with 10 significant digits: a phase end matches to far below a step.
  constexpr double kSameTime_s = 1e-9;
  for (const auto& row : rows)
    if (row.at("region") == region && std::abs(std::stod(row.at("time_s")) - time_s) < kSameTime_s)
      return row;
  ADD_FAILURE() << "no row of " << region << " at " << time_s << " s";
  return {};
}

Vec3 columns(const std::map<std::string, std::string>& row, const char* x, const char* y,
             const char* z) {
  return Vec3(std::stod(row.at(x)), std::stod(row.at(y)), std::stod(row.at(z)));
}

Vec3 vec(const nlohmann::json& j) {
  return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

TEST(CompareCommand, TheRunWithoutTeethFirstStillListsThemAndTheirContactAgainstIt) {
  // The reference lacks 46 and 47: the full dentition's rows of them are there all the same, in
  // chart order, with the reference shown as absent.
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "compare " + sourcePath("scenarios/human_missing_46_47.yaml") + " " +
          sourcePath("scenarios/human_grinding.yaml") + " --out " + dir.file("cmp"),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("cmp/compare.json")));
  const nlohmann::json& clench = j["phases"]["clench"];
  ASSERT_TRUE(clench.is_object()) << j["phases"].dump();
  for (const char* tooth : {"T46", "T47"}) {
    ASSERT_TRUE(clench.contains(tooth)) << tooth;
    EXPECT_TRUE(clench[tooth]["human_missing_46_47"].is_null()) << tooth;
    EXPECT_GT(clench[tooth]["human_grinding"]["vertical_share_pct"].get<double>(), 1.0) << tooth;
  }
  const std::string md = testing::readFile(dir.file("cmp/compare.md"));
  const std::size_t t45 = md.find("| T45 |"), t46 = md.find("| T46 | - | - | - |"),
                    t47 = md.find("| T47 | - | - | - |"), t48 = md.find("| T48 |");
  ASSERT_NE(t46, std::string::npos) << md;
  ASSERT_NE(t47, std::string::npos) << md;
  EXPECT_LT(t45, t46);
  EXPECT_LT(t46, t47);
  EXPECT_LT(t47, t48);

  // Against the reference, the full dentition has 46 and 47, and they and their antagonists 16
  // and 17 gain contact.
  const nlohmann::json& vs = j["contact_vs_reference"]["human_grinding"];
  EXPECT_EQ(vs["extra_regions"], nlohmann::json({"T46", "T47"})) << vs.dump();
  EXPECT_EQ(vs["missing_regions"], nlohmann::json::array()) << vs.dump();
  const std::vector<std::string> gains = vs["phases"]["clench"]["gains"];
  for (const char* tooth : {"T16", "T17", "T46", "T47"}) {
    EXPECT_NE(std::find(gains.begin(), gains.end(), tooth), gains.end()) << tooth << vs.dump();
    EXPECT_EQ(vs["first_contact_s"][tooth]["change"], "gains") << tooth;
    EXPECT_TRUE(vs["first_contact_s"][tooth]["reference_s"].is_null()) << tooth;
    EXPECT_GE(vs["first_contact_s"][tooth]["case_s"].get<double>(), 0.0) << tooth;
  }
  EXPECT_THAT(md, HasSubstr("## Contact against human_missing_46_47"));
  EXPECT_THAT(r.out, HasSubstr("T46 gains at"));

  // Each case's resultant is its resultants.csv's at the phase end, and the centroid's shift is
  // the distance between the two cases' centroids there. Tolerances: resultants.csv writes 10
  // significant digits, so forces of at most a few hundred N agree to 1e-6 N and coordinates of
  // at most ~100 mm to 1e-6 mm, each.
  constexpr double kCsvForce_N = 1e-6, kCsvLength_mm = 1e-6;
  const double end_s = [&] {
    const nlohmann::json summary =
        nlohmann::json::parse(testing::readFile(dir.file("cmp/human_grinding/summary.json")));
    for (const auto& p : summary["phases"])
      if (p["name"] == "clench") return p["end_s"].get<double>();
    return -1.0;
  }();
  const auto ref_rows = testing::readCsv(dir.file("cmp/human_missing_46_47/resultants.csv"));
  const auto case_rows = testing::readCsv(dir.file("cmp/human_grinding/resultants.csv"));
  int centroids = 0;
  for (const auto& [region, cases] : clench.items()) {
    const nlohmann::json& full = cases["human_grinding"];
    ASSERT_FALSE(full.is_null()) << region;
    const auto row = rowAt(case_rows, region, end_s);
    EXPECT_LT((vec(full["F_xyz_N"]) - columns(row, "Fx_N", "Fy_N", "Fz_N")).norm(), kCsvForce_N)
        << region;
    EXPECT_NEAR(full["F_N"].get<double>(), vec(full["F_xyz_N"]).norm(), kCsvForce_N) << region;
    if (!cases.contains("centroid_shift_mm")) continue;
    const auto ref_row = rowAt(ref_rows, region, end_s);
    const double expected =
        (columns(row, "cx_mm", "cy_mm", "cz_mm") - columns(ref_row, "cx_mm", "cy_mm", "cz_mm"))
            .norm();
    EXPECT_NEAR(cases["centroid_shift_mm"]["human_grinding"].get<double>(), expected,
                2 * kCsvLength_mm)
        << region;
    ++centroids;
  }
  // The teeth in contact in both cases and the joints, at least.
  EXPECT_GE(centroids, 4);
}

TEST(CompareCommand, AnInterruptedRunIsComparedAsFarAsItGotAndMarkedIncomplete) {
  // The second case stopped by Ctrl-C before the end of its stroke: compare reads it, says it is
  // incomplete and why, and leaves its values at the unreached phase end absent.
  testing::TempDir dir;
  const std::string small = sourcePath("tests/scenarios/data/goat_small.yaml");
  ASSERT_EQ(testing::runQuern("run " + small + " -q --out " + dir.file("a"), dir).exit_code, 0);
  const std::string stopped =
      dir.write("stopped.yaml", "base: " + small + "\nname: stopped\noutput: {vtk_frames: 0}\n");
  ASSERT_EQ(testing::runQuern("run " + stopped + " -q --out " + dir.file("b"), dir).exit_code, 0);
  nlohmann::json s = nlohmann::json::parse(testing::readFile(dir.file("b/summary.json")));
  s["status"] = "stopped", s["completed"] = false, s["stopped_by"] = "SIGINT";
  s["run"]["simulated_s"] = 0.031;
  s["phases"][1]["reached"] = false;
  s["phases"][1].erase("regions");
  testing::TempDir scratch;
  std::filesystem::copy_file(scratch.write("summary.json", s.dump(2)), dir.file("b/summary.json"),
                             std::filesystem::copy_options::overwrite_existing);
  const testing::CliResult r = testing::runQuern(
      "compare " + dir.file("a") + " " + dir.file("b") + " --out " + dir.file("o"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.err,
              HasSubstr(dir.file("b") + " is an incomplete run: stopped by SIGINT at t = 0.031 s"));
  const nlohmann::json j = nlohmann::json::parse(testing::readFile(dir.file("o/compare.json")));
  EXPECT_TRUE(j["cases"][0]["completed"].get<bool>());
  EXPECT_FALSE(j["cases"][1]["completed"].get<bool>());
  EXPECT_EQ(j["cases"][1]["status"], "stopped");
  EXPECT_EQ(j["cases"][1]["incomplete"], "stopped by SIGINT at t = 0.031 s");
  EXPECT_EQ(j["not_reached"]["stroke"], nlohmann::json::array({"stopped"}));
  EXPECT_TRUE(j["phases"]["stroke"]["LDA"]["stopped"].is_null());
  EXPECT_FALSE(j["phases"]["static_clench"]["LDA"]["stopped"].is_null());
  const std::string md = testing::readFile(dir.file("o/compare.md"));
  EXPECT_THAT(md, HasSubstr("**incomplete**: stopped by SIGINT at t = 0.031 s"));
  EXPECT_THAT(md, HasSubstr("stopped did not reach the end of this phase"));
}

TEST(CompareCommand, AFolderThatIsNotARunIsAClearError) {
  testing::TempDir dir;
  const testing::CliResult r = testing::runQuern(
      "compare " + dir.file("nothing") + " " + dir.file("nothing2") + " --out " + dir.file("o"),
      dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("summary.json is missing"));
}

}  // namespace
}  // namespace quern
