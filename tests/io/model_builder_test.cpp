// Unit tests of engine/io/model_builder: contact pairs (default and glob patterns), reported
// regions, atoms, edits (move, remove, add_part, crown), region offsets and seating, the
// initial-penetration actions, nodes and their errors, and parts read from mesh files. Scenes
// are boxes, given through a registered generator (tests/support/scene.h) or written as mesh
// files into a temp folder, so every expected value is a closed form.
#include "engine/io/model_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/analysis/initial_penetration.h"
#include "engine/core/units.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/primitives.h"
#include "engine/io/mesh_io.h"
#include "tests/support/expect_error.h"
#include "tests/support/matchers.h"
#include "tests/support/random.h"
#include "tests/support/scene.h"
#include "tests/support/temp_dir.h"

namespace quern::io {
namespace {

using quern::testing::buildScene;
using quern::testing::expectInputError;
using quern::testing::IsNearVec;
using quern::testing::makePart;
using quern::testing::TempDir;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::UnorderedElementsAre;

using units::kMillimetre;
using units::kPi;
// Geometry here is below 0.05 m; a moved, rotated or crowned vertex is a few dozen roundings of
// ~7e-18 m away from its closed form: 1e-15 m is ten times that, and far below any feature.
constexpr double kPosition_m = 1e-15;
// Gaps pass through the body-frame transform and back and one closest-point computation (see
// tests/analysis/initial_penetration_test.cpp): 1e-14 m, 10^5 below the 1 nm contact onset.
constexpr double kGap_m = 1e-14;
// The crown's touching height is found by bisection down to 1e3 nm (model_builder.cpp).
constexpr double kTouchResolution_m = 1e-6;
// A scene turned by a random rotation adds one rotation (a few roundings) to every vertex.
constexpr double kRotatedPosition_m = 10 * kPosition_m;
// Seating: "the minimum gap becomes 0 within 1 nm" (the contact onset, core/tolerances.h).
constexpr double kSeat_m = 1e-9;
// The report's contact onset (initial_penetration.h): gaps below -1 nm count.
constexpr double kOnset_m = 1e-9;

TriMesh box(const Vec3& lo_mm, const Vec3& hi_mm,
            const Eigen::Vector3i& cells = Eigen::Vector3i(2, 2, 2)) {
  return makeBox(lo_mm * kMillimetre, hi_mm * kMillimetre, cells);
}

Scenario scenario() {
  Scenario s;
  s.time.dt_s = 1e-5;  // fixed: separated scenes have no contact to estimate a step from
  return s;
}

PairSettings pair(const std::string& name, std::vector<std::string> upper,
                  std::vector<std::string> lower, const Scenario& s) {
  PairSettings p;
  p.name = name;
  p.upper = std::move(upper);
  p.lower = std::move(lower);
  p.law = s.default_law;
  p.mode = s.default_mode;
  p.written.file = s.file;
  return p;
}

// Two upper teeth over two lower teeth (0.2 mm apart) and a joint LJ on both jaws (0.5 mm apart).
PartSet teethAndJoint() {
  PartSet set;
  set.parts.push_back(makePart("u16", Jaw::kUpper, "T16", box(Vec3(-12, 0, -5), Vec3(-2, 6, 5))));
  set.parts.push_back(makePart("u26", Jaw::kUpper, "T26", box(Vec3(2, 0, -5), Vec3(12, 6, 5))));
  set.parts.push_back(
      makePart("l46", Jaw::kLower, "T46", box(Vec3(-12, -8, -5), Vec3(-2, -0.2, 5))));
  set.parts.push_back(makePart("l36", Jaw::kLower, "T36", box(Vec3(2, -8, -5), Vec3(12, -0.2, 5))));
  set.parts.push_back(makePart("uLJ", Jaw::kUpper, "LJ", box(Vec3(30, 0, -5), Vec3(40, 5, 5))));
  set.parts.push_back(makePart("lLJ", Jaw::kLower, "LJ", box(Vec3(31, -6, -4), Vec3(39, -0.5, 4))));
  return set;
}

int labelId(const Model& m, const std::string& label) {
  const auto it = std::find(m.labels.begin(), m.labels.end(), label);
  EXPECT_NE(it, m.labels.end()) << "no label " << label;
  return static_cast<int>(it - m.labels.begin());
}

const RegionModel* region(const Model& m, const std::string& name) {
  for (const RegionModel& r : m.regions)
    if (r.name == name) return &r;
  return nullptr;
}

std::vector<std::string> regionNames(const Model& m) {
  std::vector<std::string> names;
  for (const RegionModel& r : m.regions) names.push_back(r.name);
  return names;
}

std::vector<std::string> partNames(const PartSet& set) {
  std::vector<std::string> names;
  for (const Part& p : set.parts) names.push_back(p.name);
  return names;
}

const Part* findPart(const PartSet& set, const std::string& name) {
  for (const Part& p : set.parts)
    if (p.name == name) return &p;
  return nullptr;
}

// The atoms a region holds, as "label/jaw".
std::set<std::string> atoms(const Model& m, const RegionModel& r) {
  std::set<std::string> out;
  for (std::size_t l = 0; l < m.labels.size(); ++l)
    for (Jaw j : {Jaw::kUpper, Jaw::kLower})
      if (r.contains(atomId(static_cast<int>(l), j))) out.insert(m.labels[l] + "/" + jawName(j));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Pairs, labels, atoms, regions

TEST(ModelBuilder, DefaultPairsAreOnePerLabelOnBothJaws) {
  PartSet set;
  set.parts.push_back(makePart("uA", Jaw::kUpper, "A", box(Vec3(0, 0, 0), Vec3(4, 4, 4))));
  set.parts.push_back(makePart("lA", Jaw::kLower, "A", box(Vec3(0, -5, 0), Vec3(4, -1, 4))));
  set.parts.push_back(makePart("uB", Jaw::kUpper, "B", box(Vec3(10, 0, 0), Vec3(14, 4, 4))));
  set.parts.push_back(makePart("lB", Jaw::kLower, "B", box(Vec3(10, -5, 0), Vec3(14, -1, 4))));
  set.parts.push_back(
      makePart("lC", Jaw::kLower, "C", box(Vec3(20, -5, 0), Vec3(24, -1, 4))));  // lower only
  const BuiltModel built = buildScene(set, scenario());
  const Model& m = built.model;
  ASSERT_EQ(m.pairs.size(), 2u);
  EXPECT_EQ(m.pairs[0].name, "A");
  EXPECT_EQ(m.pairs[1].name, "B");
  EXPECT_THAT(m.labels, ElementsAre("A", "B", "C"));  // pair labels first, then the rest
  for (const ContactPairModel& p : m.pairs) {
    EXPECT_EQ(m.surfaces[p.upper_surface].jaw, Jaw::kUpper);
    EXPECT_EQ(m.surfaces[p.lower_surface].jaw, Jaw::kLower);
    EXPECT_THAT(m.surfaces[p.upper_surface].parts, ElementsAre("u" + p.name));
    EXPECT_THAT(m.surfaces[p.lower_surface].parts, ElementsAre("l" + p.name));
    // Two-way: lower nodes on the upper facets, then the reverse, half the pressure each.
    ASSERT_EQ(p.passes.size(), 2u);
    EXPECT_EQ(p.passes[0].slave_jaw, Jaw::kLower);
    EXPECT_EQ(p.passes[0].slave_surface, p.lower_surface);
    EXPECT_EQ(p.passes[0].master_surface, p.upper_surface);
    EXPECT_EQ(p.passes[1].slave_jaw, Jaw::kUpper);
    EXPECT_EQ(p.passes[1].pressure_share, 0.5);
  }
  // Reported: every label in contact, holding both jaws' atoms of it; C takes part in no pair.
  EXPECT_THAT(regionNames(m), ElementsAre("A", "B"));
  EXPECT_THAT(atoms(m, *region(m, "A")), UnorderedElementsAre("A/upper", "A/lower"));
}

TEST(ModelBuilder, OneWayModeHasOnePass) {
  Scenario s = scenario();
  s.default_mode = ContactMode::kUpperNodes;
  const BuiltModel built = buildScene(teethAndJoint(), s);
  for (const ContactPairModel& p : built.model.pairs) {
    ASSERT_EQ(p.passes.size(), 1u);
    EXPECT_EQ(p.passes[0].slave_jaw, Jaw::kUpper);
    EXPECT_EQ(p.passes[0].pressure_share, 1.0);
  }
}

TEST(ModelBuilder, ExplicitPairsTakeTheirSidesByGlobPattern) {
  Scenario s = scenario();
  s.pairs = {pair("teeth", {"T*"}, {"T*"}, s), pair("LJ", {"LJ"}, {"LJ"}, s)};
  const BuiltModel built = buildScene(teethAndJoint(), s);
  const Model& m = built.model;
  ASSERT_EQ(m.pairs.size(), 2u);
  const ContactPairModel& teeth = m.pairs[0];
  EXPECT_EQ(teeth.name, "teeth");
  EXPECT_THAT(m.surfaces[teeth.upper_surface].parts, ElementsAre("u16", "u26"));
  EXPECT_THAT(m.surfaces[teeth.lower_surface].parts, ElementsAre("l46", "l36"));
  EXPECT_THAT(m.surfaces[m.pairs[1].lower_surface].parts, ElementsAre("lLJ"));
  // Labels in order of first use by a pair.
  EXPECT_THAT(m.labels, ElementsAre("T16", "T26", "T46", "T36", "LJ"));
  // One reported region per label in contact, each holding its label on both jaws.
  EXPECT_THAT(regionNames(m), ElementsAre("T16", "T26", "T46", "T36", "LJ"));
  EXPECT_THAT(atoms(m, *region(m, "T36")), UnorderedElementsAre("T36/upper", "T36/lower"));
}

TEST(ModelBuilder, SurfaceNodesAndTrianglesCarryTheirPartsAtoms) {
  // atomId(label, jaw) = 2 label + jaw: each node and triangle of a pair's surface names its
  // part's label and the surface's jaw, as many as the part has.
  Scenario s = scenario();
  s.pairs = {pair("teeth", {"T1?", "T2?"}, {"T3?", "T4?"}, s), pair("LJ", {"LJ"}, {"LJ"}, s)};
  const BuiltModel built = buildScene(teethAndJoint(), s);
  const Model& m = built.model;
  EXPECT_EQ(atomId(3, Jaw::kUpper), 6);
  EXPECT_EQ(atomId(3, Jaw::kLower), 7);
  EXPECT_EQ(labelOfAtom(7), 3);
  EXPECT_EQ(jawOfAtom(7), Jaw::kLower);
  std::map<std::string, std::size_t> nodes_per_part;
  for (const SurfaceModel& sm : m.surfaces) {
    for (std::size_t i = 0; i < sm.surface.nodeCount(); ++i) {
      const int atom = sm.surface.nodeLabel(i);
      EXPECT_EQ(jawOfAtom(atom), sm.jaw);
      ++nodes_per_part[m.labels[labelOfAtom(atom)] + "/" + jawName(sm.jaw)];
    }
    for (std::size_t t = 0; t < sm.surface.mesh().triangleCount(); ++t)
      EXPECT_EQ(jawOfAtom(sm.surface.triangleLabel(t)), sm.jaw);
  }
  for (const Part& p : built.parts.parts)
    EXPECT_EQ(nodes_per_part[p.region + "/" + jawName(p.jaw)], p.mesh_W.vertexCount()) << p.name;
}

TEST(ModelBuilder, APartMatchedByTwoPairsIsAnError) {
  Scenario s = scenario();
  s.pairs = {pair("all", {"T*"}, {"T*"}, s), pair("molars", {"T?6"}, {"T?6"}, s)};
  const InputError e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "contact.pairs");
  EXPECT_THAT(e.what(), HasSubstr("'u16'"));
  EXPECT_THAT(e.what(), HasSubstr("'all'"));
  EXPECT_THAT(e.what(), HasSubstr("'molars'"));
}

TEST(ModelBuilder, APairWithoutAPartOnOneJawIsAnError) {
  Scenario s = scenario();
  s.pairs = {pair("teeth", {"T*"}, {"X*"}, s)};
  const InputError e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "contact.pairs");
  EXPECT_THAT(e.what(), HasSubstr("'teeth' has no part on the lower jaw"));
}

TEST(ModelBuilder, ReportedRegionsAreLabelsInContactThenTheScenariosUnions) {
  Scenario s = scenario();
  s.pairs = {pair("teeth", {"T*"}, {"T*"}, s), pair("LJ", {"LJ"}, {"LJ"}, s)};
  s.report_regions = {{"left", {"T2?", "T3?"}}, {"joints", {"?J"}}, {"T36", {"T36", "T46"}}};
  const BuiltModel built = buildScene(teethAndJoint(), s);
  const Model& m = built.model;
  // The automatic T36 is replaced by the scenario's, which comes last.
  EXPECT_THAT(regionNames(m), ElementsAre("T16", "T26", "T46", "LJ", "left", "joints", "T36"));
  EXPECT_THAT(atoms(m, *region(m, "left")),
              UnorderedElementsAre("T26/upper", "T26/lower", "T36/upper", "T36/lower"));
  EXPECT_THAT(atoms(m, *region(m, "joints")), UnorderedElementsAre("LJ/upper", "LJ/lower"));
  EXPECT_THAT(atoms(m, *region(m, "T36")),
              UnorderedElementsAre("T36/upper", "T36/lower", "T46/upper", "T46/lower"));
  // A union that matches no label is an error naming it.
  s.report_regions = {{"incisors", {"T?1"}}};
  const InputError e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "report_regions.incisors");
}

TEST(ModelBuilder, RegionOffsetsGoToTheirSurfacesNodes) {
  Scenario s = scenario();
  s.regions.push_back({"LJ", 0.7 * kMillimetre, 0.6 * kMillimetre, false, 0.5});
  s.regions.push_back({"T36", 0.0, 0.2 * kMillimetre, false, 0.5});
  const BuiltModel built = buildScene(teethAndJoint(), s);
  const Model& m = built.model;
  for (const SurfaceModel& sm : m.surfaces)
    for (std::size_t i = 0; i < sm.surface.nodeCount(); ++i) {
      const std::string& label = m.labels[labelOfAtom(sm.surface.nodeLabel(i))];
      const double expected = label == "LJ" ? (sm.jaw == Jaw::kUpper ? 0.7 : 0.6) * kMillimetre
                              : label == "T36" && sm.jaw == Jaw::kLower ? 0.2 * kMillimetre
                                                                        : 0.0;
      EXPECT_EQ(sm.surface.nodeOffset(i), expected)
          << label << " " << jawName(sm.jaw) << " node " << i;
    }
  // An offset for a label no part carries is an error.
  s.regions.push_back({"RJ", 0.7 * kMillimetre, 0.7 * kMillimetre, false, 0.5});
  EXPECT_EQ(expectInputError([&] { buildScene(teethAndJoint(), s); }).key(), "regions.RJ");
}

// ---------------------------------------------------------------------------------------------
// Edits

EditSettings edit(EditSettings::Kind kind, Jaw jaw, const std::string& region) {
  EditSettings e;
  e.kind = kind;
  e.jaw = jaw;
  e.region = region;
  e.file = "/study/edits.yaml";
  e.line = 12;
  return e;
}

TEST(ModelBuilder, MoveTranslatesAndRotatesAboutAPoint) {
  // A quarter turn about z through c = (10, 0, 0) mm, then a translation t: (x, y, z) goes to
  // c + (-(y - c_y), x - c_x, z) + t.
  Scenario s = scenario();
  EditSettings move = edit(EditSettings::Kind::kMove, Jaw::kLower, "T36");
  move.rotation_rad = kPi / 2;
  move.rotation_axis = Vec3::UnitZ();
  move.rotation_centre_m = Vec3(10, 0, 0) * kMillimetre;
  move.translation_m = Vec3(1, -2, 3) * kMillimetre;
  s.edits = {move};
  const PartSet original = teethAndJoint();
  const BuiltModel built = buildScene(original, s);
  const Part& before = *findPart(original, "l36");
  const Part& after = *findPart(built.parts, "l36");
  ASSERT_EQ(after.mesh_W.vertexCount(), before.mesh_W.vertexCount());
  const Vec3 c = move.rotation_centre_m, t = move.translation_m;
  for (std::size_t i = 0; i < before.mesh_W.vertexCount(); ++i) {
    const Vec3& v = before.mesh_W.vertices[i];
    EXPECT_THAT(after.mesh_W.vertices[i],
                IsNearVec(Vec3(Vec3(c.x() - (v.y() - c.y()), c.y() + (v.x() - c.x()), v.z()) + t),
                          kPosition_m))
        << i;
  }
  // Only the lower T36 moved.
  for (const char* name : {"u16", "u26", "l46", "uLJ", "lLJ"})
    EXPECT_EQ(findPart(built.parts, name)->mesh_W.vertices,
              findPart(original, name)->mesh_W.vertices)
        << name;
}

TEST(ModelBuilder, MoveTakesEveryPartOfTheLabelOnItsJaw) {
  PartSet set = teethAndJoint();
  set.parts.push_back(makePart("lLJ2", Jaw::kLower, "LJ", box(Vec3(31, -12, -4), Vec3(39, -7, 4))));
  Scenario s = scenario();
  EditSettings move = edit(EditSettings::Kind::kMove, Jaw::kLower, "LJ");
  move.translation_m = Vec3(0, -4, 0) * kMillimetre;
  s.edits = {move};
  const BuiltModel built = buildScene(set, s);
  for (const char* name : {"lLJ", "lLJ2"}) {
    const Part& a = *findPart(built.parts, name);
    const Part& b = *findPart(set, name);
    for (std::size_t i = 0; i < a.mesh_W.vertexCount(); ++i)
      EXPECT_THAT(a.mesh_W.vertices[i],
                  IsNearVec(Vec3(b.mesh_W.vertices[i] + move.translation_m), kPosition_m));
  }
  EXPECT_EQ(findPart(built.parts, "uLJ")->mesh_W.vertices,
            findPart(set, "uLJ")->mesh_W.vertices);  // the other jaw stays
}

TEST(ModelBuilder, MovingAMissingRegionIsAnError) {
  Scenario s = scenario();
  s.edits = {edit(EditSettings::Kind::kMove, Jaw::kUpper, "T36")};  // T36 is a lower tooth
  const InputError e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.file(), "/study/edits.yaml");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "edits.move.region");
  EXPECT_THAT(e.what(), HasSubstr("no part labelled 'T36' on the upper jaw"));
}

TEST(ModelBuilder, RemoveTakesAGlobPatternOnOneJaw) {
  Scenario s = scenario();
  s.pairs = {pair("teeth", {"T*"}, {"T*"}, s)};
  s.edits = {edit(EditSettings::Kind::kRemove, Jaw::kLower, "T4?")};
  const BuiltModel built = buildScene(teethAndJoint(), s);
  EXPECT_THAT(partNames(built.parts), ElementsAre("u16", "u26", "l36", "uLJ", "lLJ"));
  EXPECT_THAT(built.model.surfaces[built.model.pairs[0].lower_surface].parts, ElementsAre("l36"));
  // A pattern that matches nothing on that jaw is an error.
  s.edits = {edit(EditSettings::Kind::kRemove, Jaw::kUpper, "T3?")};
  EXPECT_EQ(expectInputError([&] { buildScene(teethAndJoint(), s); }).key(), "edits.remove.region");
}

TEST(ModelBuilder, AddPartReadsAClosedMesh) {
  TempDir dir;
  // Coordinates in mm that are binary fractions survive the file's float storage exactly.
  const TriMesh implant = box(Vec3(14, -8, -4), Vec3(20, -0.5, 4));
  saveMesh(dir.file("implant.ply"), implant, kMillimetre);
  Scenario s = scenario();
  s.pairs = {pair("teeth", {"T*"}, {"T*"}, s), pair("LJ", {"LJ"}, {"LJ"}, s)};
  EditSettings add = edit(EditSettings::Kind::kAddPart, Jaw::kLower, "T37");
  PartSettings ps;
  ps.name = "implant37";
  ps.jaw = Jaw::kLower;
  ps.region = "T37";
  ps.mesh_path = dir.file("implant.ply");
  add.part = ps;
  s.edits = {add};
  const BuiltModel built = buildScene(teethAndJoint(), s);
  const Part* p = findPart(built.parts, "implant37");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->jaw, Jaw::kLower);
  EXPECT_EQ(p->region, "T37");
  EXPECT_TRUE(diagnose(p->mesh_W).closedSolid());
  const Aabb b = boundingBox(p->mesh_W);
  EXPECT_THAT(b.min, IsNearVec(Vec3(14, -8, -4) * kMillimetre, kPosition_m));
  EXPECT_THAT(b.max, IsNearVec(Vec3(20, -0.5, 4) * kMillimetre, kPosition_m));
  // It joins the pair its label matches.
  EXPECT_THAT(built.model.surfaces[built.model.pairs[0].lower_surface].parts,
              ElementsAre("l46", "l36", "implant37"));
  // An open mesh cannot be added.
  TriMesh open = implant;
  open.triangles.pop_back();
  saveMesh(dir.file("open.ply"), open, kMillimetre);
  s.edits[0].part->mesh_path = dir.file("open.ply");
  const InputError e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "edits.add_part.mesh");
  EXPECT_THAT(e.what(), HasSubstr("closed"));
}

struct Extent {
  double lo, hi;
};
Extent along(const TriMesh& m, const Vec3& a) {
  Extent e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec3& v : m.vertices) e.lo = std::min(e.lo, v.dot(a)), e.hi = std::max(e.hi, v.dot(a));
  return e;
}

TEST(ModelBuilder, CrownReplacesAPresentTooth) {
  // Lower T36: y from -8 to -0.2 mm, occlusal direction +y (the clench axis). With a height
  // offset of -0.3 mm its crown stands from -8 to -0.5 mm. Upper T26: y from 0 to 6 mm,
  // occlusal direction -y; an offset of +0.1 mm brings its crown down to -0.1 mm.
  Scenario s = scenario();
  EditSettings lower = edit(EditSettings::Kind::kCrown, Jaw::kLower, "T36");
  lower.crown_height_offset_m = -0.3 * kMillimetre;
  EditSettings upper = edit(EditSettings::Kind::kCrown, Jaw::kUpper, "T26");
  upper.crown_height_offset_m = 0.1 * kMillimetre;
  upper.crown_fossa_depth_m = 0.5 * kMillimetre;
  s.edits = {lower, upper};
  s.pairs = {pair("teeth", {"T*"}, {"T*"}, s)};
  const BuiltModel built = buildScene(teethAndJoint(), s);
  EXPECT_EQ(findPart(built.parts, "l36"), nullptr);
  EXPECT_EQ(findPart(built.parts, "u26"), nullptr);
  const Part* l = findPart(built.parts, "l36_crown");
  const Part* u = findPart(built.parts, "u26_crown");
  ASSERT_NE(l, nullptr);
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(l->jaw, Jaw::kLower);
  EXPECT_EQ(l->region, "T36");
  EXPECT_EQ(u->jaw, Jaw::kUpper);
  EXPECT_EQ(u->region, "T26");
  EXPECT_TRUE(diagnose(l->mesh_W).closedSolid()) << diagnose(l->mesh_W).problems();
  EXPECT_TRUE(diagnose(u->mesh_W).closedSolid()) << diagnose(u->mesh_W).problems();
  const Extent le = along(l->mesh_W, Vec3::UnitY()), ue = along(u->mesh_W, Vec3::UnitY());
  EXPECT_NEAR(le.lo, -8 * kMillimetre, kPosition_m);
  EXPECT_NEAR(le.hi, -0.5 * kMillimetre, kPosition_m);
  EXPECT_NEAR(ue.hi, 6 * kMillimetre, kPosition_m);
  EXPECT_NEAR(ue.lo, -0.1 * kMillimetre, kPosition_m);
  // Within the tooth's outline in plan.
  const Aabb lb = boundingBox(l->mesh_W);
  EXPECT_GE(lb.min.x(), 2 * kMillimetre);
  EXPECT_LE(lb.max.x(), 12 * kMillimetre);
  EXPECT_GE(lb.min.z(), -5 * kMillimetre);
  EXPECT_LE(lb.max.z(), 5 * kMillimetre);
  // The crowns serve the teeth's pair in their places.
  const Model& m = built.model;
  EXPECT_THAT(m.surfaces[m.pairs[0].lower_surface].parts, ElementsAre("l46", "l36_crown"));
  EXPECT_THAT(m.surfaces[m.pairs[0].upper_surface].parts, ElementsAre("u16", "u26_crown"));
}

TEST(ModelBuilder, CrownFollowsATiltedClenchAxis) {
  // The whole scene and the clench axis turned by a random rotation: the crown's top is the
  // tooth's top along the turned axis.
  testing::Random rng(3);
  Iso3 X = Iso3::Identity();
  X.linear() = rng.rotation();
  PartSet set = teethAndJoint();
  for (Part& p : set.parts) p.mesh_W = transformed(p.mesh_W, X);
  Scenario s = scenario();
  s.clench_axis_W = X.linear() * Vec3::UnitY();
  s.edits = {edit(EditSettings::Kind::kCrown, Jaw::kLower, "T46")};
  const BuiltModel built = buildScene(set, s);
  const Extent e = along(findPart(built.parts, "l46_crown")->mesh_W, s.clench_axis_W);
  EXPECT_NEAR(e.lo, -8 * kMillimetre, kRotatedPosition_m);
  EXPECT_NEAR(e.hi, -0.2 * kMillimetre, kRotatedPosition_m);
}

TEST(ModelBuilder, CrownOnARemovedToothsFootprint) {
  Scenario s = scenario();
  EditSettings crown = edit(EditSettings::Kind::kCrown, Jaw::kLower, "T36");
  crown.crown_height_offset_m = 0.05 * kMillimetre;
  s.edits = {edit(EditSettings::Kind::kRemove, Jaw::kLower, "T36"), crown};
  const BuiltModel built = buildScene(teethAndJoint(), s);
  EXPECT_EQ(findPart(built.parts, "l36"), nullptr);
  const Part* p = findPart(built.parts, "l36_crown");
  ASSERT_NE(p, nullptr);
  const Extent e = along(p->mesh_W, Vec3::UnitY());
  EXPECT_NEAR(e.lo, -8 * kMillimetre, kPosition_m);
  EXPECT_NEAR(e.hi, -0.15 * kMillimetre, kPosition_m);
}

TEST(ModelBuilder, CrownHeightFromTheTouchWithTheAntagonist) {
  // height_from: touch counts the offset from the height at which the crown first touches the
  // antagonist jaw: lower T36 (base at -8 mm) under the upper T26 (bottom at y = 0) touches at a
  // rim height of 8 mm, whatever the original tooth's height.
  Scenario s = scenario();
  EditSettings crown = edit(EditSettings::Kind::kCrown, Jaw::kLower, "T36");
  crown.crown_from_touch = true;
  s.edits = {crown};
  const BuiltModel touching = buildScene(teethAndJoint(), s);
  const Extent e = along(findPart(touching.parts, "l36_crown")->mesh_W, Vec3::UnitY());
  EXPECT_NEAR(e.lo, -8 * kMillimetre, kPosition_m);
  EXPECT_GE(e.hi, -kTouchResolution_m - kPosition_m);
  EXPECT_LE(e.hi, kPosition_m);
  // With an offset, that much below the touch.
  s.edits[0].crown_height_offset_m = -0.1 * kMillimetre;
  const Extent below =
      along(findPart(buildScene(teethAndJoint(), s).parts, "l36_crown")->mesh_W, Vec3::UnitY());
  EXPECT_NEAR(below.hi, e.hi - 0.1 * kMillimetre, kPosition_m);
}

TEST(ModelBuilder, CrownErrors) {
  Scenario s = scenario();
  s.edits = {edit(EditSettings::Kind::kCrown, Jaw::kLower, "T37")};
  InputError e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "edits.crown.tooth");
  EXPECT_THAT(e.what(), HasSubstr("no part labelled 'T37' on the lower jaw"));
  // A crown lower than its own fossa is deep (7.8 mm tooth, -7 mm offset, 1.5 mm fossa).
  EditSettings low = edit(EditSettings::Kind::kCrown, Jaw::kLower, "T36");
  low.crown_height_offset_m = -7 * kMillimetre;
  s.edits = {low};
  e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "edits.crown.height_offset");
  EXPECT_EQ(e.line(), 12);
}

// ---------------------------------------------------------------------------------------------
// Seating

// A joint: the upper surface 0.8 mm above the lower one.
PartSet joint(double gap_mm) {
  PartSet set;
  set.parts.push_back(
      makePart("uLJ", Jaw::kUpper, "LJ",
               box(Vec3(-5, gap_mm, -5), Vec3(5, gap_mm + 4, 5), Eigen::Vector3i(5, 2, 5))));
  set.parts.push_back(makePart("lLJ", Jaw::kLower, "LJ",
                               box(Vec3(-4, -6, -4), Vec3(4, 0, 4), Eigen::Vector3i(4, 3, 4))));
  return set;
}

void expectOffsets(const Model& m, const std::string& label, double upper_m, double lower_m) {
  const int id = labelId(m, label);
  for (const SurfaceModel& sm : m.surfaces)
    for (std::size_t i = 0; i < sm.surface.nodeCount(); ++i)
      if (labelOfAtom(sm.surface.nodeLabel(i)) == id) {
        EXPECT_NEAR(sm.surface.nodeOffset(i), sm.jaw == Jaw::kUpper ? upper_m : lower_m, kGap_m)
            << jawName(sm.jaw) << " node " << i;
      }
}

TEST(ModelBuilder, SeatFillsTheGapSplitByTheUpperFraction) {
  for (double fraction : {0.5, 0.25, 1.0}) {
    Scenario s = scenario();
    s.regions.push_back({"LJ", 0, 0, true, fraction});
    const BuiltModel built = buildScene(joint(0.8), s);
    const Model& m = built.model;
    ASSERT_EQ(built.seated.size(), 1u);
    EXPECT_EQ(built.seated[0].first, "LJ");
    EXPECT_NEAR(built.seated[0].second, 0.8 * kMillimetre, kGap_m);
    expectOffsets(m, "LJ", fraction * 0.8 * kMillimetre, (1 - fraction) * 0.8 * kMillimetre);
    EXPECT_NEAR(minimumGap(m, m.lower_body.X_WL0, labelId(m, "LJ"), 10 * kMillimetre), 0.0, kSeat_m)
        << "fraction " << fraction;
    EXPECT_EQ(built.penetration_at_start.nodes, 0u);
  }
}

TEST(ModelBuilder, SeatIsTakenAfterTheOpening) {
  // Teeth overlapping 0.3 mm beside a joint 0.8 mm apart: separating opens the jaw by ~0.3 mm,
  // and the seat then fills the joint's 1.1 mm.
  PartSet set = joint(0.8);
  set.parts.push_back(makePart("u16", Jaw::kUpper, "T16",
                               box(Vec3(20, 0, -5), Vec3(30, 6, 5), Eigen::Vector3i(4, 2, 4))));
  set.parts.push_back(makePart("l46", Jaw::kLower, "T16",
                               box(Vec3(21, -8, -4), Vec3(29, 0.3, 4), Eigen::Vector3i(4, 2, 4))));
  Scenario s = scenario();
  s.regions.push_back({"LJ", 0, 0, true, 0.5});
  s.initial_penetration.action = InitialPenetrationSettings::Action::kSeparate;
  s.initial_penetration.tolerance_m = 1e-8;
  const BuiltModel built = buildScene(set, s);
  const Model& m = built.model;
  EXPECT_GE(built.opened_m, 0.3 * kMillimetre - kOnset_m - kGap_m);
  EXPECT_LE(built.opened_m, 0.3 * kMillimetre - kOnset_m + 1e-8 + kGap_m);
  ASSERT_EQ(built.seated.size(), 1u);
  EXPECT_NEAR(built.seated[0].second, 0.8 * kMillimetre + built.opened_m, kGap_m);
  EXPECT_NEAR(minimumGap(m, m.lower_body.X_WL0, labelId(m, "LJ"), 10 * kMillimetre), 0.0, kSeat_m);
  EXPECT_EQ(built.penetration_at_start.nodes, 0u);
}

TEST(ModelBuilder, SeatNeedsSurfacesFacingWithinTenMillimetres) {
  Scenario s = scenario();
  s.regions.push_back({"LJ", 0, 0, true, 0.5});
  const InputError e = expectInputError([&] { buildScene(joint(12.0), s); });
  EXPECT_EQ(e.key(), "regions.LJ.seat");
  EXPECT_THAT(e.what(), HasSubstr("within 10 mm"));
}

// ---------------------------------------------------------------------------------------------
// Initial penetration

// Boxes overlapping by 0.3 mm (see tests/analysis/initial_penetration_test.cpp): 36 lower top
// nodes and 25 upper bottom nodes past onset.
PartSet overlapping(double overlap_mm = 0.3) {
  PartSet set;
  set.parts.push_back(makePart("upper_R", Jaw::kUpper, "R",
                               makeBox(Vec3(-5, 0, -5) * kMillimetre, Vec3(5, 5, 5) * kMillimetre,
                                       Eigen::Vector3i(10, 5, 10))));
  set.parts.push_back(
      makePart("lower_R", Jaw::kLower, "R",
               makeBox(Vec3(-2.5, -5, -2.5) * kMillimetre, Vec3(2.5, overlap_mm, 2.5) * kMillimetre,
                       Eigen::Vector3i(5, 5, 5))));
  return set;
}
constexpr std::size_t kOverlappingNodes = 36 + 25;

TEST(ModelBuilder, InitialPenetrationReportLeavesThePose) {
  Scenario s = scenario();
  s.nodes = {{"N", "", Vec3(0, -3, 0) * kMillimetre}};
  const BuiltModel built = buildScene(overlapping(), s);
  EXPECT_EQ(built.penetration_at_rest.nodes, kOverlappingNodes);
  EXPECT_NEAR(built.penetration_at_rest.deepest_m, 0.3 * kMillimetre, kGap_m);
  EXPECT_EQ(built.opened_m, 0.0);
  EXPECT_EQ(built.penetration_at_start.nodes, kOverlappingNodes);
  EXPECT_THAT(Vec3(built.model.lower_body.X_WL0 * built.model.nodes[0].p_LN),
              IsNearVec(Vec3(0, -3, 0) * kMillimetre, kPosition_m));
}

TEST(ModelBuilder, InitialPenetrationOpenMovesTheJawAndItsNodes) {
  Scenario s = scenario();
  s.nodes = {{"N", "", Vec3(0, -3, 0) * kMillimetre}};
  s.initial_penetration.action = InitialPenetrationSettings::Action::kOpen;
  s.initial_penetration.open_m = 0.5 * kMillimetre;
  const BuiltModel rest = buildScene(overlapping(), scenario());
  const BuiltModel built = buildScene(overlapping(), s);
  EXPECT_EQ(built.opened_m, 0.5 * kMillimetre);
  EXPECT_EQ(built.penetration_at_rest.nodes, kOverlappingNodes);
  EXPECT_EQ(built.penetration_at_start.nodes, 0u);
  // The body moved by -0.5 mm along the clench axis (+y); the node moved with it.
  EXPECT_THAT(
      Vec3(built.model.lower_body.X_WL0.translation()),
      IsNearVec(Vec3(rest.model.lower_body.X_WL0.translation() - 0.5 * kMillimetre * Vec3::UnitY()),
                kPosition_m));
  EXPECT_THAT(Vec3(built.model.lower_body.X_WL0 * built.model.nodes[0].p_LN),
              IsNearVec(Vec3(0, -3.5, 0) * kMillimetre, kPosition_m));
  // X_LW0 follows: it still inverts the moved body frame.
  EXPECT_THAT(Vec3(built.model.X_LW0 * built.model.lower_body.X_WL0.translation()),
              IsNearVec(Vec3::Zero(), kPosition_m));
  // An opening smaller than the overlap leaves the rest of it.
  s.initial_penetration.open_m = 0.1 * kMillimetre;
  const BuiltModel part = buildScene(overlapping(), s);
  EXPECT_EQ(part.penetration_at_start.nodes, kOverlappingNodes);
  EXPECT_NEAR(part.penetration_at_start.deepest_m, 0.2 * kMillimetre, kGap_m);
}

TEST(ModelBuilder, InitialPenetrationSeparateOpensBySeparationDistance) {
  const double tolerance = 1e-7;
  const BuiltModel rest = buildScene(overlapping(), scenario());
  Scenario s = scenario();
  s.initial_penetration.action = InitialPenetrationSettings::Action::kSeparate;
  s.initial_penetration.tolerance_m = tolerance;
  const BuiltModel built = buildScene(overlapping(), s);
  EXPECT_EQ(built.opened_m, separationDistance(rest.model, rest.model.lower_body.X_WL0, tolerance));
  EXPECT_GE(built.opened_m, 0.3 * kMillimetre - kOnset_m - kGap_m);
  EXPECT_LE(built.opened_m, 0.3 * kMillimetre - kOnset_m + tolerance + kGap_m);
  EXPECT_EQ(built.penetration_at_rest.nodes, kOverlappingNodes);
  EXPECT_EQ(built.penetration_at_start.nodes, 0u);
  EXPECT_EQ(initialPenetration(built.model, built.model.lower_body.X_WL0).nodes, 0u);
  // Without overlap nothing opens.
  const BuiltModel clear = buildScene(overlapping(-0.2), s);
  EXPECT_EQ(clear.opened_m, 0.0);
}

TEST(ModelBuilder, AnOverlapLeftAtTheStartIsAWarningUnlessWithinTheTolerance) {
  Scenario s = scenario();
  const BuiltModel overlapped = buildScene(overlapping(), s);
  ASSERT_EQ(overlapped.warnings.size(), 1u);
  EXPECT_THAT(overlapped.warnings[0], HasSubstr("61 nodes overlap, the deepest by 0.300 mm"));
  EXPECT_THAT(overlapped.warnings[0], HasSubstr("force spike"));
  s.initial_penetration.tolerance_m = 0.31 * kMillimetre;
  EXPECT_TRUE(buildScene(overlapping(), s).warnings.empty());
}

TEST(ModelBuilder, InitialPenetrationErrorNamesTheKey) {
  Scenario s = scenario();
  s.file = "/study/scan.yaml";
  s.initial_penetration.action = InitialPenetrationSettings::Action::kError;
  const InputError e = expectInputError([&] { buildScene(overlapping(), s); });
  EXPECT_EQ(e.file(), "/study/scan.yaml");
  EXPECT_EQ(e.key(), "initial_penetration.action");
  EXPECT_THAT(e.what(), HasSubstr("61 nodes overlap"));
  EXPECT_THAT(e.what(), HasSubstr("0.300 mm"));  // the depth
  EXPECT_THAT(e.what(), HasSubstr("(R, at"));    // the deepest node's label and place
  // No overlap, no error; nor an overlap within the tolerance, which counts as touching.
  EXPECT_NO_THROW(buildScene(overlapping(-0.2), s));
  s.initial_penetration.tolerance_m = 0.31 * kMillimetre;
  EXPECT_NO_THROW(buildScene(overlapping(), s));
}

// ---------------------------------------------------------------------------------------------
// Nodes, landmarks, springs, loads

TEST(ModelBuilder, NodesAtComputedLandmarksAndPoints) {
  Scenario s = scenario();
  s.nodes = {{"C", "lower_centre", std::nullopt},
             {"P", "u26_centre", std::nullopt},
             {"Q", "", Vec3(1, 2, 3) * kMillimetre}};
  const BuiltModel built = buildScene(teethAndJoint(), s);
  const Model& m = built.model;
  auto world = [&](const std::string& name) {
    return Vec3(m.lower_body.X_WL0 * m.findNode(name)->p_LN);
  };
  // The lower parts' box: x from -12 to 39, y from -8 to -0.2, z from -5 to 5 mm.
  EXPECT_THAT(world("C"), IsNearVec(Vec3(13.5, -4.1, 0) * kMillimetre, kPosition_m));
  EXPECT_THAT(world("P"), IsNearVec(Vec3(7, 3, 0) * kMillimetre, kPosition_m));
  EXPECT_THAT(world("Q"), IsNearVec(Vec3(1, 2, 3) * kMillimetre, kPosition_m));
}

TEST(ModelBuilder, UnknownLandmarkAndUnknownNodesAreErrors) {
  Scenario s = scenario();
  s.nodes = {{"NC", "mandible_centre", std::nullopt}};
  InputError e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "nodes.NC.at");
  EXPECT_THAT(e.what(), HasSubstr("unknown landmark 'mandible_centre'"));
  EXPECT_THAT(e.what(), HasSubstr("lower_centre"));  // the known ones are listed
  EXPECT_THAT(e.what(), HasSubstr("l36_centre"));

  s.nodes = {{"NC", "lower_centre", std::nullopt}};
  s.springs = {{"NR", 50000.0, 0.013, {}}};
  e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "clench.springs.node");
  EXPECT_THAT(e.what(), HasSubstr("unknown node 'NR'"));

  s.springs = {{"NC", 50000.0, 0.013, {}}};
  LoadSettings load;
  load.node = "NL";
  s.loads = {load};
  e = expectInputError([&] { buildScene(teethAndJoint(), s); });
  EXPECT_EQ(e.key(), "loads.node");
  EXPECT_THAT(e.what(), HasSubstr("unknown node 'NL'"));
}

// ---------------------------------------------------------------------------------------------
// Parts from mesh files

TEST(ModelBuilder, PartsFromMeshFilesWithFdiSelection) {
  // A lower file with four teeth and an open gum patch, an upper file with one block: the teeth
  // become T31, T32 (subject's left, +x) and T41, T42, one part each.
  TempDir dir;
  TriMesh lower;
  for (double x : {-7.5, -2.5, 2.5, 7.5})
    append(lower, box(Vec3(x - 2, -6, -2 + 0.05 * x * x), Vec3(x + 2, -0.5, 2 + 0.05 * x * x)));
  TriMesh gum;
  gum.vertices = {Vec3(-10, -7, 0) * kMillimetre, Vec3(10, -7, 0) * kMillimetre,
                  Vec3(10, -7, 8) * kMillimetre, Vec3(-10, -7, 8) * kMillimetre};
  gum.triangles = {Tri(0, 2, 1), Tri(0, 3, 2)};
  append(lower, gum);
  saveMesh(dir.file("lower.ply"), lower, kMillimetre);
  saveMesh(dir.file("upper.obj"), box(Vec3(-10, 0, -3), Vec3(10, 5, 7)), kMillimetre);

  Scenario s = scenario();
  s.file = dir.file("study.yaml");
  PartSettings up;
  up.name = "upper";
  up.jaw = Jaw::kUpper;
  up.region = "T11";
  up.mesh_path = dir.file("upper.obj");
  PartSettings lo;
  lo.name = "lower";
  lo.jaw = Jaw::kLower;
  lo.region = "fdi";
  lo.mesh_path = dir.file("lower.ply");
  lo.select.components = SelectSettings::Components::kClosed;
  lo.fdi.left_W = Vec3::UnitX();
  lo.fdi.anterior_W = -Vec3::UnitZ();  // the teeth curve toward +z behind the incisors
  s.parts = {up, lo};
  s.pairs = {pair("teeth", {"T*"}, {"T*"}, s)};
  const BuiltModel built = buildModel(s);
  EXPECT_THAT(partNames(built.parts),
              ElementsAre("upper", "lower_T31", "lower_T32", "lower_T41", "lower_T42"));
  for (const Part& p : built.parts.parts) {
    EXPECT_TRUE(diagnose(p.mesh_W).closedSolid()) << p.name;
    if (p.jaw == Jaw::kLower) {
      EXPECT_EQ(p.name, "lower_" + p.region);
    }
  }
  // Teeth come in FDI order, not in the order the file keeps its components.
  EXPECT_THAT(regionNames(built.model), ElementsAre("T11", "T31", "T32", "T41", "T42"));
  const Aabb b = boundingBox(findPart(built.parts, "lower_T31")->mesh_W);
  EXPECT_THAT(b.min, IsNearVec(Vec3(0.5, -6, -2 + 0.05 * 6.25) * kMillimetre, kPosition_m));
  EXPECT_TRUE(built.warnings.empty());
}

TEST(ModelBuilder, MeshFileErrors) {
  TempDir dir;
  TriMesh open = box(Vec3(0, -5, 0), Vec3(4, -1, 4));
  open.triangles.pop_back();
  saveMesh(dir.file("open.stl"), open, kMillimetre);
  saveMesh(dir.file("upper.stl"), box(Vec3(0, 0, 0), Vec3(4, 4, 4)), kMillimetre);
  Scenario s = scenario();
  s.file = dir.file("study.yaml");
  PartSettings up;
  up.name = "up";
  up.jaw = Jaw::kUpper;
  up.region = "R";
  up.mesh_path = dir.file("upper.stl");
  PartSettings lo = up;
  lo.name = "lo";
  lo.jaw = Jaw::kLower;
  lo.mesh_path = dir.file("nowhere.stl");
  lo.file = s.file;
  lo.line = 7;
  s.parts = {up, lo};
  // Both a missing and an open mesh are reported at the scenario's part that names them.
  const InputError missing = expectInputError([&] { buildModel(s); });
  EXPECT_EQ(missing.file(), s.file);
  EXPECT_EQ(missing.key(), "parts.lo.mesh");
  EXPECT_EQ(missing.line(), 7);
  EXPECT_THAT(missing.what(), HasSubstr(dir.file("nowhere.stl") + ": mesh file not found"));
  s.parts[1].mesh_path = dir.file("open.stl");
  const InputError e = expectInputError([&] { buildModel(s); });
  EXPECT_EQ(e.file(), s.file);
  EXPECT_EQ(e.key(), "parts.lo.mesh");
  EXPECT_EQ(e.line(), 7);
  EXPECT_THAT(e.what(), HasSubstr(dir.file("open.stl")));
  EXPECT_THAT(e.what(), HasSubstr("closed: false"));
}

// Two 4 mm cubes, upper over lower, as mesh files written in `written_unit_m` and declared in
// `declared_unit_m`.
Scenario cubesFromFiles(const TempDir& dir, double written_unit_m, double declared_unit_m) {
  saveMesh(dir.file("upper.stl"), box(Vec3(0, 0, 0), Vec3(4, 4, 4)), written_unit_m);
  saveMesh(dir.file("lower.stl"), box(Vec3(0, -5, 0), Vec3(4, -1, 4)), written_unit_m);
  Scenario s = scenario();
  s.file = dir.file("study.yaml");
  PartSettings up;
  up.name = "up";
  up.jaw = Jaw::kUpper;
  up.region = "R";
  up.mesh_path = dir.file("upper.stl");
  up.unit_m = declared_unit_m;
  up.file = s.file;
  up.line = 4;
  PartSettings lo = up;
  lo.name = "lo";
  lo.jaw = Jaw::kLower;
  lo.mesh_path = dir.file("lower.stl");
  lo.line = 7;
  s.parts = {up, lo};
  return s;
}

TEST(ModelBuilder, AMeshInMetresDeclaredAsMillimetresIsAnErrorAboutItsUnit) {
  TempDir dir;
  // Scaled 1000 times too small, the cubes are 0.0069 mm across; the 1 um vertex join would have
  // merged their corners and the part been refused as non-manifold, the wrong diagnosis.
  const Scenario s = cubesFromFiles(dir, 1.0, kMillimetre);
  const InputError e = expectInputError([&] { buildModel(s); });
  EXPECT_EQ(e.file(), s.file);
  EXPECT_EQ(e.key(), "parts.up.mesh");
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.what(), HasSubstr("part 'up'"));
  EXPECT_THAT(e.what(), HasSubstr("is 0.0069282 mm across in the unit declared (unit: mm)"));
  EXPECT_THAT(e.what(), HasSubstr("likely in m (write unit: m)"));
  EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("non-manifold")));
}

TEST(ModelBuilder, AMeshInMillimetresDeclaredAsMetresIsAnErrorAboutItsUnit) {
  TempDir dir;
  const Scenario s = cubesFromFiles(dir, kMillimetre, 1.0);
  const InputError e = expectInputError([&] { buildModel(s); });
  EXPECT_EQ(e.key(), "parts.up.mesh");
  EXPECT_THAT(e.what(), HasSubstr("is 6.9282 m across in the unit declared (unit: m)"));
  EXPECT_THAT(e.what(), HasSubstr("likely in mm"));
}

TEST(ModelBuilder, AllowUnusualSizeAcceptsADeliberateSize) {
  TempDir dir;
  Scenario s = cubesFromFiles(dir, kMillimetre, 1.0);
  for (PartSettings& p : s.parts) p.allow_unusual_size = true;
  EXPECT_NO_THROW(buildModel(s));
  // The declared unit right: nothing to allow.
  EXPECT_NO_THROW(buildModel(cubesFromFiles(dir, kMillimetre, kMillimetre)));
}

TEST(ModelBuilder, DegenerateTrianglesAreReportedPerPart) {
  TempDir dir;
  Scenario s = cubesFromFiles(dir, kMillimetre, kMillimetre);
  // The lower cube with a triangle of three corners on one edge, (0,-5,0), (2,-5,0), (4,-5,0).
  TriMesh lower = box(Vec3(0, -5, 0), Vec3(4, -1, 4));
  const int a = static_cast<int>(lower.vertices.size());
  lower.vertices.push_back(Vec3(0, -5, 0) * kMillimetre);
  lower.vertices.push_back(Vec3(2, -5, 0) * kMillimetre);
  lower.vertices.push_back(Vec3(4, -5, 0) * kMillimetre);
  lower.triangles.emplace_back(a, a + 1, a + 2);
  saveMesh(dir.file("lower.stl"), lower, kMillimetre);
  const BuiltModel built = buildModel(s);
  ASSERT_EQ(built.warnings.size(), 1u);
  EXPECT_THAT(built.warnings[0], HasSubstr("part 'lo': 1 degenerate triangle"));
  EXPECT_THAT(built.warnings[0], HasSubstr("dropped"));
  EXPECT_EQ(findPart(built.parts, "lo")->mesh_W.triangleCount(),
            box(Vec3(0, -5, 0), Vec3(4, -1, 4)).triangleCount());
}

}  // namespace
}  // namespace quern::io
