// The parametric human jaw: closed parts, FDI labels, mirror symmetry, centric occlusion, curves of
// Spee and Wilson, the joints (condyle size, eminence slope, joint gap, guidance), the seed's
// Table 5 sizes, resolution, and the coarsest edge the recipe accepts (the recipe file itself:
// human_jaw_recipe_test.cpp).
#include "tools/generators/human_jaw.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/analysis/functional_surface.h"
#include "engine/core/error.h"
#include "engine/core/tolerances.h"
#include "engine/core/units.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/point_triangle.h"
#include "engine/geometry/sphere_fit.h"
#include "engine/io/model_builder.h"
#include "tests/support/expect_error.h"
#include "tests/support/human_jaw_subjects.h"
#include "tests/support/temp_dir.h"
#include "tools/generators/human_jaw_recipe.h"
#include "tools/generators/human_joint.h"
#include "tools/generators/registry.h"

namespace quern::generators {
namespace {

using quern::testing::expectInputError;
using quern::testing::kTable5;
using quern::testing::subjectRecipe;
using Subject = quern::testing::Table5Subject;
using units::kDegree;
using units::kMicrometre;
using units::kMillimetre;
constexpr double mm = kMillimetre;

const std::string& kAsset = quern::testing::kHumanJawAsset;

HumanJawRecipe assetRecipe() {
  return readHumanJawRecipe(kAsset);
}

// Jaws are cached: several tests share each variant.
const PartSet& jawFor(const std::string& key, const HumanJawRecipe& r) {
  static std::map<std::string, PartSet> cache;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, generateHumanJaw(r)).first;
  return it->second;
}

const PartSet& defaultJaw() {
  return jawFor("default", assetRecipe());
}

const PartSet& coarseJaw() {
  HumanJawRecipe r = assetRecipe();
  r.edge_m = 1.0 * mm;
  return jawFor("coarse", r);
}

const PartSet& subjectJaw(int number) {
  return jawFor("subject" + std::to_string(number), subjectRecipe(number));
}

const Part& part(const PartSet& jaw, const std::string& name) {
  for (const Part& p : jaw.parts)
    if (p.name == name) return p;
  throw std::runtime_error("no part " + name);
}

bool hasPart(const PartSet& jaw, const std::string& name) {
  for (const Part& p : jaw.parts)
    if (p.name == name) return true;
  return false;
}

Vec3 landmark(const PartSet& jaw, const std::string& name) {
  for (const Landmark& l : jaw.landmarks)
    if (l.name == name) return l.p_W;
  throw std::runtime_error("no landmark " + name);
}

std::string tooth(int quadrant, int number) {
  return "T" + std::to_string(10 * quadrant + number);
}

std::string toothPart(int quadrant, int number) {
  return (quadrant <= 2 ? "upper_" : "lower_") + tooth(quadrant, number);
}

// The functional surface: triangles facing the antagonist (+z on the lower jaw, -z on the upper).
// Side walls are exactly vertical and the back faces face away, so a small threshold separates
// them cleanly.
TriMesh functionalSurface(const Part& p) {
  const double s = p.jaw == Jaw::kLower ? 1.0 : -1.0;
  TriMesh out;
  std::vector<int> index(p.mesh_W.vertexCount(), -1);
  for (std::size_t t = 0; t < p.mesh_W.triangleCount(); ++t) {
    if (!(s * triangleNormal(p.mesh_W, t).z() > 0.01)) continue;
    Tri f;
    for (int k = 0; k < 3; ++k) {
      int& v = index[p.mesh_W.triangles[t][k]];
      if (v < 0) {
        v = static_cast<int>(out.vertices.size());
        out.vertices.push_back(p.mesh_W.vertices[p.mesh_W.triangles[t][k]]);
      }
      f[k] = v;
    }
    out.triangles.push_back(f);
  }
  return out;
}

// A functional surface as a height field z(x, y): linear on its facets, located through a bucket
// grid over their plan boxes.
class HeightField {
 public:
  explicit HeightField(TriMesh surface) : mesh_(std::move(surface)) {
    for (const Vec3& v : mesh_.vertices) box_.grow(v);
    nx_ = static_cast<int>(box_.extent().x() / kCell) + 1;
    ny_ = static_cast<int>(box_.extent().y() / kCell) + 1;
    buckets_.resize(static_cast<std::size_t>(nx_ * ny_));
    for (std::size_t t = 0; t < mesh_.triangleCount(); ++t) {
      Aabb b;
      for (int k = 0; k < 3; ++k) b.grow(mesh_.corner(t, k));
      for (int i = cellX(b.min.x()); i <= cellX(b.max.x()); ++i)
        for (int j = cellY(b.min.y()); j <= cellY(b.max.y()); ++j)
          buckets_[static_cast<std::size_t>(i * ny_ + j)].push_back(t);
    }
  }

  std::optional<double> at(double x, double y) const {
    if (x < box_.min.x() || x > box_.max.x() || y < box_.min.y() || y > box_.max.y())
      return std::nullopt;
    for (std::size_t t : buckets_[static_cast<std::size_t>(cellX(x) * ny_ + cellY(y))]) {
      const Vec3& a = mesh_.corner(t, 0);
      const Vec3& b = mesh_.corner(t, 1);
      const Vec3& c = mesh_.corner(t, 2);
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
      const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
      // Query nodes coincide with target nodes and edges: accept round-off (barycentric units).
      const double eps = 1e-9;
      if (u >= -eps && v >= -eps && u + v <= 1.0 + eps)
        return a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
    }
    return std::nullopt;
  }
  const TriMesh& mesh() const { return mesh_; }
  const Aabb& box() const { return box_; }

 private:
  static constexpr double kCell = 1.0 * mm;
  int cellX(double x) const {
    return std::clamp(static_cast<int>((x - box_.min.x()) / kCell), 0, nx_ - 1);
  }
  int cellY(double y) const {
    return std::clamp(static_cast<int>((y - box_.min.y()) / kCell), 0, ny_ - 1);
  }
  TriMesh mesh_;
  Aabb box_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::size_t>> buckets_;
};

// Smallest vertical gap between a lower and an upper functional surface over their overlap,
// sampled at the nodes of both (the engine's contact is node to surface, both ways).
std::optional<double> minimumGap(const HeightField& lower, const HeightField& upper) {
  std::optional<double> gap;
  for (const Vec3& p : lower.mesh().vertices)
    if (auto z = upper.at(p.x(), p.y())) gap = std::min(gap.value_or(*z - p.z()), *z - p.z());
  for (const Vec3& p : upper.mesh().vertices)
    if (auto z = lower.at(p.x(), p.y())) gap = std::min(gap.value_or(p.z() - *z), p.z() - *z);
  return gap;
}

// Exact closest approach from the nodes of `a` to the facets of `b`, facets pruned by their boxes.
struct Closest {
  double distance = std::numeric_limits<double>::infinity();
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();
};
Closest closest(const std::vector<Vec3>& nodes, const TriMesh& b, double within) {
  std::vector<Aabb> boxes(b.triangleCount());
  for (std::size_t t = 0; t < b.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) boxes[t].grow(b.corner(t, k));
  Closest c;
  c.distance = within;
  for (const Vec3& p : nodes)
    for (std::size_t t = 0; t < b.triangleCount(); ++t) {
      if (boxes[t].squaredDistance(p) > c.distance * c.distance) continue;
      const Vec3 q =
          closestPointOnTriangle(p, b.corner(t, 0), b.corner(t, 1), b.corner(t, 2)).point;
      if ((q - p).norm() < c.distance) c = {(q - p).norm(), p, q};
    }
  return c;
}

// --- closed parts ---------------------------------------------------------------------------

void expectClosedParts(const PartSet& jaw, int teeth_per_jaw) {
  ASSERT_EQ(jaw.parts.size(), static_cast<std::size_t>(2 * teeth_per_jaw + 4));
  for (const Part& p : jaw.parts) {
    const MeshDiagnosis d = diagnose(p.mesh_W);
    EXPECT_TRUE(d.closedSolid()) << p.name << ": " << d.problems();
    EXPECT_EQ(d.degenerate_triangles, 0u) << p.name;
    int components = 0;
    triangleComponents(p.mesh_W, &components);
    EXPECT_EQ(components, 1) << p.name << " must be one solid";
    // Genus 0 (a deformed block or ball): Euler's formula for a closed triangle mesh.
    EXPECT_EQ(p.mesh_W.triangleCount() + 4, 2 * p.mesh_W.vertexCount()) << p.name;
    EXPECT_TRUE(p.closed) << p.name;
    EXPECT_EQ(p.name, std::string(jawName(p.jaw)) + "_" + p.region);
  }
}

TEST(HumanJaw, PartsAreClosedOutwardManifoldSolidsAtDefaultEdge) {
  expectClosedParts(defaultJaw(), 16);
}

TEST(HumanJaw, PartsAreClosedOutwardManifoldSolidsAtCoarseEdge) {
  expectClosedParts(coarseJaw(), 16);
}

TEST(HumanJaw, FourteenTeethDropTheThirdMolars) {
  HumanJawRecipe r = assetRecipe();
  r.teeth_per_jaw = 14;
  const PartSet& jaw = jawFor("fourteen", r);
  expectClosedParts(jaw, 14);
  for (int q = 1; q <= 4; ++q) {
    EXPECT_TRUE(hasPart(jaw, toothPart(q, 7)));
    EXPECT_FALSE(hasPart(jaw, toothPart(q, 8)));
  }
}

TEST(HumanJaw, EveryTable5SubjectMakesClosedParts) {
  for (const Subject& s : kTable5) {
    SCOPED_TRACE("subject " + std::to_string(s.number));
    expectClosedParts(subjectJaw(s.number), 16);
  }
  // An edge that divides none of the crown sizes, on the most distorted subject (z x 1.35,
  // y x 0.71): footprints snap to the grid.
  HumanJawRecipe r = subjectRecipe(3);
  r.edge_m = 0.37 * mm;
  expectClosedParts(generateHumanJaw(r), 16);
}

// --- FDI labels, order, symmetry --------------------------------------------------------------

void expectFdiLayout(const PartSet& jaw, int last) {
  const Vec3 incisal = landmark(jaw, "incisal_point");
  for (int q = 1; q <= 4; ++q) {
    const bool upper = q <= 2;
    const bool right = q == 1 || q == 4;  // the subject's right: x < 0
    double previous = -1.0;
    for (int n = 1; n <= last; ++n) {
      const Part& p = part(jaw, toothPart(q, n));
      EXPECT_EQ(p.region, tooth(q, n));
      EXPECT_EQ(p.jaw, upper ? Jaw::kUpper : Jaw::kLower);
      const Vec3 c = landmark(jaw, tooth(q, n) + "_centre");
      EXPECT_EQ(c.x() < 0.0, right) << tooth(q, n);
      // Every vertex on its own side of the midsagittal plane (the central incisors meet on it).
      const Aabb box = boundingBox(p.mesh_W);
      EXPECT_LE(right ? box.max.x() : -box.min.x(), tol::kCoincident_m) << tooth(q, n);
      // Upper crowns above their antagonists (the lower crown of the same number and side).
      if (upper) {
        const Vec3 a = landmark(jaw, tooth(q == 1 ? 4 : 3, n) + "_centre");
        EXPECT_GT(c.z(), a.z()) << tooth(q, n);
      }
      // Along the arch: farther from the incisal point with every tooth number.
      const double d = (c - incisal).norm();
      EXPECT_GT(d, previous) << tooth(q, n);
      previous = d;
    }
  }
}

TEST(HumanJaw, FdiQuadrantsAndOrderAlongTheArch) {
  expectFdiLayout(defaultJaw(), 8);
  HumanJawRecipe r = assetRecipe();
  r.teeth_per_jaw = 14;
  expectFdiLayout(jawFor("fourteen", r), 7);
  expectFdiLayout(subjectJaw(1), 8);
}

TEST(HumanJaw, RightIsTheExactMirrorOfLeft) {
  const PartSet& jaw = defaultJaw();
  std::vector<std::pair<std::string, std::string>> pairs = {{"lower_LJ", "lower_RJ"},
                                                            {"upper_LJ", "upper_RJ"}};
  for (int n = 1; n <= 8; ++n) {
    pairs.emplace_back(toothPart(2, n), toothPart(1, n));
    pairs.emplace_back(toothPart(3, n), toothPart(4, n));
  }
  for (const auto& [l, r] : pairs) {
    const TriMesh& left = part(jaw, l).mesh_W;
    const TriMesh& right = part(jaw, r).mesh_W;
    ASSERT_EQ(left.vertexCount(), right.vertexCount()) << l;
    ASSERT_EQ(left.triangleCount(), right.triangleCount()) << l;
    std::size_t mismatches = 0;
    // Exact: mirroring negates x, which is exact in floating point.
    for (std::size_t v = 0; v < left.vertexCount(); ++v)
      if (left.vertices[v] !=
          Vec3(-right.vertices[v].x(), right.vertices[v].y(), right.vertices[v].z()))
        ++mismatches;
    for (std::size_t t = 0; t < left.triangleCount(); ++t)
      if (left.triangles[t] !=
          Tri(right.triangles[t][0], right.triangles[t][2], right.triangles[t][1]))
        ++mismatches;
    EXPECT_EQ(mismatches, 0u) << l << " / " << r;
  }
  for (const auto& [l, r] : {std::pair{"LJ_head", "RJ_head"}, std::pair{"LJ_seat", "RJ_seat"},
                             std::pair{"bite_point_left", "bite_point_right"}}) {
    const Vec3 a = landmark(jaw, l), b = landmark(jaw, r);
    EXPECT_EQ(a, Vec3(-b.x(), b.y(), b.z())) << l;
  }
  for (const char* midline : {"incisal_point", "mandible_centre", "monson_centre", "menton"})
    EXPECT_EQ(landmark(jaw, midline).x(), 0.0) << midline;
}

// --- centric occlusion ------------------------------------------------------------------------

struct Occlusion {
  std::map<std::string, double> smallest;  // per crown: its smallest gap to any antagonist
  double overall = std::numeric_limits<double>::infinity();
};

Occlusion occlusion(const PartSet& jaw) {
  std::map<std::string, HeightField> fields;
  for (const Part& p : jaw.parts)
    if (p.region[0] == 'T') fields.emplace(p.name, HeightField(functionalSurface(p)));
  Occlusion o;
  for (const auto& [ln, lf] : fields) {
    if (ln.rfind("lower_", 0) != 0) continue;
    for (const auto& [un, uf] : fields) {
      if (un.rfind("upper_", 0) != 0) continue;
      const auto g = minimumGap(lf, uf);
      if (!g) continue;
      for (const std::string& name : {ln, un}) {
        auto [it, fresh] = o.smallest.emplace(name, *g);
        if (!fresh) it->second = std::min(it->second, *g);
      }
      o.overall = std::min(o.overall, *g);
    }
  }
  return o;
}

void expectCentricOcclusion(const PartSet& jaw, const HumanJawRecipe& r) {
  const Occlusion o = occlusion(jaw);
  // Touching, no interpenetration: 1 um is 1/10 of the smallest penetration of interest.
  EXPECT_GE(o.overall, -1.0 * kMicrometre);
  EXPECT_LE(o.overall, 1.0 * kMicrometre);
  for (int q = 1; q <= 4; ++q)
    for (int n = 1; n <= r.lastTooth(); ++n) {
      const std::string name = toothPart(q, n);
      ASSERT_TRUE(o.smallest.count(name)) << name << " has no antagonist";
      const double g = o.smallest.at(name);
      if (n >= 4) {
        // Premolars and molars in contact: within 50 um, the penetration a clench produces.
        EXPECT_GE(g, -1.0 * kMicrometre) << name;
        EXPECT_LE(g, 50.0 * kMicrometre) << name;
      } else {
        // Incisors and canines clear: normal incisal clearance in centric occlusion 0.1-0.5 mm.
        EXPECT_GE(g, 0.1 * mm) << name;
        EXPECT_LE(g, 0.5 * mm) << name;
      }
    }
}

TEST(HumanJaw, CentricOcclusionPosteriorTeethTouchIncisorsClear) {
  expectCentricOcclusion(defaultJaw(), assetRecipe());
}

TEST(HumanJaw, CentricOcclusionHoldsAtCoarseEdgeWithFourteenTeethAndForEverySubject) {
  HumanJawRecipe coarse = assetRecipe();
  coarse.edge_m = 1.0 * mm;
  expectCentricOcclusion(coarseJaw(), coarse);
  HumanJawRecipe fourteen = assetRecipe();
  fourteen.teeth_per_jaw = 14;
  expectCentricOcclusion(jawFor("fourteen", fourteen), fourteen);
  for (const Subject& s : kTable5) {
    SCOPED_TRACE("subject " + std::to_string(s.number));
    expectCentricOcclusion(subjectJaw(s.number), subjectRecipe(s.number));
  }
}

TEST(HumanJaw, IncisorsOverlapWithNormalOverjetAndOverbiteAndClearIn3d) {
  const PartSet& jaw = defaultJaw();
  for (int side : {1, 2}) {  // upper right over lower right, upper left over lower left
    const int lower_q = side == 1 ? 4 : 3;
    const Part& upper = part(jaw, toothPart(side, 1));
    const Part& lower = part(jaw, toothPart(lower_q, 1));
    const Aabb ub = boundingBox(upper.mesh_W), lb = boundingBox(lower.mesh_W);
    // Overbite: the upper incisal edge below the lower one; overjet: in front of the lower
    // labial face. Normal values 2-3 mm each; the range allows 0.5 mm either way.
    const double overbite = lb.max.z() - ub.min.z();
    const double overjet = lb.min.y() - ub.min.y();
    EXPECT_GE(overbite, 1.5 * mm) << side;
    EXPECT_LE(overbite, 3.5 * mm) << side;
    EXPECT_GE(overjet, 1.5 * mm) << side;
    EXPECT_LE(overjet, 3.5 * mm) << side;
    // The closest approach in 3D (what the engine's contact sees): clear, but not far.
    const TriMesh lf = functionalSurface(lower), uf = functionalSurface(upper);
    const Closest a = closest(lf.vertices, uf, 2.0 * mm);
    const Closest b = closest(uf.vertices, lf, 2.0 * mm);
    const double d = std::min(a.distance, b.distance);
    EXPECT_GE(d, 0.1 * mm) << side;
    EXPECT_LE(d, 0.5 * mm) << side;
    RecordProperty("overbite_mm", std::to_string(overbite / mm));
    RecordProperty("overjet_mm", std::to_string(overjet / mm));
    RecordProperty("incisal_clearance_3d_mm", std::to_string(d / mm));
  }
}

TEST(HumanJaw, UpperBuccalCuspsOverlapTheLowerOnesLaterally) {
  const PartSet& jaw = defaultJaw();
  const Vec3 c = landmark(jaw, "monson_centre");  // the default is unscaled: a true sphere
  for (int n = 4; n <= 8; ++n) {
    // Arch frame at the crown (left side): t along the lower arch distally, b buccally; heights
    // along the Monson sphere's normal (toward its centre), so the curve of Spee drops out.
    const Vec3 prev = landmark(jaw, tooth(3, n - 1) + "_centre");
    const Vec3 next = landmark(jaw, tooth(3, std::min(n + 1, 8)) + "_centre");
    const Eigen::Vector2d t = (next - prev).head<2>().normalized();
    const Eigen::Vector2d b(t.y(), -t.x());
    auto height = [&c](const Vec3& p) { return -(p - c).norm(); };
    const TriMesh lower = functionalSurface(part(jaw, toothPart(3, n)));
    const TriMesh upper = functionalSurface(part(jaw, toothPart(2, n)));
    const double lb = b.dot(landmark(jaw, tooth(3, n) + "_centre").head<2>());
    const double ub = b.dot(landmark(jaw, tooth(2, n) + "_centre").head<2>());
    // The stretch of arch both crowns cover.
    auto span = [&t](const TriMesh& m) {
      Eigen::Vector2d r(1.0, -1.0);
      for (const Vec3& v : m.vertices)
        r = Eigen::Vector2d(std::min(r[0], t.dot(v.head<2>())), std::max(r[1], t.dot(v.head<2>())));
      return r;
    };
    const Eigen::Vector2d ls = span(lower), us = span(upper);
    const double t0 = std::max(ls[0], us[0]), t1 = std::min(ls[1], us[1]);
    std::optional<Vec3> lower_tip, upper_tip;
    for (const Vec3& v : lower.vertices) {
      const double s = t.dot(v.head<2>());
      if (s >= t0 && s <= t1 && b.dot(v.head<2>()) > lb &&
          (!lower_tip || height(v) > height(*lower_tip)))
        lower_tip = v;
    }
    for (const Vec3& v : upper.vertices) {
      const double s = t.dot(v.head<2>());
      if (s >= t0 && s <= t1 && b.dot(v.head<2>()) > ub &&
          (!upper_tip || height(v) < height(*upper_tip)))
        upper_tip = v;
    }
    ASSERT_TRUE(lower_tip && upper_tip) << n;
    EXPECT_GT(b.dot(upper_tip->head<2>()), b.dot(lower_tip->head<2>()) + 1.0 * mm)
        << n << ": upper buccal cusps outside the lower ones";
    EXPECT_LT(height(*upper_tip), height(*lower_tip)) << n << ": ... and reaching below their tips";
  }
}

TEST(HumanJaw, RestPoseConvergesWhenTheEdgeIsHalved) {
  // Smooth crowns: the seating shifts (each crown's vertical placement) move by far less than the
  // cusp height when the grid is refined. 50 um: the contact tolerance above.
  HumanJawRecipe r = assetRecipe();
  HumanJawReport coarse, fine;
  generateHumanJaw(r, &coarse);
  r.edge_m *= 0.5;
  generateHumanJaw(r, &fine);
  ASSERT_EQ(coarse.crown_shifts.size(), fine.crown_shifts.size());
  for (std::size_t k = 0; k < coarse.crown_shifts.size(); ++k)
    EXPECT_NEAR(coarse.crown_shifts[k].second, fine.crown_shifts[k].second, 50.0 * kMicrometre)
        << coarse.crown_shifts[k].first;
}

// --- curves of Spee and Wilson -----------------------------------------------------------------

std::vector<Vec3> lowerOcclusalNodes(const PartSet& jaw) {
  std::vector<Vec3> out;
  for (const Part& p : jaw.parts)
    if (p.jaw == Jaw::kLower && p.region[0] == 'T') {
      const TriMesh f = functionalSurface(p);
      out.insert(out.end(), f.vertices.begin(), f.vertices.end());
    }
  return out;
}

Vec3 highestNode(const Part& p) {
  const TriMesh f = functionalSurface(p);
  return *std::max_element(f.vertices.begin(), f.vertices.end(),
                           [](const Vec3& a, const Vec3& b) { return a.z() < b.z(); });
}

TEST(HumanJaw, LowerOcclusalSurfaceLiesOnAMonsonSphereAboveTheArch) {
  for (const PartSet* jaw : {&defaultJaw(), &coarseJaw()}) {
    const std::vector<Vec3> nodes = lowerOcclusalNodes(*jaw);
    const SphereFit s = fitSphere(nodes);
    ASSERT_TRUE(s.valid);
    // Monson: a sphere of about 4 inches; adults 90-110 mm (the recipe's band).
    EXPECT_GE(s.radius_m, 90.0 * mm);
    EXPECT_LE(s.radius_m, 110.0 * mm);
    // In the midsagittal plane (symmetric node set: round-off only) ...
    EXPECT_NEAR(s.centre.x(), 0.0, 1.0 * kMicrometre);
    // ... above the occlusal surface and over the arch, between incisors and last molars.
    double top = -1.0, y_front = 1.0, y_back = -1.0;
    for (const Vec3& p : nodes)
      top = std::max(top, p.z()), y_front = std::min(y_front, p.y()),
      y_back = std::max(y_back, p.y());
    EXPECT_GT(s.centre.z(), top + 50.0 * mm);
    EXPECT_GT(s.centre.y(), y_front);
    EXPECT_LT(s.centre.y(), y_back);
    // The relief (cusps, fossae, incisal slopes) stays within ~1 mm of the sphere.
    EXPECT_LT(s.rms_residual_m, 1.0 * mm);
    // The generator's own (unscaled) sphere agrees with the fit to within the relief's bias.
    EXPECT_LT((s.centre - landmark(*jaw, "monson_centre")).norm(), 5.0 * mm);
    RecordProperty("monson_fit", "centre_mm (" + std::to_string(s.centre.x() / mm) + ", " +
                                     std::to_string(s.centre.y() / mm) + ", " +
                                     std::to_string(s.centre.z() / mm) + ") radius_mm " +
                                     std::to_string(s.radius_m / mm));
  }
}

TEST(HumanJaw, CurveOfSpeeIsConcaveUpAndCurveOfWilsonTiltsTheMolarsLingually) {
  const PartSet& jaw = defaultJaw();
  const std::vector<Vec3> nodes = lowerOcclusalNodes(jaw);
  // Heights above the occlusal plane: the least-squares plane z = a y + b through the lower
  // occlusal nodes (x drops out by symmetry).
  Eigen::MatrixXd A(nodes.size(), 2);
  Eigen::VectorXd z(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) A.row(i) << nodes[i].y(), 1.0, z[i] = nodes[i].z();
  const Eigen::Vector2d plane = A.colPivHouseholderQr().solve(z);
  auto height = [&](const Vec3& p) { return p.z() - plane[0] * p.y() - plane[1]; };
  for (int q : {3, 4}) {
    const Vec3 canine = highestNode(part(jaw, toothPart(q, 3)));
    const Vec3 m1 = highestNode(part(jaw, toothPart(q, 6)));
    const Vec3 last = highestNode(part(jaw, toothPart(q, 8)));
    EXPECT_LT(height(m1), height(canine) - 0.5 * mm) << q;
    EXPECT_LT(height(m1), height(last) - 0.5 * mm) << q;
    // Clinical depth of the curve: the first molar below the chord from the canine tip to the
    // last molar's highest cusp, in the sagittal projection; normal adult depth 1.5-2.5 mm.
    const double chord =
        canine.z() + (last.z() - canine.z()) * (m1.y() - canine.y()) / (last.y() - canine.y());
    EXPECT_GE(chord - m1.z(), 1.0 * mm) << q;
    EXPECT_LE(chord - m1.z(), 3.0 * mm) << q;
    RecordProperty("spee_depth_mm", std::to_string((chord - m1.z()) / mm));
    // Wilson: the lower molars' buccal cusps stand higher than their lingual cusps.
    for (int n = 6; n <= 8; ++n) {
      const Vec3 c = landmark(jaw, tooth(q, n) + "_centre");
      double buccal = -1.0, lingual = -1.0;
      for (const Vec3& v : functionalSurface(part(jaw, toothPart(q, n))).vertices)
        (std::abs(v.x()) > std::abs(c.x()) ? buccal : lingual) =
            std::max(std::abs(v.x()) > std::abs(c.x()) ? buccal : lingual, v.z());
      EXPECT_GT(buccal, lingual) << tooth(q, n);
    }
  }
}

// --- joints -----------------------------------------------------------------------------------

TEST(HumanJaw, CondylesAreTwentyByTenMillimetresWithAxesTurnedTowardTheMidlinePosteriorly) {
  const HumanJawRecipe r = assetRecipe();
  // Measured in the plane across the articular normal: the condyle turned back by its frontal
  // tilt about the y axis (the seat's normal checks the tilt itself, expectJointGap).
  TriMesh c = part(defaultJaw(), "lower_LJ").mesh_W;
  const Mat3 untilt =
      Eigen::AngleAxisd(r.condyle_frontal_tilt_rad, Vec3::UnitY()).toRotationMatrix();
  for (Vec3& v : c.vertices) v = untilt * v;
  // The plan diameter and its direction: the widest projection over directions 0.05 deg apart.
  double best = 0.0, best_angle = 0.0;
  for (int k = 0; k < 3600; ++k) {
    const double a = k * 0.05 * kDegree;
    const Eigen::Vector2d e(std::cos(a), std::sin(a));
    double lo = 1.0, hi = -1.0;
    for (const Vec3& v : c.vertices) {
      const double s = e.dot(v.head<2>());
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
    if (hi - lo > best) best = hi - lo, best_angle = a;
  }
  const Eigen::Vector2d across(-std::sin(best_angle), std::cos(best_angle));
  double lo = 1.0, hi = -1.0;
  for (const Vec3& v : c.vertices) {
    const double s = across.dot(v.head<2>());
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  // The poles are mesh vertices: the extents are exact up to round-off; 10 um allows for the
  // 0.05 deg direction steps (cosine error 4e-7 of 20 mm).
  EXPECT_NEAR(best, r.condyle_mediolateral_m, 10.0 * kMicrometre);
  EXPECT_NEAR(hi - lo, r.condyle_anteroposterior_m, 10.0 * kMicrometre);
  // Long axis angle to the transverse (x) axis, and which way: the left condyle's lateral pole
  // (larger x) lies anterior (smaller y) of its medial pole.
  double angle = std::fmod(best_angle, units::kPi);
  Eigen::Vector2d axis(std::cos(angle), std::sin(angle));
  if (axis.x() < 0.0) axis = -axis;
  EXPECT_LT(axis.y(), 0.0) << "lateral pole anterior";
  EXPECT_NEAR(std::atan2(-axis.y(), axis.x()), r.condyle_axis_angle_rad, 0.1 * kDegree);
  EXPECT_GE(r.condyle_axis_angle_rad, 10.0 * kDegree);
  EXPECT_LE(r.condyle_axis_angle_rad, 20.0 * kDegree);
}

struct JointAtRest {
  Closest seat;         // closest approach between the articular surfaces
  TriMesh condyle_top;  // the condyle's upward-facing facets
  HeightField roof;     // the fossa's articular surface
};

JointAtRest jointAtRest(const PartSet& jaw, const std::string& side) {
  const Part& condyle = part(jaw, "lower_" + side);
  const Part& fossa = part(jaw, "upper_" + side);
  JointAtRest j{{}, functionalSurface(condyle), HeightField(functionalSurface(fossa))};
  // Both ways, node to facets: the engine's two-way contact.
  const Closest a = closest(j.condyle_top.vertices, j.roof.mesh(), 5.0 * mm);
  const Closest b = closest(j.roof.mesh().vertices, j.condyle_top, 5.0 * mm);
  j.seat = a.distance <= b.distance ? a : Closest{b.distance, b.to, b.from};
  return j;
}

// The articular normal at the seat of the left (LJ) or right joint: e_z turned toward the midline
// by the recipe's frontal tilt, then through the subject's scaling (normals scale by 1 / factor).
Vec3 articularNormal(const HumanJawRecipe& r, const char* side) {
  const HumanJawLayout l = humanJawLayout(r);
  const double medial = std::string(side) == "LJ" ? -1.0 : 1.0;
  const Vec3 n(medial * std::sin(r.condyle_frontal_tilt_rad), 0.0,
               std::cos(r.condyle_frontal_tilt_rad));
  return n.cwiseQuotient(l.factor).normalized();
}

void expectJointGap(const PartSet& jaw, const HumanJawRecipe& r) {
  const double joint_gap_m = r.joint_gap_m, edge_m = r.edge_m;
  const HumanJawLayout l = humanJawLayout(r);
  const double s = std::min(l.factor.x(), l.factor.y());
  const double roof_radius_m = r.fossa_anteroposterior_radius_m * s * s / l.factor.z();
  const Vec3 pole_LJ = l.apply(leftJointFrame(r).pole());
  for (const char* side : {"LJ", "RJ"}) {
    const JointAtRest j = jointAtRest(jaw, side);
    // Exactly joint_gap: the generator moved the roof to it; 1 um (1/10 of a relevant
    // penetration) allows for nothing but round-off.
    EXPECT_NEAR(j.seat.distance, joint_gap_m, 1.0 * kMicrometre) << side;
    // The seat is the condyle's pole and the common normal there the articular normal, turned
    // toward the midline by the frontal tilt (a clench loads the joint along it), but for the
    // facets: the closest facet of a roof of curvature radius rho, gridded at the edge h, tilts by
    // up to ~h / rho (rho: the smaller radius, across the condyle's axis, after scaling).
    const Vec3 n = (j.seat.to - j.seat.from).normalized();
    const Vec3 expected = articularNormal(r, side);
    EXPECT_LT(std::acos(std::min(n.dot(expected), 1.0)), std::atan(edge_m / roof_radius_m)) << side;
    // The pole is a node and, unscaled, the seat (1 um: round-off). Scaling turns normals by
    // 1 / factor but moves points by factor, so on a stretched subject (factors beyond 1 %) the
    // closest pair may be a neighbouring node: within 1.5 edges (a diagonal one is sqrt(2) away).
    const Vec3 pole =
        std::string(side) == "LJ" ? pole_LJ : Vec3(-pole_LJ.x(), pole_LJ.y(), pole_LJ.z());
    const bool stretched = (l.factor - Vec3::Ones()).cwiseAbs().maxCoeff() > 0.01;
    EXPECT_LT((j.seat.from - pole).norm(), stretched ? 1.5 * edge_m : 1.0 * kMicrometre) << side;
    EXPECT_LT((j.seat.from - landmark(jaw, std::string(side) + "_seat")).norm(), 0.05 * mm);
  }
}

TEST(HumanJaw, JointSurfacesAreJointGapApartAtTheSeat) {
  expectJointGap(defaultJaw(), assetRecipe());
  HumanJawRecipe coarse = assetRecipe();
  coarse.edge_m = 1.0 * mm;
  expectJointGap(coarseJaw(), coarse);
  // Another gap: the rest pose is computed, not assumed; no tilt; and every scaled subject.
  HumanJawRecipe r = assetRecipe();
  r.joint_gap_m = 0.7 * mm;
  expectJointGap(generateHumanJaw(r), r);
  HumanJawRecipe upright = coarse;
  upright.condyle_frontal_tilt_rad = 0.0;
  expectJointGap(generateHumanJaw(upright), upright);
  for (const Subject& s : kTable5) {
    SCOPED_TRACE("subject " + std::to_string(s.number));
    expectJointGap(subjectJaw(s.number), subjectRecipe(s.number));
  }
}

// Angle of the eminence's posterior slope to the occlusal plane, in the sagittal section
// through the seat: the steepest descent anteriorly along the roof.
double eminenceSlope(const PartSet& jaw) {
  const JointAtRest j = jointAtRest(jaw, "LJ");
  const Vec3 inc = landmark(jaw, "incisal_point");
  const Vec3 mb = landmark(jaw, "T36_mesiobuccal_cusp");
  const double tilt = std::atan2(mb.z() - inc.z(), mb.y() - inc.y());
  const double x = j.seat.to.x(), step = 0.25 * mm;
  double steepest = -1.0;
  for (double y = j.seat.to.y(); y - step > j.roof.box().min.y(); y -= step) {
    const auto z0 = j.roof.at(x, y), z1 = j.roof.at(x, y - step);
    if (!z0 || !z1) continue;
    steepest = std::max(steepest, std::atan2(*z0 - *z1, step));
  }
  return steepest - tilt;
}

TEST(HumanJaw, EminencePosteriorSlopeFollowsTheRecipe) {
  const HumanJawRecipe r = assetRecipe();
  const double slope = eminenceSlope(defaultJaw());
  EXPECT_GE(slope, 25.0 * kDegree);
  EXPECT_LE(slope, 40.0 * kDegree);
  // The recipe's angle within 1.5 deg: the roof's curvature along the condyle axis adds up to
  // ~0.7 deg to the sagittal section, the occlusal plane moves with seating by <0.1 deg.
  EXPECT_NEAR(slope, r.eminence_slope_rad, 1.5 * kDegree);
  HumanJawRecipe steep = r;
  steep.eminence_slope_rad = 38.0 * kDegree;
  steep.edge_m = 1.0 * mm;
  EXPECT_NEAR(eminenceSlope(generateHumanJaw(steep)), steep.eminence_slope_rad, 1.5 * kDegree);
  RecordProperty("eminence_slope_deg", std::to_string(slope / kDegree));
}

TEST(HumanJaw, BalancingCondyleMovingForwardAndMediallyMustDescendTheEminence) {
  const HumanJawRecipe r = assetRecipe();
  const PartSet& jaw = defaultJaw();
  const JointAtRest j = jointAtRest(jaw, "LJ");
  // Smallest vertical clearance between the condyle's top and the roof, with the condyle moved
  // horizontally by d.
  auto clearance = [&](const Vec3& d) {
    double c = std::numeric_limits<double>::infinity();
    for (const Vec3& p : j.condyle_top.vertices)
      if (auto z = j.roof.at(p.x() + d.x(), p.y() + d.y())) c = std::min(c, *z - p.z());
    return c;
  };
  const double rest = clearance(Vec3::Zero());
  // Vertically, the gap along the tilted normal is longer by 1 / cos(tilt) (parallel tangent
  // planes at the seat; the curvatures change it by less than the 0.02 mm of mesh sag).
  EXPECT_NEAR(rest, r.joint_gap_m / std::cos(r.condyle_frontal_tilt_rad), 0.02 * mm)
      << "vertical clearance at rest ~ the normal gap";
  // In a lateral excursion to the right the left (balancing) condyle travels forward, down and
  // medially. 4 mm forward and 1 mm medially take its top ~4.1 mm across the roof, where the
  // fossa (radius 8 mm) lies R - sqrt(R^2 - t^2) = 1.14 mm lower: the condyle must come down at
  // least that much (less the 0.02 mm of mesh sag) to keep the joint gap.
  const double t = 4.12 * mm, R = r.fossa_anteroposterior_radius_m;
  const double drop = R - std::sqrt(R * R - t * t);
  const double moved = clearance(Vec3(-1.0 * mm, -4.0 * mm, 0.0));
  EXPECT_LT(moved, rest - drop + 0.02 * mm);
  // Backward it cannot go far either: the postglenoid slope closes the gap too.
  EXPECT_LT(clearance(Vec3(0.0, 2.0 * mm, 0.0)), rest);
  RecordProperty("descent_for_4mm_forward_mm", std::to_string((rest - moved) / mm));
}

// --- sphere fits (quern info) -------------------------------------------------------------------

TEST(HumanJaw, FunctionalSurfacesFitSpheresCentredAboveTheJaws) {
  // The fits quern info prints, through the nodes within 2 mm of the antagonist, on the shipped
  // human grinding scenario (the asset's jaw, 0.5 mm cartilage on each joint surface).
  generators::registerProjectGenerators();
  const io::BuiltModel built = io::buildModel(
      io::loadScenario(std::string(QUERN_SOURCE_DIR) + "/scenarios/human_grinding.yaml"));
  constexpr double kFunctionalBand_m = 2e-3;  // as quern info
  const Model& model = built.model;
  const SphereFit lower =
      fitFunctionalSphere(model, Jaw::kLower, {"T3?", "T4?"}, kFunctionalBand_m);
  const SphereFit upper =
      fitFunctionalSphere(model, Jaw::kUpper, {"T1?", "T2?"}, kFunctionalBand_m);
  const SphereFit articular =
      fitFunctionalSphere(model, Jaw::kLower, {"LJ", "RJ"}, kFunctionalBand_m);
  const SphereFit monson =
      fitFunctionalSphere(model, Jaw::kLower, {"T3?", "T4?", "LJ", "RJ"}, kFunctionalBand_m);
  double condyle_top = -1.0;
  for (const Part& p : built.parts.parts)
    if (p.region == "LJ" || p.region == "RJ")
      condyle_top = std::max(condyle_top, boundingBox(p.mesh_W).max.z());
  for (const auto& [name, fit] :
       {std::pair{"occlusal lower", lower}, std::pair{"occlusal upper", upper},
        std::pair{"articular", articular}, std::pair{"Monson", monson}}) {
    ASSERT_TRUE(fit.valid) << name;
    // Over the midline (mirror-symmetric node sets: round-off only) and above the jaws: higher
    // than the condyles' tops, the highest articular nodes.
    EXPECT_NEAR(fit.centre.x(), 0.0, 1.0 * kMicrometre) << name;
    EXPECT_GT(fit.centre.z(), condyle_top) << name;
    RecordProperty(std::string(name) + "_fit", "centre_mm (" + std::to_string(fit.centre.y() / mm) +
                                                   ", " + std::to_string(fit.centre.z() / mm) +
                                                   ") radius_mm " +
                                                   std::to_string(fit.radius_m / mm));
  }
  // Radii. Monson's sphere (teeth and condyles): about 4 inches; through the contact areas alone
  // (cusp tips and fossae, not the whole occlusal tables, which fit 100 mm: the test above) the
  // generated jaw's fits are flatter, 110-125 mm: the "about 100 mm" as 80-120 mm for the
  // lower jaw; the upper contact areas within 30 %, 80-130 mm.
  EXPECT_GE(monson.radius_m, 80.0 * mm);
  EXPECT_LE(monson.radius_m, 120.0 * mm);
  EXPECT_GE(lower.radius_m, 80.0 * mm);
  EXPECT_LE(lower.radius_m, 120.0 * mm);
  EXPECT_GE(upper.radius_m, 80.0 * mm);
  EXPECT_LE(upper.radius_m, 130.0 * mm);
  // The articular surfaces: F1's condyles fit 267 mm (quern info on
  // tests/validation/human_f1_clench.yaml): within a factor 1.5 of it, and larger than the
  // occlusal sphere, as the goat seed finds (its Fig. 7). Upright condyles (no frontal tilt) face
  // the same way and fit a near-plane below the jaw instead.
  EXPECT_GE(articular.radius_m, 267.0 / 1.5 * mm);
  EXPECT_LE(articular.radius_m, 267.0 * 1.5 * mm);
  EXPECT_GT(articular.radius_m, monson.radius_m);
}

// --- size -------------------------------------------------------------------------------------

struct Dimensions {
  double length, width, height;
};

// The seed's measurements (Fig. 11) on the generated jaw: width between the condyles' outer
// borders, length from their posterior border to the most anterior point of the mandible (the
// lower central incisors' labial faces; the body is not meshed), height from their tops to the
// bottom of the body (the menton, a recipe landmark since the body is not meshed).
Dimensions measure(const PartSet& jaw) {
  const Aabb lj = boundingBox(part(jaw, "lower_LJ").mesh_W);
  const Aabb rj = boundingBox(part(jaw, "lower_RJ").mesh_W);
  double front = std::numeric_limits<double>::infinity();
  for (const Part& p : jaw.parts)
    if (p.jaw == Jaw::kLower) front = std::min(front, boundingBox(p.mesh_W).min.y());
  return {std::max(lj.max.y(), rj.max.y()) - front, lj.max.x() - rj.min.x(),
          std::max(lj.max.z(), rj.max.z()) - landmark(jaw, "menton").z()};
}

TEST(HumanJaw, OverallDimensionsAreTheSeedsForTheOriginalAndTheFourSubjects) {
  for (const Subject& s : kTable5) {
    const Dimensions d = measure(subjectJaw(s.number));
    // The brief allows 1 mm; the extremes are mesh vertices on the analytic surfaces, so 0.05 mm
    // (a tenth of the edge) would already catch a misplaced scaling.
    EXPECT_NEAR(d.length, s.length_mm * mm, 0.05 * mm) << "subject " << s.number;
    EXPECT_NEAR(d.width, s.width_mm * mm, 0.05 * mm) << "subject " << s.number;
    EXPECT_NEAR(d.height, s.height_mm * mm, 0.05 * mm) << "subject " << s.number;
    // mandible_centre is the centre of those outer dimensions.
    const PartSet& jaw = subjectJaw(s.number);
    const Vec3 c = landmark(jaw, "mandible_centre");
    const Aabb lj = boundingBox(part(jaw, "lower_LJ").mesh_W);
    EXPECT_NEAR(c.z(), lj.max.z() - 0.5 * d.height, 1.0 * kMicrometre);
    EXPECT_NEAR(c.y(), lj.max.y() - 0.5 * d.length, 0.05 * mm);
  }
  // The asset is the seed's original model: no scaling at all (within 0.1 mm of 87 x 117 x 71).
  const HumanJawLayout l = humanJawLayout(assetRecipe());
  EXPECT_NEAR(l.template_length_m, 87.0 * mm, 0.1 * mm);
  EXPECT_NEAR(l.template_width_m, 117.0 * mm, 0.1 * mm);
  EXPECT_NEAR(l.template_height_m, 71.0 * mm, 0.1 * mm);
}

TEST(HumanJaw, ScalingIsAboutTheCondylesAndKeepsTheRestPoseGaps) {
  // The midpoint of the condyle-head centres stays; everything else scales about it.
  const PartSet& original = defaultJaw();
  const PartSet& s3 = subjectJaw(3);
  const HumanJawLayout l = humanJawLayout(subjectRecipe(3));
  const Vec3 f = 0.5 * (landmark(original, "LJ_head") + landmark(original, "RJ_head"));
  EXPECT_LT((0.5 * (landmark(s3, "LJ_head") + landmark(s3, "RJ_head")) - f).norm(), 1e-12);
  const HumanJawLayout l0 = humanJawLayout(assetRecipe());
  const Vec3 inc0 = landmark(original, "incisal_point"), inc3 = landmark(s3, "incisal_point");
  // Round-off only (1e-12 m): both are the template's point scaled about the same point.
  EXPECT_NEAR(inc3.y() - f.y(), l.factor.y() / l0.factor.y() * (inc0.y() - f.y()), 1e-12);
  EXPECT_NEAR(inc3.z() - f.z(), l.factor.z() / l0.factor.z() * (inc0.z() - f.z()), 1e-12);
  // Gaps set at rest are not scaled: the joint gap is checked on subject 3 above; the incisors'
  // clearance likewise (CentricOcclusion... for every subject).
}

TEST(HumanJaw, LandmarksLieNearTheF1Meshes) {
  // F1 (../shared/anatomy/README.md): lower incisal edges y = -48.3 mm (labial face), z = 44.8;
  // condyle tops z = 84.1; bite points (+-24.8, -20.4, 47.0); TMJ reference points
  // (+-51.78, 31.45, 79.64) mm.
  const PartSet& jaw = defaultJaw();
  const Vec3 inc = landmark(jaw, "incisal_point");
  EXPECT_LT((inc - Vec3(0.0, -48.3, 44.8) * mm).norm(), 0.1 * mm);
  EXPECT_NEAR(boundingBox(part(jaw, "lower_LJ").mesh_W).max.z(), 84.1 * mm, 0.05 * mm);
  // Generated from typical crown sizes, not F1's scan: the first molars' pair centre within
  // 3 mm of F1's bite point (F1's lower first molar centroid is itself 3.3 mm from it).
  EXPECT_LT((landmark(jaw, "bite_point_left") - Vec3(24.8, -20.4, 47.0) * mm).norm(), 3.0 * mm);
  // F1's condylar head is 17.4 mm wide against the recipe's 20 mm; with the seed's 117 mm width
  // the head centre lies 3 mm medial of F1's reference point: within 4 mm.
  EXPECT_LT((landmark(jaw, "LJ_head") - Vec3(51.78, 31.45, 79.64) * mm).norm(), 4.0 * mm);
  // The lower crowns' centroids within 2 mm of F1's lower crown centroids (plan view, left side;
  // measured on jaw_t.obj's components).
  const double f1[8][2] = {{2.6, -46.3},  {8.1, -45.2},  {13.4, -42.7}, {16.6, -37.5},
                           {19.1, -31.5}, {21.6, -22.9}, {24.4, -12.7}, {27.5, -3.0}};
  for (int n = 1; n <= 8; ++n) {
    const Vec3 c = landmark(jaw, tooth(3, n) + "_centre");
    EXPECT_LT(std::hypot(c.x() - f1[n - 1][0] * mm, c.y() - f1[n - 1][1] * mm), 2.0 * mm)
        << tooth(3, n);
  }
}

// --- resolution ---------------------------------------------------------------------------------

std::size_t functionalNodes(const PartSet& jaw) {
  std::size_t n = 0;
  for (const Part& p : jaw.parts) n += functionalSurface(p).vertexCount();
  return n;
}

TEST(HumanJaw, DefaultSizeIsComparableToF1AndScalesWithTheEdge) {
  const auto start = std::chrono::steady_clock::now();
  const PartSet jaw = generateHumanJaw(assetRecipe());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t nodes = 0, triangles = 0;
  for (const Part& p : jaw.parts)
    nodes += p.mesh_W.vertexCount(), triangles += p.mesh_W.triangleCount();
  // F1's jaw_t.obj and maxilla.obj have 27k + 18k triangles; the brief's band is 30-60k.
  EXPECT_GE(triangles, 30000u);
  EXPECT_LE(triangles, 60000u);
  RecordProperty("nodes_at_0_5_mm", std::to_string(nodes));
  RecordProperty("triangles_at_0_5_mm", std::to_string(triangles));
  RecordProperty("seconds_at_0_5_mm", std::to_string(seconds));
  // Surfaces ~ 1/edge^2: doubling the edge divides the functional nodes by about four (their
  // boundary rows, ~1/edge, make it a little less) ...
  const double ratio =
      static_cast<double>(functionalNodes(jaw)) / static_cast<double>(functionalNodes(coarseJaw()));
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 4.2);
  // ... and all nodes by somewhat less: wall columns have a fixed number of levels.
  std::size_t coarse = 0;
  for (const Part& p : coarseJaw().parts) coarse += p.mesh_W.vertexCount();
  const double all = static_cast<double>(nodes) / static_cast<double>(coarse);
  EXPECT_GT(all, 3.0);
  EXPECT_LT(all, 4.2);
}

// --- the recipe's limit, which the generator sets ------------------------------------------

// A recipe file in this test's own folder (removed when the test ends).
std::string writeTemp(const std::string& name, const std::string& text) {
  static quern::testing::TempDir dir;
  return dir.write(name + ".yaml", text);
}

TEST(HumanJawRecipe, EdgeStopsAtTheCoarsestGridThatBuildsTheJaw) {
  // The coarsest accepted edge still makes closed parts; a coarser one is refused naming the key.
  HumanJawRecipe r = assetRecipe();
  r.edge_m = 3.0 * mm;
  expectClosedParts(jawFor("coarsest", r), r.teeth_per_jaw);
  const std::string path = writeTemp("coarse", "joint_gap_mm: 1.0\nedge_mm: 3.5\n");
  const InputError e = expectInputError([&] { readHumanJawRecipe(path); });
  EXPECT_EQ(e.key(), "edge_mm");
  EXPECT_EQ(e.line(), 2);
}

}  // namespace
}  // namespace quern::generators
