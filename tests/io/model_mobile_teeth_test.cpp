// Unit tests of engine/io/model_mobile_teeth.cpp: which teeth move (implants never), and a mobile
// tooth's axes and centre of resistance from its crown.
#include <gtest/gtest.h>

#include "engine/dynamics/tooth_roots.h"
#include "engine/geometry/primitives.h"
#include "engine/io/model_mobile_teeth.h"
#include "tests/support/expect_error.h"
#include "tests/support/matchers.h"

namespace quern::io {
namespace {

Part crown(const std::string& label, const Vec3& lo, const Vec3& hi) {
  Part p;
  p.name = "lower_" + label;
  p.jaw = Jaw::kLower;
  p.region = label;
  p.mesh_W = makeBox(lo, hi, {2, 2, 2});
  return p;
}

PartSet twoMolars() {
  PartSet parts;
  // 11 mm mesiodistal (x), 10 mm buccolingual (z), 7 mm tall (y): wider than tall, as a molar.
  parts.parts.push_back(crown("T46", Vec3(0, 0, 0), Vec3(11e-3, 7e-3, 10e-3)));
  parts.parts.push_back(crown("T47", Vec3(12e-3, 0, 0), Vec3(23e-3, 7e-3, 10e-3)));
  return parts;
}

Scenario withTeeth(std::vector<int> mobile, bool all = false) {
  Scenario s;
  s.file = "s.yaml";
  s.clench_axis_W = Vec3::UnitY();
  s.teeth.mobile = std::move(mobile);
  s.teeth.all_mobile = all;
  s.teeth.at = {"s.yaml", 7};
  return s;
}

EditSettings implant(const std::string& tooth) {
  EditSettings e;
  e.kind = EditSettings::Kind::kCrown;
  e.implant = true;
  e.region = tooth;
  e.file = "s.yaml";
  e.line = 12;
  return e;
}

TEST(MobileTeethModel, ListedTeethMoveInFdiOrder) {
  std::vector<std::string> warnings;
  EXPECT_EQ(mobileToothLabels(withTeeth({47, 46}), twoMolars(), warnings),
            (std::vector<std::string>{"T46", "T47"}));
  EXPECT_TRUE(warnings.empty());
}

TEST(MobileTeethModel, AnImplantListedMobileIsAnError) {
  Scenario s = withTeeth({46, 47});
  s.edits.push_back(implant("T47"));
  std::vector<std::string> warnings;
  const InputError e =
      testing::expectInputError([&] { mobileToothLabels(s, twoMolars(), warnings); });
  testing::expectErrorAt(e, "s.yaml", "teeth.mobile", 7, "tooth 47 carries an implant (s.yaml:12)",
                         "implant on 47");
}

TEST(MobileTeethModel, AllLeavesImplantsRigidAndSaysSo) {
  Scenario s = withTeeth({}, true);
  s.edits.push_back(implant("T46"));
  std::vector<std::string> warnings;
  EXPECT_EQ(mobileToothLabels(s, twoMolars(), warnings), (std::vector<std::string>{"T47"}));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("T46"), std::string::npos);
}

TEST(MobileTeethModel, AnAbsentToothIsAnError) {
  std::vector<std::string> warnings;
  const InputError e =
      testing::expectInputError([&] { mobileToothLabels(withTeeth({36}), twoMolars(), warnings); });
  testing::expectErrorAt(e, "s.yaml", "teeth.mobile", 7, "no lower tooth 36", "absent 36");
}

TEST(MobileTeethModel, RootAxisIsTheCrownsVerticalAndTheCentreIsMidRoot) {
  // With L identity: the root points down (away from the clench axis) although the crown's
  // largest spread is mesiodistal; the centre of resistance lies half the first molar's root
  // (14.4 mm) below the crown's base, on the axis through its centroid.
  const MobileToothModel t =
      mobileToothModel(withTeeth({46}), twoMolars(), "T46", 3, Iso3::Identity());
  EXPECT_EQ(t.fdi, 46);
  EXPECT_EQ(t.surface, 3);
  EXPECT_THAT(t.e_L, testing::IsNearVec(Vec3(-Vec3::UnitY()), 1e-12));
  EXPECT_THAT(t.c_L, testing::IsNearVec(Vec3(5.5e-3, -7.2e-3, 5e-3), 1e-12));
  EXPECT_DOUBLE_EQ(t.pdl.root_area_m2, lowerToothPdl(46).root_area_m2);
  EXPECT_NEAR(t.a_L.dot(t.e_L), 0, 1e-12);
  EXPECT_THAT(t.e_L.cross(t.a_L), testing::IsNearVec(t.b_L, 1e-12));
  // The pose at q: an intrusion moves every point along e; a tipping keeps c where it is.
  const Vec3 p(5e-3, 7e-3, 5e-3);
  EXPECT_THAT(Vec3(t.X_LT(Vec3(20e-6, 0, 0)) * p),
              testing::IsNearVec(Vec3(p + 20e-6 * t.e_L), 1e-15));
  EXPECT_THAT(Vec3(t.X_LT(Vec3(0, 1e-3, 2e-3)) * t.c_L), testing::IsNearVec(t.c_L, 1e-15));
}

}  // namespace
}  // namespace quern::io
