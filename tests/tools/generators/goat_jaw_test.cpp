// The parametric goat jaw: closed parts, mirror symmetry, the seed's anatomy (anisognathism,
// buccal drop, the two spheres), the rest pose (touching arches, joint gap), mesh size, and the
// coarsest edge the recipe accepts (the recipe file itself: goat_jaw_recipe_test.cpp).
#include "tools/generators/goat_jaw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/core/error.h"
#include "engine/core/tolerances.h"
#include "engine/core/units.h"
#include "engine/geometry/mesh_topology.h"
#include "engine/geometry/sphere_fit.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"
#include "tools/generators/goat_jaw_layout.h"
#include "tools/generators/goat_jaw_recipe.h"

namespace quern::generators {
namespace {

using quern::testing::expectInputError;
using units::kMicrometre;
using units::kMillimetre;

const std::string kAsset = std::string(QUERN_SOURCE_DIR) + "/assets/goat/goat_jaw.yaml";

GoatJawRecipe assetRecipe(double edge_m = 0.0) {
  GoatJawRecipe r = readGoatJawRecipe(kAsset);
  if (edge_m > 0.0) r.edge_m = edge_m;
  return r;
}

// Jaws are cached per edge: generating is cheap but several tests share the default.
const GeneratedJaw& jawAt(double edge_m) {
  static std::map<double, GeneratedJaw> cache;
  auto it = cache.find(edge_m);
  if (it == cache.end()) it = cache.emplace(edge_m, generateGoatJaw(assetRecipe(edge_m))).first;
  return it->second;
}

const GeneratedJaw& defaultJaw() {
  static const double edge = assetRecipe().edge_m;
  return jawAt(edge);
}

const GeneratedPart& part(const GeneratedJaw& jaw, const std::string& name) {
  for (const GeneratedPart& p : jaw.parts)
    if (p.name == name) return p;
  throw std::runtime_error("no part " + name);
}

Vec3 landmark(const GeneratedJaw& jaw, const std::string& name) {
  for (const GeneratedLandmark& l : jaw.landmarks)
    if (l.name == name) return l.p_W;
  throw std::runtime_error("no landmark " + name);
}

// The functional surface: triangles facing the antagonist (+y on the lower jaw, -y on the upper).
// Side walls are exactly vertical (n_y = 0) and the back faces face away, so a small threshold
// separates them cleanly.
std::vector<std::size_t> functionalTriangles(const GeneratedPart& p) {
  const double s = p.jaw == Jaw::kLower ? 1.0 : -1.0;
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < p.mesh_W.triangleCount(); ++t)
    if (s * triangleNormal(p.mesh_W, t).y() > 0.01) out.push_back(t);
  return out;
}

std::vector<Vec3> functionalNodes(const GeneratedPart& p) {
  std::vector<char> used(p.mesh_W.vertexCount(), 0);
  for (std::size_t t : functionalTriangles(p))
    for (int k = 0; k < 3; ++k) used[p.mesh_W.triangles[t][k]] = 1;
  std::vector<Vec3> out;
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) out.push_back(p.mesh_W.vertices[v]);
  return out;
}

std::vector<Vec3> functionalNodes(const GeneratedJaw& jaw, const std::vector<std::string>& names) {
  std::vector<Vec3> out;
  for (const std::string& n : names) {
    const std::vector<Vec3> p = functionalNodes(part(jaw, n));
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

// The functional surface of a part as a height field y(x, z): piecewise-linear interpolation of
// its triangles, located through a bucket grid over their (x, z) bounding boxes.
class HeightField {
 public:
  explicit HeightField(const GeneratedPart& p) : mesh_(p.mesh_W), tris_(functionalTriangles(p)) {
    for (std::size_t t : tris_)
      for (int k = 0; k < 3; ++k) box_.grow(mesh_.corner(t, k));
    cell_ = 2.0 * kMillimetre;
    nx_ = static_cast<int>(box_.extent().x() / cell_) + 1;
    nz_ = static_cast<int>(box_.extent().z() / cell_) + 1;
    buckets_.resize(static_cast<std::size_t>(nx_) * nz_);
    for (std::size_t t : tris_) {
      Aabb b;
      for (int k = 0; k < 3; ++k) b.grow(mesh_.corner(t, k));
      for (int i = cellX(b.min.x()); i <= cellX(b.max.x()); ++i)
        for (int j = cellZ(b.min.z()); j <= cellZ(b.max.z()); ++j)
          buckets_[i * nz_ + j].push_back(t);
    }
  }

  // Height of the surface above (x, z), if (x, z) lies inside its projection.
  std::optional<double> at(double x, double z) const {
    if (x < box_.min.x() || x > box_.max.x() || z < box_.min.z() || z > box_.max.z())
      return std::nullopt;
    for (std::size_t t : buckets_[cellX(x) * nz_ + cellZ(z)]) {
      const Vec3& a = mesh_.corner(t, 0);
      const Vec3& b = mesh_.corner(t, 1);
      const Vec3& c = mesh_.corner(t, 2);
      const double det = (b.x() - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (b.z() - a.z());
      const double u = ((x - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (z - a.z())) / det;
      const double v = ((b.x() - a.x()) * (z - a.z()) - (x - a.x()) * (b.z() - a.z())) / det;
      // Query nodes coincide with target nodes and edges: accept round-off (barycentric units).
      const double eps = 1e-9;
      if (u >= -eps && v >= -eps && u + v <= 1.0 + eps)
        return a.y() + u * (b.y() - a.y()) + v * (c.y() - a.y());
    }
    return std::nullopt;
  }

  // Triangles whose (x, z) boxes lie within one bucket (2 mm) of (x, z).
  std::vector<std::size_t> near(double x, double z) const {
    std::vector<std::size_t> out;
    for (int i = std::max(cellX(x) - 1, 0); i <= std::min(cellX(x) + 1, nx_ - 1); ++i)
      for (int j = std::max(cellZ(z) - 1, 0); j <= std::min(cellZ(z) + 1, nz_ - 1); ++j)
        out.insert(out.end(), buckets_[i * nz_ + j].begin(), buckets_[i * nz_ + j].end());
    return out;
  }

 private:
  int cellX(double x) const {
    return std::clamp(static_cast<int>((x - box_.min.x()) / cell_), 0, nx_ - 1);
  }
  int cellZ(double z) const {
    return std::clamp(static_cast<int>((z - box_.min.z()) / cell_), 0, nz_ - 1);
  }
  const TriMesh& mesh_;
  std::vector<std::size_t> tris_;
  Aabb box_;
  double cell_;
  int nx_, nz_;
  std::vector<std::vector<std::size_t>> buckets_;
};

// Smallest vertical gap between a lower and an upper functional surface over their overlap,
// sampled at the nodes of both (the extremes of the gap between piecewise-linear surfaces).
double minimumGap(const GeneratedPart& lower, const GeneratedPart& upper, int* samples) {
  const HeightField lower_f(lower), upper_f(upper);
  double gap = std::numeric_limits<double>::infinity();
  *samples = 0;
  for (const Vec3& p : functionalNodes(lower))
    if (auto y = upper_f.at(p.x(), p.z())) gap = std::min(gap, *y - p.y()), ++*samples;
  for (const Vec3& p : functionalNodes(upper))
    if (auto y = lower_f.at(p.x(), p.z())) gap = std::min(gap, p.y() - *y), ++*samples;
  return gap;
}

// Distance from p along direction d (unit) to the triangle (a, b, c), if the ray hits it.
std::optional<double> rayHit(const Vec3& p, const Vec3& d, const Vec3& a, const Vec3& b,
                             const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 q = d.cross(e2);
  const double det = e1.dot(q);
  if (std::abs(det) <= tol::kDegenerateArea_m2) return std::nullopt;  // parallel or degenerate
  const Vec3 s = p - a;
  const double u = s.dot(q) / det;
  const Vec3 r = s.cross(e1);
  const double v = d.dot(r) / det;
  const double eps = 1e-9;  // barycentric round-off: rays through nodes and edges count
  if (u < -eps || v < -eps || u + v > 1.0 + eps) return std::nullopt;
  return e2.dot(r) / det;
}

const char* const kAllParts[] = {"lower_LDA", "lower_RDA", "lower_LJ", "lower_RJ",
                                 "upper_LDA", "upper_RDA", "upper_LJ", "upper_RJ"};

void expectClosedParts(const GeneratedJaw& jaw) {
  ASSERT_EQ(jaw.parts.size(), 8u);
  for (const char* name : kAllParts) {
    const GeneratedPart& p = part(jaw, name);
    const MeshDiagnosis d = diagnose(p.mesh_W);
    EXPECT_TRUE(d.closedSolid()) << name << ": " << d.problems();
    EXPECT_EQ(d.degenerate_triangles, 0u) << name;
    int components = 0;
    triangleComponents(p.mesh_W, &components);
    EXPECT_EQ(components, 1) << name << " must be one solid";
    // Genus 0 (a deformed block): Euler's formula for a closed triangle mesh.
    EXPECT_EQ(p.mesh_W.triangleCount() + 4, 2 * p.mesh_W.vertexCount()) << name;
    EXPECT_EQ(p.region, std::string(name).substr(6)) << name;
    EXPECT_EQ(p.jaw, std::string(name).rfind("lower", 0) == 0 ? Jaw::kLower : Jaw::kUpper) << name;
  }
}

TEST(GoatJaw, PartsAreClosedOutwardManifoldSolidsAtCoarseEdge) {
  expectClosedParts(jawAt(1.0 * kMillimetre));
}

TEST(GoatJaw, PartsAreClosedOutwardManifoldSolidsAtDefaultEdge) {
  expectClosedParts(defaultJaw());
}

TEST(GoatJaw, LeftIsTheExactMirrorOfRight) {
  const GeneratedJaw& jaw = defaultJaw();
  for (const std::string jaw_name : {"lower_", "upper_"}) {
    for (const auto& [l, r] : {std::pair{"LDA", "RDA"}, std::pair{"LJ", "RJ"}}) {
      const TriMesh& left = part(jaw, jaw_name + l).mesh_W;
      const TriMesh& right = part(jaw, jaw_name + r).mesh_W;
      ASSERT_EQ(left.vertexCount(), right.vertexCount());
      ASSERT_EQ(left.triangleCount(), right.triangleCount());
      std::size_t mismatches = 0;
      // Exact: mirroring negates z, which is exact in floating point.
      for (std::size_t v = 0; v < left.vertexCount(); ++v)
        if (left.vertices[v] !=
            Vec3(right.vertices[v].x(), right.vertices[v].y(), -right.vertices[v].z()))
          ++mismatches;
      for (std::size_t t = 0; t < left.triangleCount(); ++t)
        if (left.triangles[t] !=
            Tri(right.triangles[t][0], right.triangles[t][2], right.triangles[t][1]))
          ++mismatches;
      EXPECT_EQ(mismatches, 0u) << jaw_name << l;
    }
  }
  const Vec3 lj = landmark(jaw, "LJ_head");
  const Vec3 rj = landmark(jaw, "RJ_head");
  EXPECT_EQ(lj, Vec3(rj.x(), rj.y(), -rj.z()));
  EXPECT_EQ(landmark(jaw, "occlusal_sphere_centre").z(), 0.0);
  EXPECT_EQ(landmark(jaw, "joint_sphere_centre").z(), 0.0);
}

TEST(GoatJaw, FrameAndLandmarks) {
  const GeneratedJaw& jaw = defaultJaw();
  const GoatJawRecipe r = assetRecipe();
  const Vec3 lj = landmark(jaw, "LJ_head");
  const Vec3 rj = landmark(jaw, "RJ_head");
  // Origin midway between the joint heads, which are bicondylar_width apart along z.
  const double tol = tol::kCoincident_m;  // round-off of the sphere formula
  EXPECT_NEAR((0.5 * (lj + rj)).norm(), 0.0, tol);
  EXPECT_NEAR(rj.z() - lj.z(), r.bicondylar_width_m, tol);
  EXPECT_GT(rj.z(), 0.0) << "+z is the animal's right";
  // The lower centre lies inside the lower parts' box: between the joints and the arches.
  const Vec3 nc = landmark(jaw, "lower_centre");
  EXPECT_NEAR(nc.z(), 0.0, tol);
  EXPECT_GT(nc.x(), 0.0);
  EXPECT_LT(nc.x(), r.row_distal_x_m + 76.0 * kMillimetre);
  // Tooth rows start 40-55 mm anterior of the joints; occlusal plane 35-45 mm below them.
  const Aabb rda = boundingBox(part(jaw, "lower_RDA").mesh_W);
  EXPECT_GE(rda.min.x(), 40.0 * kMillimetre);
  EXPECT_LE(rda.min.x(), 55.0 * kMillimetre);
  const Vec3 m1 = landmark(jaw, "RDA_M1_centre");
  EXPECT_LT(m1.y(), -35.0 * kMillimetre);
  EXPECT_GT(m1.y(), -45.0 * kMillimetre);
}

TEST(GoatJaw, Anisognathism) {
  const GeneratedJaw& jaw = defaultJaw();
  const std::vector<Vec3> lower = functionalNodes(part(jaw, "lower_RDA"));
  const std::vector<Vec3> upper = functionalNodes(part(jaw, "upper_RDA"));
  // Row centre line and crown width in the column of nodes nearest x.
  auto column = [](const std::vector<Vec3>& nodes, double x, double* centre, double* width) {
    double best = std::numeric_limits<double>::infinity();
    for (const Vec3& p : nodes) best = std::min(best, std::abs(p.x() - x));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& p : nodes)
      if (std::abs(std::abs(p.x() - x) - best) < tol::kCoincident_m)
        lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
    *centre = 0.5 * (lo + hi);
    *width = hi - lo;
  };
  for (double x_mm : {55.0, 83.0, 110.0}) {
    double lc, lw, uc, uw;
    column(lower, x_mm * kMillimetre, &lc, &lw);
    column(upper, x_mm * kMillimetre, &uc, &uw);
    // Anatomy: rows ~6 mm apart, upper crowns ~1.5x wider; the margins are generous on purpose.
    EXPECT_GT(uc - lc, 3.0 * kMillimetre) << "upper rows farther apart at x = " << x_mm;
    EXPECT_GT(uw, 1.25 * lw) << "upper teeth wider at x = " << x_mm;
    // Partial overlap: the upper lingual edge lies near the lower crown's middle, so only the
    // lower buccal half meets the upper teeth; the upper crown reaches farther buccally.
    const double upper_lingual = uc - 0.5 * uw;
    EXPECT_NEAR(upper_lingual, lc, 0.25 * lw) << x_mm;
    EXPECT_GT(uc + 0.5 * uw, lc + 0.5 * lw + 3.0 * kMillimetre) << x_mm;
  }
}

TEST(GoatJaw, UpperBuccalTuberclesLieThreeToFiveAndAHalfMillimetresBelowLingual) {
  const GeneratedJaw& jaw = defaultJaw();
  const CheekRow row = goatCheekRow(assetRecipe(), Jaw::kUpper);
  for (const char* side : {"upper_RDA", "upper_LDA"}) {
    const std::vector<Vec3> nodes = functionalNodes(part(jaw, side));
    for (const CheekTooth& t : row.teeth) {
      if (t.name[0] != 'M') continue;
      const double x = 0.5 * (t.distal_x_m + t.mesial_x_m);
      double best = std::numeric_limits<double>::infinity();
      for (const Vec3& p : nodes) best = std::min(best, std::abs(p.x() - x));
      // Lingual edge = nearest the midline, buccal edge = farthest, in that column of nodes.
      Vec3 lingual = Vec3::Constant(std::numeric_limits<double>::infinity()), buccal = Vec3::Zero();
      for (const Vec3& p : nodes) {
        if (std::abs(std::abs(p.x() - x) - best) > tol::kCoincident_m) continue;
        if (std::abs(p.z()) < std::abs(lingual.z())) lingual = p;
        if (std::abs(p.z()) > std::abs(buccal.z())) buccal = p;
      }
      const double drop = lingual.y() - buccal.y();
      // Seed: "the cheek tubers of upper molars are up to 5 mm lower than the lingual tubers".
      EXPECT_GE(drop, 3.0 * kMillimetre) << side << " " << t.name;
      EXPECT_LE(drop, 5.0 * kMillimetre) << side << " " << t.name;
      RecordProperty(std::string(side) + "_" + t.name + "_buccal_drop_mm",
                     std::to_string(drop / kMillimetre));
    }
  }
}

TEST(GoatJaw, OcclusalSphereBelowJointSphereAboveAndDistal) {
  const GeneratedJaw& jaw = defaultJaw();
  const std::vector<Vec3> occlusal = functionalNodes(jaw, {"lower_LDA", "lower_RDA"});
  const std::vector<Vec3> articular = functionalNodes(jaw, {"lower_LJ", "lower_RJ"});
  const SphereFit o = fitSphere(occlusal);
  const SphereFit j = fitSphere(articular);
  ASSERT_TRUE(o.valid);
  ASSERT_TRUE(j.valid);

  Aabb lower_arches = boundingBox(part(jaw, "lower_LDA").mesh_W);
  lower_arches.grow(boundingBox(part(jaw, "lower_RDA").mesh_W));
  double occlusal_top = -std::numeric_limits<double>::infinity();
  double mean_x = 0.0;
  for (const Vec3& p : occlusal) occlusal_top = std::max(occlusal_top, p.y()), mean_x += p.x();
  mean_x /= static_cast<double>(occlusal.size());

  // Seed, Discussion: occlusal sphere centred below the body of the lower jaw ...
  EXPECT_LT(o.centre.y(), lower_arches.min.y());
  EXPECT_GE(o.radius_m, 50.0 * kMillimetre);
  EXPECT_LE(o.radius_m, 100.0 * kMillimetre);
  EXPECT_NEAR(o.centre.z(), 0.0, 1.0 * kMillimetre) << "midsagittal";
  // ... joints on a significantly larger sphere centred above the arches, displaced distally.
  EXPECT_GT(j.radius_m, 1.3 * o.radius_m);
  EXPECT_GT(j.centre.y(), occlusal_top);
  EXPECT_LT(j.centre.x(), mean_x);
  // The articular patches lie on the sphere itself (no relief): residual at round-off level.
  EXPECT_LT(j.rms_residual_m, 1.0 * kMicrometre);
  // The relief (ridges, grooves) stays within ~1 mm of the occlusal sphere.
  EXPECT_LT(o.rms_residual_m, 1.0 * kMillimetre);
  // The generator's own sphere centre agrees with the fit to within the relief's bias.
  EXPECT_LT((o.centre - landmark(jaw, "occlusal_sphere_centre")).norm(), 10.0 * kMillimetre);
  EXPECT_LT((j.centre - landmark(jaw, "joint_sphere_centre")).norm(), 1.0 * kMicrometre);

  // On the right the lower occlusal surface faces up and right, the upper one down and left.
  auto meanNormal = [](const GeneratedPart& p) {
    Vec3 n = Vec3::Zero();
    for (std::size_t t : functionalTriangles(p))
      n += triangleArea(p.mesh_W, t) * triangleNormal(p.mesh_W, t);
    return Vec3(n.normalized());
  };
  const Vec3 nl = meanNormal(part(jaw, "lower_RDA"));
  const Vec3 nu = meanNormal(part(jaw, "upper_RDA"));
  EXPECT_GT(nl.y(), 0.0);
  EXPECT_GT(nl.z(), 0.0);
  EXPECT_LT(nu.y(), 0.0);
  EXPECT_LT(nu.z(), 0.0);
  RecordProperty("occlusal_fit", "centre_mm (" + std::to_string(o.centre.x() / kMillimetre) + ", " +
                                     std::to_string(o.centre.y() / kMillimetre) + ", " +
                                     std::to_string(o.centre.z() / kMillimetre) + ") radius_mm " +
                                     std::to_string(o.radius_m / kMillimetre));
  RecordProperty("joint_fit", "centre_mm (" + std::to_string(j.centre.x() / kMillimetre) + ", " +
                                  std::to_string(j.centre.y() / kMillimetre) + ", " +
                                  std::to_string(j.centre.z() / kMillimetre) + ") radius_mm " +
                                  std::to_string(j.radius_m / kMillimetre));
}

// The grid spacing of a part's functional surface: its shortest edge along x or z.
double cellEdge(const GeneratedPart& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < p.mesh_W.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = p.mesh_W.corner(t, (k + 1) % 3) - p.mesh_W.corner(t, k);
      const double horizontal = std::hypot(e.x(), e.z());
      if (horizontal > 0) best = std::min(best, horizontal);
    }
  return best;
}

void expectRestPose(const GeneratedJaw& jaw, double joint_gap_m) {
  for (const char* side : {"LDA", "RDA"}) {
    int samples = 0;
    const double gap = minimumGap(part(jaw, std::string("lower_") + side),
                                  part(jaw, std::string("upper_") + side), &samples);
    EXPECT_GT(samples, 100) << side << ": the arches must overlap";
    // Touching, no interpenetration: 1 um is 1/10 of the smallest penetration of interest.
    EXPECT_GE(gap, -1.0 * kMicrometre) << side;
    EXPECT_LE(gap, 1.0 * kMicrometre) << side;
  }
  for (const char* side : {"LJ", "RJ"}) {
    const GeneratedPart& lower = part(jaw, std::string("lower_") + side);
    const GeneratedPart& upper = part(jaw, std::string("upper_") + side);
    const std::vector<Vec3> nodes = functionalNodes(lower);
    const SphereFit s = fitSphere(nodes);
    const HeightField glenoid(upper);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::size_t hits = 0;
    for (const Vec3& p : nodes) {
      // Along the sphere normal toward the glenoid: under 0.5 mm sideways over the gap.
      const Vec3 d = (s.centre - p).normalized();
      for (std::size_t t : glenoid.near(p.x(), p.z())) {
        const auto g = rayHit(p, d, upper.mesh_W.corner(t, 0), upper.mesh_W.corner(t, 1),
                              upper.mesh_W.corner(t, 2));
        if (!g) continue;
        lo = std::min(lo, *g), hi = std::max(hi, *g), ++hits;
        break;
      }
    }
    EXPECT_GE(hits, nodes.size()) << side << ": the glenoid must cover the condyle";
    // Concentric spheres: exact at nodes; between them the glenoid's facets sag by the chord
    // sag of a grid cell's diagonal, (sqrt(2) edge)^2 / 8R, 0.4 um at 0.5 mm and 1.1 um at
    // 0.8 mm (R 149 mm), plus 1 um for the rest-pose placement.
    const double edge = lower.mesh_W.vertices.size() > 1 ? cellEdge(lower) : 0.0;
    const double sag = 2.0 * edge * edge / (8.0 * s.radius_m);
    EXPECT_NEAR(lo, joint_gap_m, 1.0 * kMicrometre + sag) << side;
    EXPECT_NEAR(hi, joint_gap_m, 1.0 * kMicrometre + sag) << side;
  }
}

TEST(GoatJaw, PartsAreClosedAndAtRestAtAnOddEdge) {
  // An edge that divides none of the recipe's lengths: footprints snap to the grid.
  expectClosedParts(jawAt(0.37 * kMillimetre));
  expectRestPose(jawAt(0.37 * kMillimetre), assetRecipe().joint_gap_m);
}

TEST(GoatJaw, RestPoseArchesTouchAndJointsAreJointGapApart) {
  expectRestPose(defaultJaw(), assetRecipe().joint_gap_m);
}

TEST(GoatJaw, RestPoseFollowsTheRecipe) {
  // Another gap, another edge, no row divergence: the rest pose is computed, not assumed.
  GoatJawRecipe r = assetRecipe(0.8 * kMillimetre);
  r.joint_gap_m = 1.0 * kMillimetre;
  r.row_divergence_rad = 0.0;
  expectRestPose(generateGoatJaw(r), r.joint_gap_m);
}

TEST(GoatJaw, SixCheekTeethPerSide) {
  const GeneratedJaw& jaw = defaultJaw();
  const GoatJawRecipe r = assetRecipe();
  const Vec3 c = landmark(jaw, "occlusal_sphere_centre");
  for (const char* name : {"lower_LDA", "lower_RDA", "upper_LDA", "upper_RDA"}) {
    const GeneratedPart& p = part(jaw, name);
    const double toward = p.jaw == Jaw::kLower ? 1.0 : -1.0;
    // Relief toward the antagonist, about the occlusal sphere, per column of nodes (x).
    std::map<long, std::vector<double>> columns;
    for (const Vec3& q : functionalNodes(p))
      columns[std::lround(q.x() / r.edge_m)].push_back(
          toward * ((q - c).norm() - r.occlusal_sphere_radius_m));
    std::vector<double> medians;
    for (auto& [k, col] : columns) {
      std::nth_element(col.begin(), col.begin() + col.size() / 2, col.end());
      medians.push_back(col[col.size() / 2]);
    }
    std::vector<double> all = medians;
    std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
    const double baseline = all[all.size() / 2];
    // A groove: a run of columns sunk more than half the groove depth below the baseline;
    // runs touching the row ends are the rounded crown margins, not grooves.
    const double threshold = baseline - 0.5 * r.interdental_groove_depth_m;
    int grooves = 0;
    bool in_run = false;
    bool run_touches_end = false;
    for (std::size_t k = 0; k < medians.size(); ++k) {
      const bool low = medians[k] < threshold;
      if (low && !in_run) in_run = true, run_touches_end = k == 0;
      if (!low && in_run) {
        in_run = false;
        if (!run_touches_end) ++grooves;
      }
    }
    EXPECT_EQ(grooves + 1, 6) << name << ": six teeth (P2-M3), five interdental grooves";
  }
  for (Jaw j : {Jaw::kLower, Jaw::kUpper}) {
    const CheekRow row = goatCheekRow(r, j);
    ASSERT_EQ(row.teeth.size(), 6u);
    const double length = row.mesial_x_m - row.distal_x_m;
    EXPECT_GE(length, 70.0 * kMillimetre);  // adult goat P2-M3 row: 70-78 mm
    EXPECT_LE(length, 78.0 * kMillimetre);
    for (const CheekTooth& t : row.teeth) {
      const int lobes = t.name[0] == 'P' ? 1 : (t.name == "M3" && j == Jaw::kLower ? 3 : 2);
      EXPECT_EQ(t.lobes(), lobes) << t.name;
    }
  }
}

TEST(GoatJaw, CrescentsOpenLinguallyBelowAndBuccallyAbove) {
  // Selenodont molars: lower crescents convex buccally, upper ones convex lingually. Across the
  // middle of a lobe the enamel ridge (highest relief toward the antagonist) lies on the convex
  // side; near the lobe's ends (the crescent's horns) it comes back toward the crown's middle.
  const GeneratedJaw& jaw = defaultJaw();
  const GoatJawRecipe r = assetRecipe();
  const Vec3 c = landmark(jaw, "occlusal_sphere_centre");
  for (Jaw j : {Jaw::kLower, Jaw::kUpper}) {
    const bool lower = j == Jaw::kLower;
    const GeneratedPart& p = part(jaw, lower ? "lower_RDA" : "upper_RDA");
    const std::vector<Vec3> nodes = functionalNodes(p);
    const CheekRow row = goatCheekRow(r, j);
    // Offset across the row (toward buccal) of the ridge crest in the column of nodes nearest x.
    auto crest = [&](double x) {
      double best = std::numeric_limits<double>::infinity();
      for (const Vec3& q : nodes) best = std::min(best, std::abs(q.x() - x));
      double top = -std::numeric_limits<double>::infinity(), v = 0.0;
      for (const Vec3& q : nodes) {
        if (std::abs(std::abs(q.x() - x) - best) > tol::kCoincident_m) continue;
        const double relief = (lower ? 1.0 : -1.0) * ((q - c).norm() - r.occlusal_sphere_radius_m);
        if (relief > top) top = relief, v = q.z() - goatRowOffsetZ(r, q.x()) - row.centre_v_m;
      }
      return v;
    };
    for (const CheekTooth& t : row.teeth) {
      if (t.name != "M1" && t.name != "M2") continue;
      for (int k = 0; k < t.lobes(); ++k) {
        const double lo = t.lobe_bounds_x_m[k], hi = t.lobe_bounds_x_m[k + 1];
        const double apex = crest(0.5 * (lo + hi));
        const double horn = crest(lo + 0.2 * (hi - lo));
        const double convex = lower ? 1.0 : -1.0;
        EXPECT_GT(convex * apex, 0.25 * row.width_m)
            << t.name << " lobe " << k << (lower ? " lower" : " upper");
        EXPECT_LT(convex * horn, convex * apex - 0.5 * kMillimetre) << t.name << " lobe " << k;
      }
    }
  }
}

TEST(GoatJaw, SeedModelSizeAtFineEdge) {
  const auto start = std::chrono::steady_clock::now();
  const GeneratedJaw jaw = generateGoatJaw(assetRecipe(0.2 * kMillimetre));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t nodes = 0, triangles = 0;
  for (const GeneratedPart& p : jaw.parts)
    nodes += p.mesh_W.vertexCount(), triangles += p.mesh_W.triangleCount();
  // Seed: "~280000 nodes and ~550000 rigid shell elements"; the brief allows +-20 %.
  EXPECT_NEAR(static_cast<double>(nodes), 280000.0, 0.2 * 280000.0);
  EXPECT_NEAR(static_cast<double>(triangles), 550000.0, 0.2 * 550000.0);
  RecordProperty("nodes_at_0_2_mm", std::to_string(nodes));
  RecordProperty("triangles_at_0_2_mm", std::to_string(triangles));
  RecordProperty("seconds_at_0_2_mm", std::to_string(seconds));
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(seconds, 5.0) << "generation at 0.2 mm must be interactive";
#endif

  // Node count ~ 1/edge^2: doubling the edge divides it by about four (the walls' top rows,
  // ~1/edge, make it a little less).
  std::size_t coarse = 0;
  for (const GeneratedPart& p : jawAt(0.4 * kMillimetre).parts) coarse += p.mesh_W.vertexCount();
  const double ratio = static_cast<double>(nodes) / static_cast<double>(coarse);
  EXPECT_GT(ratio, 3.4);
  EXPECT_LT(ratio, 4.2);
}

// --- the recipe's limit, which the generator sets ------------------------------------------

// A recipe file in this test's own folder (removed when the test ends).
std::string writeTemp(const std::string& name, const std::string& text) {
  static quern::testing::TempDir dir;
  return dir.write(name + ".yaml", text);
}

TEST(GoatJawRecipe, EdgeStopsAtTheCoarsestGridThatBuildsTheJaw) {
  // The coarsest accepted edge still makes closed parts.
  expectClosedParts(jawAt(1.5 * kMillimetre));
  // 2 mm would leave the rows' 4 mm overlap under two cells: refused by the range, so the error
  // names the key and its line rather than a geometry check's.
  const std::string path = writeTemp("coarse", "joint_gap_mm: 1.4\nedge_mm: 2\n");
  const InputError e = expectInputError([&] { readGoatJawRecipe(path); });
  EXPECT_EQ(e.key(), "edge_mm");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.file(), path);
}

}  // namespace
}  // namespace quern::generators
