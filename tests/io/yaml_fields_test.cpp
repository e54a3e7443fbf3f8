// Unit tests of engine/io/yaml_fields: units in keys, conversion to SI, and an error naming file,
// dotted key and line for every mistake.
#include "engine/io/yaml_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/units.h"
#include "tests/support/expect_error.h"
#include "tests/support/matchers.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using quern::testing::expectInputError;
using quern::testing::IsNearVec;
using quern::testing::IsRelNear;
using ::testing::HasSubstr;

// One multiplication by the unit factor: half an ulp.
constexpr double kRelUnit = 1e-15;
const std::string kFile = "study/scenario.yaml";

YamlMap load(const std::string& text) {
  return YamlMap(YAML::Load(text), kFile);
}

TEST(YamlFields, UnitSuffixesConvertToSI) {
  YamlMap m = load(
      "offset_mm: 0.7\nstiffness_N_per_mm: 60\ndt_us: 50\nangle_deg: 90\npressure_MPa_per_mm: 3\n"
      "density_g_per_cm3: 1.9\ninertia_kg_mm2: 250\nspeed_mm_per_s: 4\nmoment_N_mm: 12\narea_mm2: "
      "2.5\n");
  EXPECT_THAT(*m.quantity("offset", Dimension::kLength), IsRelNear(0.7e-3, kRelUnit));
  EXPECT_THAT(*m.quantity("stiffness", Dimension::kStiffness), IsRelNear(60000.0, kRelUnit));
  EXPECT_THAT(*m.quantity("dt", Dimension::kTime), IsRelNear(5e-5, kRelUnit));
  EXPECT_THAT(*m.quantity("angle", Dimension::kAngle), IsRelNear(units::kPi / 2, kRelUnit));
  EXPECT_THAT(*m.quantity("pressure", Dimension::kPressureModulus), IsRelNear(3e9, kRelUnit));
  EXPECT_THAT(*m.quantity("density", Dimension::kDensity), IsRelNear(1900.0, kRelUnit));
  EXPECT_THAT(*m.quantity("inertia", Dimension::kInertia), IsRelNear(2.5e-4, kRelUnit));
  EXPECT_THAT(*m.quantity("speed", Dimension::kVelocity), IsRelNear(4e-3, kRelUnit));
  EXPECT_THAT(*m.quantity("moment", Dimension::kTorque), IsRelNear(12e-3, kRelUnit));
  EXPECT_THAT(*m.quantity("area", Dimension::kArea), IsRelNear(2.5e-6, kRelUnit));
  m.rejectUnknown();  // everything was read
}

TEST(YamlFields, EveryListedUnitIsAccepted) {
  // Round trip through each dimension's unit list: value 2 in unit u reads as 2 x factor.
  for (int d = 0; d <= static_cast<int>(Dimension::kDimensionless); ++d) {
    const Dimension dim = static_cast<Dimension>(d);
    for (const auto& [unit, factor] : unitsOf(dim)) {
      const std::string key = unit.empty() ? "q" : "q_" + unit;
      YamlMap m = load(key + ": 2");
      ASSERT_TRUE(m.quantity("q", dim).has_value()) << key;
      EXPECT_THAT(*m.quantity("q", dim), IsRelNear(2.0 * factor, kRelUnit)) << key;
    }
  }
}

TEST(YamlFields, MissingQuantityIsEmptyOrDefault) {
  YamlMap m = load("other_mm: 1");
  EXPECT_FALSE(m.quantity("offset", Dimension::kLength).has_value());
  EXPECT_EQ(m.quantity("offset", Dimension::kLength, 4e-4), 4e-4);
  EXPECT_FALSE(m.hasQuantity("offset", Dimension::kLength));
  EXPECT_TRUE(m.hasQuantity("other", Dimension::kLength));
}

TEST(YamlFields, SameQuantityTwiceIsAnError) {
  YamlMap m = load("offset_mm: 0.7\noffset_um: 700\n");
  const InputError e = expectInputError([&] { m.quantity("offset", Dimension::kLength); });
  EXPECT_THAT(e.what(), HasSubstr("given twice"));
  EXPECT_THAT(e.what(), HasSubstr("offset_mm"));
  EXPECT_THAT(e.what(), HasSubstr("offset_um"));
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.line(), 2);
}

TEST(YamlFields, BareKeyWithoutUnitNamesTheAllowedKeys) {
  YamlMap m = load("name: x\noffset: 0.7\n");
  const InputError e = expectInputError([&] { m.quantity("offset", Dimension::kLength); });
  EXPECT_THAT(e.what(), HasSubstr("unit"));
  EXPECT_THAT(e.what(), HasSubstr("offset_m, offset_mm, offset_um, offset_cm"));
  EXPECT_EQ(e.key(), "offset");
  EXPECT_EQ(e.line(), 2);
  // The same for vectors and lists.
  YamlMap v = load("point: [1, 2, 3]\ntimes: [0, 1]\n");
  EXPECT_THAT(expectInputError([&] { v.vector("point", Dimension::kLength); }).what(),
              HasSubstr("point_mm"));
  EXPECT_THAT(expectInputError([&] { v.quantityList("times", Dimension::kTime); }).what(),
              HasSubstr("times_s"));
}

TEST(YamlFields, OutOfRangeNamesTheBoundInTheGivenUnit) {
  YamlMap m = load("stiffness_N_per_mm: -5\nmu: 2.5\nskin_mm: 0\n");
  const InputError e =
      expectInputError([&] { m.quantity("stiffness", Dimension::kStiffness, Range::positive()); });
  EXPECT_THAT(e.what(), HasSubstr("out of range"));
  EXPECT_THAT(e.what(), HasSubstr("value -5"));  // in the unit the user wrote
  EXPECT_THAT(e.what(), HasSubstr("> 0"));
  EXPECT_EQ(e.line(), 1);
  const InputError mu = expectInputError([&] { m.number("mu", Range::closed(0.0, 2.0)); });
  EXPECT_THAT(mu.what(), HasSubstr(">= 0 and <= 2"));
  EXPECT_EQ(mu.line(), 2);
  // positive() excludes zero, nonNegative() allows it.
  EXPECT_THROW(m.quantity("skin", Dimension::kLength, Range::positive()), InputError);
  YamlMap again = load("skin_mm: 0\n");
  EXPECT_EQ(*again.quantity("skin", Dimension::kLength, Range::nonNegative()), 0.0);
}

TEST(YamlFields, NotANumberIsAnError) {
  YamlMap m = load("dt_s: fast\nvalue_N: [1, 2]\nlimit_N: .inf\n");
  EXPECT_THAT(expectInputError([&] { m.quantity("dt", Dimension::kTime); }).what(),
              HasSubstr("expected a number, got 'fast'"));
  EXPECT_THAT(expectInputError([&] { m.quantity("value", Dimension::kForce); }).what(),
              HasSubstr("expected a number"));
  EXPECT_THAT(expectInputError([&] { m.quantity("limit", Dimension::kForce); }).what(),
              HasSubstr("finite"));
}

TEST(YamlFields, UnknownKeyNamesFileDottedKeyAndLine) {
  YamlMap root = load(
      "name: test\ncontact:\n  stiffness_N_per_m: 60000\n  friction:\n    mu: 0.2\n    muu: 0.3\n");
  root.string("name");
  auto contact = root.map("contact");
  ASSERT_TRUE(contact);
  contact->quantity("stiffness", Dimension::kStiffness);
  auto friction = contact->map("friction");
  ASSERT_TRUE(friction);
  EXPECT_EQ(friction->number("mu", 0.0), 0.2);
  const InputError e = expectInputError([&] { friction->rejectUnknown(); });
  EXPECT_EQ(e.file(), kFile);
  EXPECT_EQ(e.key(), "contact.friction.muu");
  EXPECT_EQ(e.line(), 6);
  EXPECT_THAT(e.what(), HasSubstr("study/scenario.yaml:6"));
  EXPECT_THAT(e.what(), HasSubstr("'contact.friction.muu'"));
  EXPECT_THAT(e.what(), HasSubstr("unknown key"));
  // The levels above are clean.
  contact->rejectUnknown();
  root.rejectUnknown();
}

TEST(YamlFields, UnreadTopLevelKeyIsUnknown) {
  YamlMap root = load("name: x\nduration_s: 1\n");
  root.string("name");
  const InputError e = expectInputError([&] { root.rejectUnknown(); });
  EXPECT_EQ(e.key(), "duration_s");
  EXPECT_EQ(e.line(), 2);
}

TEST(YamlFields, MissingRequiredValueNamesItsMap) {
  YamlMap root = load("contact:\n  friction:\n    mu: 0.2\n");
  auto contact = root.map("contact");
  const InputError e =
      expectInputError([&] { contact->requiredQuantity("stiffness", Dimension::kStiffness); });
  EXPECT_THAT(e.what(), HasSubstr("missing 'stiffness'"));
  EXPECT_THAT(e.what(), HasSubstr("stiffness_N_per_m"));
  // The error is about the map 'contact' itself: its key is "contact", not a dangling "contact.".
  EXPECT_EQ(e.key(), "contact");
  const InputError s = expectInputError([&] { contact->requiredString("region"); });
  EXPECT_EQ(s.key(), "contact");
}

TEST(YamlFields, ChoiceAcceptsOnlyItsOptions) {
  YamlMap m = load("law: pressure\nmode: sideways\n");
  EXPECT_EQ(m.choice("law", {"per_node", "pressure"}, "per_node"), "pressure");
  EXPECT_EQ(m.choice("missing", {"a", "b"}, "b"), "b");
  const InputError e = expectInputError([&] {
    m.choice("mode", {"two_way", "lower_nodes", "upper_nodes"}, "two_way");
  });
  EXPECT_THAT(e.what(), HasSubstr("'sideways' is not one of: two_way, lower_nodes, upper_nodes"));
  EXPECT_EQ(e.line(), 2);
}

TEST(YamlFields, ListsVectorsAndStrings) {
  YamlMap m = load(
      "times_ms: [0, 100, 250]\npoint_mm: [1, -2, 3.5]\nparts: [a, b]\nregion: LDA\nflag: true\n"
      "count: 4\nwrong_mm: [1, 2]\n");
  const auto times = m.quantityList("times", Dimension::kTime);
  ASSERT_TRUE(times);
  ASSERT_EQ(times->size(), 3u);
  EXPECT_THAT((*times)[2], IsRelNear(0.25, kRelUnit));
  EXPECT_THAT(*m.vector("point", Dimension::kLength), IsNearVec(Vec3(1e-3, -2e-3, 3.5e-3), 1e-18));
  EXPECT_EQ(m.stringList("parts"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(m.stringList("region"),
            (std::vector<std::string>{"LDA"}));  // a scalar is a list of one
  EXPECT_TRUE(m.boolean("flag", false));
  EXPECT_EQ(m.integer("count", 0), 4);
  EXPECT_THAT(expectInputError([&] { m.vector("wrong", Dimension::kLength); }).what(),
              HasSubstr("three numbers"));
  YamlMap bad = load("count: 2.5\nflag: maybe\n");
  EXPECT_THAT(expectInputError([&] { bad.integer("count", 0); }).what(), HasSubstr("whole number"));
  EXPECT_THAT(expectInputError([&] { bad.boolean("flag", false); }).what(),
              HasSubstr("true or false"));
}

TEST(YamlFields, MapListItemsCarryTheirIndexInTheKey) {
  YamlMap root = load("parts:\n  - name: a\n  - name: b\n    colour: red\n");
  std::vector<YamlMap> parts = root.mapList("parts");
  ASSERT_EQ(parts.size(), 2u);
  for (YamlMap& p : parts) p.string("name");
  parts[0].rejectUnknown();
  const InputError e = expectInputError([&] { parts[1].rejectUnknown(); });
  EXPECT_EQ(e.key(), "parts[1].colour");
  EXPECT_EQ(e.line(), 4);
  YamlMap notmaps = load("parts:\n  - a\n");
  EXPECT_THAT(expectInputError([&] { notmaps.mapList("parts"); }).key(), "parts[0]");
}

TEST(YamlFields, NonMapIsRejected) {
  EXPECT_THROW(YamlMap(YAML::Load("[1, 2]"), kFile), InputError);
  YamlMap m = load("contact: 5\n");
  EXPECT_THAT(expectInputError([&] { m.map("contact"); }).what(), HasSubstr("expected a map"));
}

TEST(YamlFields, ADuplicateKeyIsAnErrorAtTheSecondKeyAtAnyDepth) {
  quern::testing::TempDir dir;
  // yaml-cpp keeps both and a look-up answers the first: mu would be 0.02, silently.
  const std::string nested =
      dir.write("a.yaml", "contact:\n  friction: {mu: 0.02,\n             mu: 5}\n");
  const InputError e = expectInputError([&] { loadYamlFile(nested, "scenario file"); });
  EXPECT_EQ(e.file(), nested);
  EXPECT_EQ(e.key(), "mu");
  EXPECT_EQ(e.line(), 3);
  EXPECT_THAT(e.what(), HasSubstr("duplicate key: given already at line 2"));
  // A second top-level block, and a key repeated inside a list item.
  const std::string top = dir.write("b.yaml", "time: {duration_s: 1}\nname: x\ntime: {}\n");
  EXPECT_EQ(expectInputError([&] { loadYamlFile(top, "scenario file"); }).line(), 3);
  const std::string listed =
      dir.write("c.yaml", "parts:\n  - name: a\n    unit: mm\n    unit: m\n");
  EXPECT_EQ(expectInputError([&] { loadYamlFile(listed, "scenario file"); }).line(), 4);
  // The same key in two different maps is no duplicate.
  EXPECT_NO_THROW(loadYamlFile(dir.write("d.yaml", "a: {x: 1}\nb: {x: 2}\n"), "scenario file"));
}

TEST(YamlFields, AFolderGivenAsAFileSaysWhatWasExpected) {
  quern::testing::TempDir dir;
  const InputError e = expectInputError([&] { loadYamlFile(dir.path().string(), "study file"); });
  EXPECT_THAT(e.what(), HasSubstr("is a folder: expected a study file (YAML)"));
}

}  // namespace
}  // namespace quern::io
