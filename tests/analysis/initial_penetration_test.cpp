// Unit tests of engine/analysis/initial_penetration: the count of nodes past contact onset per
// pass, the deepest node and its label, the separation search along the model's vertical axis,
// and the minimum gap of separated surfaces. The scenes are boxes stacked along the clench axis,
// built through the model builder (tests/support/scene.h), whose overlaps are known in closed
// form.
#include "engine/analysis/initial_penetration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/core/units.h"
#include "engine/geometry/primitives.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"
#include "tests/support/scene.h"

namespace quern {
namespace {

using quern::testing::buildScene;
using quern::testing::makePart;
using ::testing::ElementsAre;
using ::testing::Pair;

using units::kMillimetre;
using units::kPi;
// Node coordinates are below 0.02 m and pass through the body-frame transform at build and its
// inverse at evaluation (~1e-18 m of rounding each) and one closest-point computation: 1e-14 m
// is 10^3 to 10^4 times that, and 10^5 times below the 1 nm contact onset these tests resolve.
constexpr double kGap_m = 1e-14;
// The report's onset: a node counts when its gap past the offsets is below -1 nm
// (engine/core/tolerances.h kLength_m), so a separated pose needs an opening of depth - 1 nm.
constexpr double kOnset_m = 1e-9;

// Upper box 10 x 5 x 10 mm above y = 0 with 1 mm cells (bottom nodes on integer x, z); lower box
// 5 x 5 mm in plan, its top at y = top_mm, with its nodes on half-integers (x, z = -2.5 ... 2.5).
// With the top above 0 (overlap delta < 0.5 mm): the lower box's 6 x 6 top nodes are delta
// inside the upper box, and the upper box's 5 x 5 bottom nodes with |x|, |z| < 2.5 are delta
// inside the lower one; every other node is clear.
TriMesh upperBox() {
  return makeBox(Vec3(-5, 0, -5) * kMillimetre, Vec3(5, 5, 5) * kMillimetre,
                 Eigen::Vector3i(10, 5, 10));
}
TriMesh lowerBox(double top_mm) {
  return makeBox(Vec3(-2.5, -5, -2.5) * kMillimetre, Vec3(2.5, top_mm, 2.5) * kMillimetre,
                 Eigen::Vector3i(5, 5, 5));
}
constexpr std::size_t kLowerTopNodes = 36, kUpperBottomNodesInside = 25;

PartSet boxes(double top_mm, const std::string& label = "R") {
  PartSet set;
  set.parts.push_back(makePart("upper_" + label, Jaw::kUpper, label, upperBox()));
  set.parts.push_back(makePart("lower_" + label, Jaw::kLower, label, lowerBox(top_mm)));
  return set;
}

io::Scenario scenario() {
  io::Scenario s;
  s.time.dt_s = 1e-5;  // fixed: separated scenes have no contact to estimate a step from
  return s;
}

Iso3 moved(const Model& model, double along_vertical_m) {
  Iso3 X = model.lower_body.X_WL0;
  X.translation() += along_vertical_m * model.vertical_W;
  return X;
}

int labelId(const Model& model, const std::string& label) {
  return static_cast<int>(std::find(model.labels.begin(), model.labels.end(), label) -
                          model.labels.begin());
}

TEST(InitialPenetration, CountsTheNodesPastOnsetPerPass) {
  const double delta = 0.3 * kMillimetre;
  const io::BuiltModel built = buildScene(boxes(0.3), scenario());
  const PenetrationReport r = initialPenetration(built.model, built.model.lower_body.X_WL0);
  EXPECT_EQ(r.nodes, kLowerTopNodes + kUpperBottomNodesInside);
  EXPECT_THAT(r.per_pass, ElementsAre(Pair("R: lower nodes", kLowerTopNodes),
                                      Pair("R: upper nodes", kUpperBottomNodesInside)));
  EXPECT_NEAR(r.deepest_m, delta, kGap_m);
  EXPECT_EQ(r.deepest_label, "R");
  // Every node is delta deep: the deepest is one of them, on the lower top face or the upper
  // bottom face inside the overlap.
  EXPECT_TRUE(std::abs(r.deepest_p_W.y() - delta) <= kGap_m ||
              std::abs(r.deepest_p_W.y()) <= kGap_m)
      << r.deepest_p_W.transpose();
  EXPECT_LE(std::abs(r.deepest_p_W.x()), 2.5 * kMillimetre + kGap_m);
  EXPECT_LE(std::abs(r.deepest_p_W.z()), 2.5 * kMillimetre + kGap_m);
  // The builder reported the same at rest (action: report, so nothing opened).
  EXPECT_EQ(built.penetration_at_rest.nodes, r.nodes);
  EXPECT_EQ(built.opened_m, 0.0);
  EXPECT_EQ(built.penetration_at_start.nodes, r.nodes);
}

TEST(InitialPenetration, OneWayContactHasOnePass) {
  io::Scenario s = scenario();
  s.default_mode = io::ContactMode::kLowerNodes;
  const io::BuiltModel built = buildScene(boxes(0.3), s);
  const PenetrationReport r = initialPenetration(built.model, built.model.lower_body.X_WL0);
  EXPECT_THAT(r.per_pass, ElementsAre(Pair("R: lower nodes", kLowerTopNodes)));
  EXPECT_EQ(r.nodes, kLowerTopNodes);
}

TEST(InitialPenetration, DepthFollowsThePose) {
  const io::BuiltModel built = buildScene(boxes(0.3), scenario());
  const Model& m = built.model;
  // Closing by 0.2 mm deepens every overlap to 0.5 mm without bringing new nodes in; opening
  // by 0.15 mm leaves 0.15 mm.
  PenetrationReport closed = initialPenetration(m, moved(m, 0.2 * kMillimetre));
  EXPECT_EQ(closed.nodes, kLowerTopNodes + kUpperBottomNodesInside);
  EXPECT_NEAR(closed.deepest_m, 0.5 * kMillimetre, kGap_m);
  PenetrationReport opened = initialPenetration(m, moved(m, -0.15 * kMillimetre));
  EXPECT_EQ(opened.nodes, kLowerTopNodes + kUpperBottomNodesInside);
  EXPECT_NEAR(opened.deepest_m, 0.15 * kMillimetre, kGap_m);
  // Opened past the overlap: nothing.
  const PenetrationReport clear = initialPenetration(m, moved(m, -0.31 * kMillimetre));
  EXPECT_EQ(clear.nodes, 0u);
  EXPECT_EQ(clear.deepest_m, 0.0);
  EXPECT_THAT(clear.per_pass, ElementsAre(Pair("R: lower nodes", 0u), Pair("R: upper nodes", 0u)));
}

TEST(InitialPenetration, OnsetIsOneNanometrePastTheSurfaces) {
  // Half a nanometre of overlap is contact onset, not penetration; two nanometres count.
  const io::BuiltModel half = buildScene(boxes(0.5e-6), scenario());
  EXPECT_EQ(initialPenetration(half.model, half.model.lower_body.X_WL0).nodes, 0u);
  const io::BuiltModel two = buildScene(boxes(2e-6), scenario());
  const PenetrationReport r = initialPenetration(two.model, two.model.lower_body.X_WL0);
  EXPECT_EQ(r.nodes, kLowerTopNodes + kUpperBottomNodesInside);
  EXPECT_NEAR(r.deepest_m, 2e-9, kGap_m);
  // Touching exactly: nothing.
  const io::BuiltModel touching = buildScene(boxes(0.0), scenario());
  EXPECT_EQ(initialPenetration(touching.model, touching.model.lower_body.X_WL0).nodes, 0u);
}

TEST(InitialPenetration, OffsetsCountAsOverlap) {
  // 0.2 mm apart with 0.15 + 0.10 mm of offsets: 0.05 mm past contact onset.
  io::Scenario s = scenario();
  s.regions.push_back({"R", 0.15 * kMillimetre, 0.10 * kMillimetre, false, 0.5});
  const io::BuiltModel built = buildScene(boxes(-0.2), s);
  const PenetrationReport r = initialPenetration(built.model, built.model.lower_body.X_WL0);
  EXPECT_EQ(r.nodes, kLowerTopNodes + kUpperBottomNodesInside);
  EXPECT_NEAR(r.deepest_m, 0.05 * kMillimetre, kGap_m);
  // Without the offsets the same geometry is clear.
  EXPECT_EQ(
      initialPenetration(buildScene(boxes(-0.2), scenario()).model, built.model.lower_body.X_WL0)
          .nodes,
      0u);
}

TEST(InitialPenetration, DeepestNodeCarriesItsLabel) {
  // One upper tooth T26 over two lower teeth: T36 overlapping 0.2 mm and T37 (a 0.6 x 0.8 mm
  // post between the upper box's grid lines, so no upper node enters it) overlapping 0.5 mm.
  PartSet set;
  set.parts.push_back(makePart("u26", Jaw::kUpper, "T26",
                               makeBox(Vec3(-5, 0, -5) * kMillimetre, Vec3(10, 5, 5) * kMillimetre,
                                       Eigen::Vector3i(15, 5, 10))));
  set.parts.push_back(makePart("l36", Jaw::kLower, "T36", lowerBox(0.2)));
  set.parts.push_back(
      makePart("l37", Jaw::kLower, "T37",
               makeBox(Vec3(6.2, -5, -0.4) * kMillimetre, Vec3(6.8, 0.5, 0.4) * kMillimetre,
                       Eigen::Vector3i(1, 5, 1))));
  io::Scenario s = scenario();
  io::PairSettings teeth;
  teeth.name = "teeth";
  teeth.upper = {"T2?"};
  teeth.lower = {"T3?"};
  teeth.law = s.default_law;
  s.pairs = {teeth};
  const io::BuiltModel built = buildScene(set, s);
  const PenetrationReport r = initialPenetration(built.model, built.model.lower_body.X_WL0);
  EXPECT_THAT(r.per_pass, ElementsAre(Pair("teeth: lower nodes", kLowerTopNodes + 4),
                                      Pair("teeth: upper nodes", kUpperBottomNodesInside)));
  EXPECT_NEAR(r.deepest_m, 0.5 * kMillimetre, kGap_m);
  EXPECT_EQ(r.deepest_label, "T37");
  // A top corner of T37, in world coordinates.
  EXPECT_NEAR(r.deepest_p_W.y(), 0.5 * kMillimetre, kGap_m);
  EXPECT_TRUE(std::abs(r.deepest_p_W.x() - 6.2 * kMillimetre) <= kGap_m ||
              std::abs(r.deepest_p_W.x() - 6.8 * kMillimetre) <= kGap_m);
  EXPECT_NEAR(std::abs(r.deepest_p_W.z()), 0.4 * kMillimetre, kGap_m);
}

// The separation search: no overlap at the returned opening, overlap just below it (by the
// tolerance), and the opening within the tolerance of the closed form.
void expectSeparation(const Model& m, double tolerance_m, double expected_m) {
  const double d = separationDistance(m, m.lower_body.X_WL0, tolerance_m);
  EXPECT_EQ(initialPenetration(m, moved(m, -d)).nodes, 0u)
      << "still overlapping at the returned opening " << d;
  EXPECT_GT(initialPenetration(m, moved(m, -(d - tolerance_m))).nodes, 0u)
      << "clear already one tolerance below " << d;
  EXPECT_GE(d, expected_m - kGap_m);
  EXPECT_LE(d, expected_m + tolerance_m + kGap_m);
}

TEST(SeparationDistance, SmallestOpeningThatClearsEverything) {
  const io::BuiltModel built = buildScene(boxes(0.3), scenario());
  for (double tolerance : {1e-6, 1e-8, 3e-5})
    expectSeparation(built.model, tolerance, 0.3 * kMillimetre - kOnset_m);
}

TEST(SeparationDistance, NoOverlapNeedsNoOpening) {
  const io::BuiltModel built = buildScene(boxes(-0.1), scenario());
  EXPECT_EQ(separationDistance(built.model, built.model.lower_body.X_WL0, 1e-6), 0.0);
}

TEST(SeparationDistance, OpensAlongTheModelsVerticalAxis) {
  // The clench axis tilted 30 degrees from y in the x-y plane: opening by d lowers the box by
  // d cos 30 and slides it by d sin 30 (the overlap stays inside the faces), so d = (delta - 1 nm)
  // / cos 30. The search's first guess (the deepest depth, delta) then still overlaps: it has to
  // widen.
  io::Scenario s = scenario();
  const double theta = kPi / 6;
  s.clench_axis_W = Vec3(std::sin(theta), std::cos(theta), 0);
  const io::BuiltModel built = buildScene(boxes(0.3), s);
  EXPECT_THAT(built.model.vertical_W, quern::testing::IsNearVec(s.clench_axis_W, 0.0));
  expectSeparation(built.model, 1e-8, (0.3 * kMillimetre - kOnset_m) / std::cos(theta));
}

TEST(SeparationDistance, RotatedSceneGivesTheSameOpening) {
  // The whole scene and its clench axis turned by a random rotation.
  testing::Random rng(99);
  const Mat3 R = rng.rotation();
  Iso3 X = Iso3::Identity();
  X.linear() = R;
  PartSet set = boxes(0.3);
  for (Part& p : set.parts) p.mesh_W = transformed(p.mesh_W, X);
  io::Scenario s = scenario();
  s.clench_axis_W = R * Vec3::UnitY();
  const io::BuiltModel built = buildScene(set, s);
  const PenetrationReport r = initialPenetration(built.model, built.model.lower_body.X_WL0);
  EXPECT_EQ(r.nodes, kLowerTopNodes + kUpperBottomNodesInside);
  EXPECT_NEAR(r.deepest_m, 0.3 * kMillimetre, kGap_m);
  expectSeparation(built.model, 1e-8, 0.3 * kMillimetre - kOnset_m);
}

TEST(MinimumGap, SeparatedBoxesGiveTheAnalyticGap) {
  const io::BuiltModel built = buildScene(boxes(-0.4), scenario());
  const Model& m = built.model;
  const int R = labelId(m, "R");
  EXPECT_NEAR(minimumGap(m, m.lower_body.X_WL0, R, 10 * kMillimetre), 0.4 * kMillimetre, kGap_m);
  EXPECT_NEAR(minimumGap(m, moved(m, 0.15 * kMillimetre), R, 10 * kMillimetre), 0.25 * kMillimetre,
              kGap_m);
  EXPECT_NEAR(minimumGap(m, moved(m, -1.0 * kMillimetre), R, 10 * kMillimetre), 1.4 * kMillimetre,
              kGap_m);
  // Beyond the search distance the surfaces do not face each other.
  EXPECT_EQ(minimumGap(m, m.lower_body.X_WL0, R, 0.3 * kMillimetre),
            std::numeric_limits<double>::infinity());
  // Overlapping: the gap is minus the depth.
  EXPECT_NEAR(minimumGap(m, moved(m, 0.5 * kMillimetre), R, 10 * kMillimetre), -0.1 * kMillimetre,
              kGap_m);
}

TEST(MinimumGap, IsTakenPastTheOffsets) {
  io::Scenario s = scenario();
  s.regions.push_back({"R", 0.1 * kMillimetre, 0.05 * kMillimetre, false, 0.5});
  const io::BuiltModel built = buildScene(boxes(-0.4), s);
  EXPECT_NEAR(minimumGap(built.model, built.model.lower_body.X_WL0, labelId(built.model, "R"),
                         10 * kMillimetre),
              0.25 * kMillimetre, kGap_m);
}

TEST(MinimumGap, EachLabelSeesOnlyItsOwnSurfaces) {
  // Joint J 1.0 mm apart, teeth R 0.4 mm apart, side by side.
  PartSet set = boxes(-0.4, "R");
  Iso3 X = Iso3::Identity();
  X.translation() = Vec3(30, 0, 0) * kMillimetre;
  set.parts.push_back(makePart("upper_J", Jaw::kUpper, "J", transformed(upperBox(), X)));
  set.parts.push_back(makePart("lower_J", Jaw::kLower, "J", transformed(lowerBox(-1.0), X)));
  const io::BuiltModel built = buildScene(set, scenario());
  const Model& m = built.model;
  EXPECT_NEAR(minimumGap(m, m.lower_body.X_WL0, labelId(m, "R"), 10 * kMillimetre),
              0.4 * kMillimetre, kGap_m);
  EXPECT_NEAR(minimumGap(m, m.lower_body.X_WL0, labelId(m, "J"), 10 * kMillimetre),
              1.0 * kMillimetre, kGap_m);
}

TEST(InitialPenetration, DescribeGivesTheCountTheDeepestAndWhereOrThatTheyTouch) {
  PenetrationReport r;
  EXPECT_EQ(describe(r), "no overlap");
  r.nodes = 12;
  r.deepest_m = 1.18 * kMillimetre;
  r.deepest_label = "T28";
  r.deepest_p_W = Vec3(25.05, -4.9, 47.45) * kMillimetre;
  EXPECT_EQ(describe(r),
            "12 nodes overlap, the deepest by 1.180 mm (T28, at (25.05, -4.90, 47.45) mm)");
  r.deepest_m = 0.35e-6;
  EXPECT_EQ(describe(r, 1e-6), "12 nodes touch (no overlap beyond 0.001 mm)");
}

}  // namespace
}  // namespace quern
