#include "tools/generators/goat_jaw.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/generators/goat_jaw_layout.h"
#include "tools/generators/goat_jaw_recipe.h"
#include "tools/generators/heightfield_solid.h"

namespace quern::generators {

namespace {

constexpr double kFwhmPerSigma = 2.3548200450309493;  // 2 sqrt(2 ln 2)

// One selenodont crescent: the half of the ellipse ((x - xc)/a)^2 + ((v - vc)/b)^2 = 1 on the
// side `convex` (+1: toward larger v) of its centre line, carrying a Gaussian enamel ridge.
struct Crescent {
  double xc, vc, a, b, convex;
};

// Relief of one cheek-tooth row about the occlusal sphere, in row coordinates (x, v), metres;
// positive toward the opposing jaw. Smooth (C1 or better) everywhere, so contact converges under
// mesh refinement:
//   relief = sum_crescents h W(q) exp(-d^2 / 2 sigma^2) - sum_grooves D exp(-(x - x_k)^2 / 2 s^2)
//            - margin(distance to the crown edge),
// d = F / |grad F| (first-order distance to the ellipse F = 0), W(q) = (1 + tanh(q / sigma)) / 2
// fading the crescent's horns at its centre line (q = distance toward the convex side).
class RowRelief {
 public:
  RowRelief(const GoatJawRecipe& r, const CheekRow& row, Jaw jaw, double x_lo, double x_hi,
            double v_lo, double v_hi)
      : ridge_h_(r.enamel_ridge_height_m),
        ridge_sigma_(r.enamel_ridge_width_m / kFwhmPerSigma),
        groove_d_(r.interdental_groove_depth_m),
        groove_sigma_(r.interdental_groove_width_m / kFwhmPerSigma),
        margin_w_(r.crown_margin_width_m),
        margin_drop_(r.crown_margin_drop_m),
        x_lo_(x_lo),
        x_hi_(x_hi),
        v_lo_(v_lo),
        v_hi_(v_hi) {
    // Lower crescents open lingually (convex buccally); upper ones open buccally.
    const double convex = jaw == Jaw::kLower ? 1.0 : -1.0;
    const double b = 0.5 * row.width_m - r.crescent_inset_m;
    for (const CheekTooth& t : row.teeth) {
      for (int k = 0; k < t.lobes(); ++k) {
        const double lo = t.lobe_bounds_x_m[k];
        const double hi = t.lobe_bounds_x_m[k + 1];
        crescents_.push_back(
            {0.5 * (lo + hi), row.centre_v_m, 0.5 * (hi - lo) - r.crescent_inset_m, b, convex});
      }
    }
    for (std::size_t k = 0; k + 1 < row.teeth.size(); ++k)
      grooves_x_.push_back(row.teeth[k].distal_x_m);
  }

  double operator()(double x, double v) const {
    double h = 0.0;
    const double cutoff = 8.0 * ridge_sigma_;
    for (const Crescent& c : crescents_) {
      const double dx = x - c.xc;
      const double dv = v - c.vc;
      if (std::abs(dx) > c.a + cutoff || std::abs(dv) > c.b + cutoff) continue;
      const double f = dx * dx / (c.a * c.a) + dv * dv / (c.b * c.b) - 1.0;
      const double g = 2.0 * std::sqrt(dx * dx / std::pow(c.a, 4) + dv * dv / std::pow(c.b, 4));
      if (!(g > 0.0)) continue;  // the ellipse centre: d -> infinity, no ridge
      const double d = f / g;
      if (std::abs(d) > cutoff) continue;
      const double window = 0.5 * (1.0 + std::tanh(c.convex * dv / ridge_sigma_));
      h += ridge_h_ * window * std::exp(-0.5 * d * d / (ridge_sigma_ * ridge_sigma_));
    }
    for (double xg : grooves_x_) {
      const double s = (x - xg) / groove_sigma_;
      h -= groove_d_ * std::exp(-0.5 * s * s);
    }
    h -= margin(std::min(x - x_lo_, x_hi_ - x)) + margin(std::min(v - v_lo_, v_hi_ - v));
    return h;
  }

 private:
  // Rounded crown edge: drop (1 - e/w)^2 within w of the edge (C1 where it meets the surface).
  double margin(double e) const {
    if (e >= margin_w_) return 0.0;
    const double u = 1.0 - std::max(e, 0.0) / margin_w_;
    return margin_drop_ * u * u;
  }

  double ridge_h_, ridge_sigma_, groove_d_, groove_sigma_, margin_w_, margin_drop_;
  double x_lo_, x_hi_, v_lo_, v_hi_;
  std::vector<Crescent> crescents_;
  std::vector<double> grooves_x_;
};

// Spherical cap: the part of the sphere (centre c, radius r) below (sign -1) or above (+1) c.
double capY(const Vec3& c, double r, double sign, double x, double z) {
  const double dx = x - c.x();
  const double dz = z - c.z();
  return c.y() + sign * std::sqrt(r * r - dx * dx - dz * dz);
}

// The lattice of a cheek-tooth row: node (i, j) at x = row_distal_x + i h, v = j h. The upper and
// lower arches share it, so their nodes coincide where they overlap and the piecewise-linear
// surfaces there are compared exactly at the nodes.
struct RowLattice {
  int i1 = 0;          // x cells: i in [0, i1]
  int j0 = 0, j1 = 0;  // v nodes: j in [j0, j1]
};

RowLattice rowLattice(const CheekRow& row, double h) {
  RowLattice l;
  l.i1 = std::max(1, static_cast<int>(std::lround((row.mesial_x_m - row.distal_x_m) / h)));
  l.j0 = static_cast<int>(std::lround(row.lingualV() / h));
  l.j1 = std::max(l.j0 + 1, static_cast<int>(std::lround(row.buccalV() / h)));
  return l;
}

GeneratedPart mirrored(const GeneratedPart& right, const std::string& name,
                       const std::string& region) {
  GeneratedPart left;
  left.name = name;
  left.jaw = right.jaw;
  left.region = region;
  left.mesh_W = right.mesh_W;
  for (Vec3& p : left.mesh_W.vertices) p.z() = -p.z();
  flipOrientation(left.mesh_W);
  return left;
}

}  // namespace

GeneratedJaw generateGoatJaw(const GoatJawRecipe& r) {
  validateGoatJawRecipe(r);
  const double h = r.edge_m;
  const double back_spacing = r.back_edge_factor * h;

  // Spheres (seed, Fig. 7 and Discussion).
  const CheekRow lower_row = goatCheekRow(r, Jaw::kLower);
  const CheekRow upper_row = goatCheekRow(r, Jaw::kUpper);
  const double R_o = r.occlusal_sphere_radius_m;
  const double x_mid_lower = 0.5 * (lower_row.distal_x_m + lower_row.mesial_x_m);
  const double z_mid_lower = lower_row.centre_v_m + goatRowOffsetZ(r, x_mid_lower);
  const double dx_mid = x_mid_lower - r.occlusal_sphere_x_m;
  const Vec3 c_occlusal(
      r.occlusal_sphere_x_m,
      -r.occlusal_depth_m - std::sqrt(R_o * R_o - dx_mid * dx_mid - z_mid_lower * z_mid_lower),
      0.0);
  const double R_j = r.joint_sphere_radius_m;
  const double half_b = 0.5 * r.bicondylar_width_m;
  const Vec3 c_joint(
      r.joint_sphere_x_m,
      std::sqrt(R_j * R_j - r.joint_sphere_x_m * r.joint_sphere_x_m - half_b * half_b), 0.0);

  auto sphere = [&](double x, double z) { return capY(c_occlusal, R_o, +1.0, x, z); };
  auto vOf = [&](double x, double z) { return z - goatRowOffsetZ(r, x); };

  // Right-side arches on the shared row lattice.
  const RowLattice lower_lat = rowLattice(lower_row, h);
  const RowLattice upper_lat = rowLattice(upper_row, h);
  const double x0 = r.row_distal_x_m;
  auto reliefFor = [&](const CheekRow& row, Jaw jaw, const RowLattice& l) {
    return RowRelief(r, row, jaw, x0, x0 + l.i1 * h, l.j0 * h, l.j1 * h);
  };
  const RowRelief lower_relief = reliefFor(lower_row, Jaw::kLower, lower_lat);
  const RowRelief upper_relief = reliefFor(upper_row, Jaw::kUpper, upper_lat);
  auto lowerY = [&](double x, double z) { return sphere(x, z) + lower_relief(x, vOf(x, z)); };
  auto upperYUnshifted = [&](double x, double z) {
    return sphere(x, z) - upper_relief(x, vOf(x, z));
  };

  // Rest pose: lift the upper arch until the smallest node-to-node vertical gap over the overlap
  // is zero; the arches then touch at their highest ridge crossings without interpenetrating.
  double lift = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= std::min(lower_lat.i1, upper_lat.i1); ++i) {
    const double x = x0 + i * h;
    for (int j = std::max(lower_lat.j0, upper_lat.j0); j <= std::min(lower_lat.j1, upper_lat.j1);
         ++j) {
      const double z = j * h + goatRowOffsetZ(r, x);
      lift = std::max(lift, lowerY(x, z) - upperYUnshifted(x, z));
    }
  }
  auto upperY = [&](double x, double z) { return upperYUnshifted(x, z) + lift; };

  auto archSpec = [&](const RowLattice& l) {
    HeightFieldSolidSpec s;
    const double xa = x0;
    const double xb = x0 + l.i1 * h;
    s.origin_xz = Eigen::Vector2d(xa, l.j0 * h + goatRowOffsetZ(r, xa));
    s.edge_u_xz = Eigen::Vector2d(xb - xa, goatRowOffsetZ(r, xb) - goatRowOffsetZ(r, xa));
    s.edge_v_xz = Eigen::Vector2d(0.0, (l.j1 - l.j0) * h);
    s.cells_u = l.i1;
    s.cells_v = l.j1 - l.j0;
    s.back_spacing_m = back_spacing;
    return s;
  };
  HeightFieldSolidSpec lower_arch = archSpec(lower_lat);
  lower_arch.facing = HeightFieldSolidSpec::Facing::kUp;
  lower_arch.surface_y = lowerY;
  lower_arch.back_y = [&](double x, double z) { return sphere(x, z) - r.arch_block_depth_m; };
  HeightFieldSolidSpec upper_arch = archSpec(upper_lat);
  upper_arch.facing = HeightFieldSolidSpec::Facing::kDown;
  upper_arch.surface_y = upperY;
  upper_arch.back_y = [&](double x, double z) {
    return sphere(x, z) + lift + r.arch_block_depth_m;
  };

  // Right-side joints: lower articular patch on the joint sphere, upper one joint_gap nearer
  // its centre (concentric, so the gap along every sphere normal is exactly joint_gap).
  // The glenoid's grid is staggered by half a cell against the condyle's: two scanned surfaces
  // never share a grid, and aligned grids would put every node exactly over a vertex of the other
  // surface (a degenerate case for the closest-point search, and unlike any real mesh).
  auto jointSpec = [&](double length, double width, double x_centre, double stagger) {
    HeightFieldSolidSpec s;
    s.origin_xz =
        Eigen::Vector2d(x_centre - 0.5 * length + stagger, half_b - 0.5 * width + stagger);
    s.edge_u_xz = Eigen::Vector2d(length, 0.0);
    s.edge_v_xz = Eigen::Vector2d(0.0, width);
    s.cells_u = std::max(2, static_cast<int>(std::lround(length / h)));
    s.cells_v = std::max(2, static_cast<int>(std::lround(width / h)));
    s.back_spacing_m = back_spacing;
    return s;
  };
  const double R_glenoid = R_j - r.joint_gap_m;
  HeightFieldSolidSpec condyle = jointSpec(r.condyle_length_m, r.condyle_width_m, 0.0, 0.0);
  condyle.facing = HeightFieldSolidSpec::Facing::kUp;
  condyle.surface_y = [&](double x, double z) { return capY(c_joint, R_j, -1.0, x, z); };
  condyle.back_y = [&](double x, double z) {
    return capY(c_joint, R_j, -1.0, x, z) - r.joint_block_depth_m;
  };
  HeightFieldSolidSpec glenoid =
      jointSpec(r.glenoid_length_m, r.glenoid_width_m, r.glenoid_offset_x_m, 0.5 * h);
  glenoid.facing = HeightFieldSolidSpec::Facing::kDown;
  glenoid.surface_y = [&](double x, double z) { return capY(c_joint, R_glenoid, -1.0, x, z); };
  glenoid.back_y = [&](double x, double z) {
    return capY(c_joint, R_glenoid, -1.0, x, z) + r.joint_block_depth_m;
  };

  auto part = [](std::string name, Jaw jaw, std::string region, const HeightFieldSolidSpec& spec) {
    return GeneratedPart{std::move(name), jaw, std::move(region), heightFieldSolid(spec)};
  };
  const GeneratedPart lower_rda = part("lower_RDA", Jaw::kLower, "RDA", lower_arch);
  const GeneratedPart lower_rj = part("lower_RJ", Jaw::kLower, "RJ", condyle);
  const GeneratedPart upper_rda = part("upper_RDA", Jaw::kUpper, "RDA", upper_arch);
  const GeneratedPart upper_rj = part("upper_RJ", Jaw::kUpper, "RJ", glenoid);

  // The left side is the exact mirror image (z -> -z, winding reversed).
  GeneratedJaw jaw;
  jaw.parts.push_back(mirrored(lower_rda, "lower_LDA", "LDA"));
  jaw.parts.push_back(lower_rda);
  jaw.parts.push_back(mirrored(lower_rj, "lower_LJ", "LJ"));
  jaw.parts.push_back(lower_rj);
  jaw.parts.push_back(mirrored(upper_rda, "upper_LDA", "LDA"));
  jaw.parts.push_back(upper_rda);
  jaw.parts.push_back(mirrored(upper_rj, "upper_LJ", "LJ"));
  jaw.parts.push_back(upper_rj);

  // Landmarks (seed, Fig. 3: NC at the lower jaw's centre, NL/NR at the joint heads).
  Aabb lower_box;
  for (const GeneratedPart& p : jaw.parts)
    if (p.jaw == Jaw::kLower) lower_box.grow(boundingBox(p.mesh_W));
  const Vec3 rj_head(0.0, condyle.surface_y(0.0, half_b), half_b);
  const CheekTooth& m1 = lower_row.teeth[3];
  const double x_m1 = 0.5 * (m1.distal_x_m + m1.mesial_x_m);
  const double z_m1 = lower_row.centre_v_m + goatRowOffsetZ(r, x_m1);
  const Vec3 rda_m1(x_m1, lowerY(x_m1, z_m1), z_m1);
  auto mirror = [](Vec3 p) {
    p.z() = -p.z();
    return p;
  };
  jaw.landmarks = {
      {"lower_centre", lower_box.centre()},
      {"mandible_centre", Vec3(0.5 * (r.mandible_posterior_x_m + r.mandible_anterior_x_m),
                               0.5 * (r.mandible_top_y_m + r.mandible_ventral_y_m), 0.0)},
      {"LJ_head", mirror(rj_head)},
      {"RJ_head", rj_head},
      {"occlusal_sphere_centre", c_occlusal},
      {"joint_sphere_centre", c_joint},
      {"LDA_M1_centre", mirror(rda_m1)},
      {"RDA_M1_centre", rda_m1},
  };
  return jaw;
}

}  // namespace quern::generators
