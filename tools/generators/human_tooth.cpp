#include "tools/generators/human_tooth.h"

#include <algorithm>
#include <cmath>

#include "tools/generators/heightfield_solid.h"

namespace quern::generators {

namespace {

constexpr double kFwhmPerSigma = 2.3548200450309493;  // 2 sqrt(2 ln 2)
constexpr double kLabialSlope = 3.7320508075688772;   // tan 75 deg: labial faces near the edge
// Canine cusp ridges (mesial and distal arms of the cusp) at about 25 deg to the occlusal plane,
// the lower canine's lingual slope at about 35 deg (Wheeler's Dental Anatomy, canine profiles).
constexpr double kCanineRidgeSlope = 0.4663076581549986;         // tan 25 deg
constexpr double kLowerCanineLingualSlope = 0.7002075382097097;  // tan 35 deg

// Cusp tips as fractions of (mesio-distal, bucco-lingual) size from the crown centre, and their
// heights relative to cusp_height. Positions after the occlusal outlines in Wheeler's Dental
// Anatomy; mesial is -m, buccal is +d.
struct CuspSpec {
  double m, d, h;
};

std::vector<CuspSpec> cuspSpecs(Jaw jaw, int number) {
  if (jaw == Jaw::kLower) {
    switch (number) {
      case 4:
        return {{0.0, 0.22, 1.0}, {0.0, -0.25, 0.45}};  // small lingual cusp
      case 5:
        return {{0.0, 0.22, 1.0}, {0.0, -0.25, 0.75}};
      case 6:  // mesiobuccal, distobuccal, distal, mesiolingual, distolingual
        return {{-0.30, 0.25, 1.0},
                {0.02, 0.25, 1.0},
                {0.33, 0.15, 0.8},
                {-0.25, -0.25, 1.0},
                {0.18, -0.25, 1.0}};
      default:  // second and third molars: four cusps
        return {{-0.22, 0.25, 1.0}, {0.22, 0.25, 1.0}, {-0.22, -0.25, 1.0}, {0.22, -0.25, 1.0}};
    }
  }
  switch (number) {
    case 4:
      return {{0.0, 0.25, 1.0}, {0.0, -0.25, 0.9}};
    case 5:
      return {{0.0, 0.25, 1.0}, {0.0, -0.25, 1.0}};
    case 8:  // third molar: smaller distal cusps
      return {{-0.22, 0.25, 1.0}, {0.22, 0.25, 0.8}, {-0.12, -0.22, 1.0}, {0.28, -0.25, 0.5}};
    default:  // mesiobuccal, distobuccal, mesiopalatal (the largest), distopalatal
      return {{-0.22, 0.25, 1.0}, {0.22, 0.25, 0.9}, {-0.12, -0.22, 1.1}, {0.28, -0.25, 0.7}};
  }
}

// Rounded V: 0 with zero slope at x = 0, slope -> 1 for |x| >> rho.
double roundedV(double x, double rho) {
  return std::sqrt(x * x + rho * rho) - rho;
}

}  // namespace

CrownRelief::CrownRelief(const HumanJawRecipe& r, Jaw jaw, int number, double md, double bl)
    : jaw_(jaw),
      kind_(toothKind(number)),
      half_md_(0.5 * md),
      half_bl_(0.5 * bl),
      margin_w_(r.crown_margin_width_m),
      margin_drop_(r.crown_margin_drop_m),
      rho_(r.edge_rounding_m),
      floor_(r.cusp_height_m),
      sigma_((kind_ == ToothKind::kMolar ? r.molar_cusp_width_m : r.premolar_cusp_width_m) /
             kFwhmPerSigma),
      edge_d_(0.0),
      lingual_k_(0.0),
      labial_k_(kLabialSlope),
      ridge_k_(kCanineRidgeSlope),
      fossa_depth_(r.lingual_fossa_depth_m),
      fossa_sigma_(r.lingual_fossa_width_m / kFwhmPerSigma * 2.0) {
  const bool upper = jaw == Jaw::kUpper;
  switch (kind_) {
    case ToothKind::kIncisor:
      edge_d_ = upper ? half_bl_ - r.upper_edge_inset_m : half_bl_;
      lingual_k_ = std::tan(r.incisal_guidance_rad);
      break;
    case ToothKind::kCanine:
      edge_d_ = half_bl_ - (upper ? r.upper_edge_inset_m : r.lower_canine_tip_inset_m);
      lingual_k_ = upper ? std::tan(r.canine_guidance_rad) : kLowerCanineLingualSlope;
      // The lower canine's labial face is what the upper canine's lingual slope guides.
      labial_k_ = upper ? kLabialSlope : std::tan(r.canine_guidance_rad);
      break;
    default:
      for (const CuspSpec& c : cuspSpecs(jaw, number))
        cusps_.push_back({c.m * md, c.d * bl, c.h * r.cusp_height_m});
  }
}

double CrownRelief::margin(double e) const {
  if (e >= margin_w_) return 0.0;
  const double u = 1.0 - std::max(e, 0.0) / margin_w_;
  return margin_drop_ * u * u;
}

double CrownRelief::operator()(double m, double d) const {
  const double md_margin = margin(half_md_ - std::abs(m));  // toward the neighbours
  switch (kind_) {
    case ToothKind::kIncisor: {
      if (jaw_ == Jaw::kLower) {
        const double e = std::max(half_bl_ - d, 0.0);  // behind the edge
        const double s = e / fossa_sigma_;
        return -fossa_depth_ * (1.0 - std::exp(-0.5 * s * s)) - md_margin - margin(d + half_bl_);
      }
      const double x = edge_d_ - d;  // lingual of the edge
      return -(x >= 0.0 ? lingual_k_ : labial_k_) * roundedV(x, rho_) - md_margin;
    }
    case ToothKind::kCanine: {
      const double x = edge_d_ - d;
      return -ridge_k_ * roundedV(m, rho_) -
             (x >= 0.0 ? lingual_k_ : labial_k_) * roundedV(x, rho_) - md_margin -
             margin(d + half_bl_);
    }
    default: {
      double h = -floor_;
      const double cutoff = 6.0 * sigma_;
      for (const Cusp& c : cusps_) {
        const double dm = m - c.m, dd = d - c.d;
        if (std::abs(dm) > cutoff || std::abs(dd) > cutoff) continue;
        h += c.height * std::exp(-0.5 * (dm * dm + dd * dd) / (sigma_ * sigma_));
      }
      return h - md_margin - margin(half_bl_ - std::abs(d));
    }
  }
}

TriMesh crownSolid(const CrownFootprint& f, Jaw jaw,
                   const std::function<double(double, double)>& sphere_z, const CrownRelief& relief,
                   double depth, const CrownGrid& grid) {
  const double md = f.mesiodistal_m, bl = f.buccolingual_m;
  const double toward = jaw == Jaw::kLower ? 1.0 : -1.0;  // +z faces the antagonist below
  // Height-field coordinates: X = u md, Z = v bl; the footprint map is applied afterwards.
  auto surface = [&, md, bl](double X, double Z) {
    const Eigen::Vector2d p = f.at(X / md, Z / bl);
    return sphere_z(p.x(), p.y()) + toward * relief(X - 0.5 * md, Z - 0.5 * bl);
  };
  HeightFieldSolidSpec s;
  s.origin_xz = Eigen::Vector2d::Zero();
  s.edge_u_xz = Eigen::Vector2d(md, 0.0);
  s.edge_v_xz = Eigen::Vector2d(0.0, bl);
  s.cells_u = grid.cells_u;
  s.cells_v = grid.cells_v;
  s.back_spacing_m = grid.back_spacing_m;
  s.facing =
      jaw == Jaw::kLower ? HeightFieldSolidSpec::Facing::kUp : HeightFieldSolidSpec::Facing::kDown;
  s.surface_y = surface;
  s.back_y = [&](double X, double Z) { return surface(X, Z) - toward * depth; };
  TriMesh mesh = heightFieldSolid(s);
  // (X, height, Z) -> (footprint(X / md, Z / bl), height). Its Jacobian determinant is
  // -det d(x, y)/d(u, v): the winding survives where the footprint map reverses orientation.
  for (Vec3& v : mesh.vertices) {
    const Eigen::Vector2d p = f.at(v.x() / md, v.z() / bl);
    v = Vec3(p.x(), p.y(), v.y());
  }
  if (f.jacobianDeterminant(0.5, 0.5) > 0.0) flipOrientation(mesh);
  return mesh;
}

}  // namespace quern::generators
