#include "tools/generators/human_jaw_recipe.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "tools/generators/human_arch.h"
#include "tools/generators/human_jaw.h"
#include "tools/generators/human_joint.h"
#include "tools/generators/recipe_fields.h"

namespace quern::generators {

namespace {

using io::Dimension;
using io::Range;
constexpr double mm = HumanJawRecipe::mm;
constexpr double deg = HumanJawRecipe::deg;

void readTeeth(io::YamlMap& map, const std::string& name, HumanJawRecipe::Teeth& teeth) {
  readToothLengths(
      map, name, teeth, "eight crown sizes (central incisor ... third molar)",
      [](double v) { return v >= 1.0 * mm && v <= 20.0 * mm; },
      "crown sizes must lie between 1 and 20 mm");
}

}  // namespace

void applyHumanJawRecipe(io::YamlMap& map, HumanJawRecipe& r) {
  const Range positive = Range::positive();
  const Range non_negative = Range::nonNegative();
  // Up to 3 mm every part is closed (checked with quern info); crowns then have 18-40 nodes.
  readLength(map, "edge", r.edge_m, Range::closed(0.05 * mm, 3.0 * mm));
  r.back_edge_factor = map.number("back_edge_factor", r.back_edge_factor, Range::closed(1.0, 10.0));
  const long teeth = map.integer("teeth_per_jaw", r.teeth_per_jaw, Range::closed(14, 16));
  if (teeth != 14 && teeth != 16)
    throw map.error("teeth_per_jaw", "must be 16, or 14 (without the third molars)");
  r.teeth_per_jaw = static_cast<int>(teeth);

  // Subject: within a factor of two of the original model either way.
  readLength(map, "length", r.length_m, Range::closed(43.5 * mm, 174.0 * mm));
  readLength(map, "width", r.width_m, Range::closed(58.5 * mm, 234.0 * mm));
  readLength(map, "height", r.height_m, Range::closed(35.5 * mm, 142.0 * mm));
  readLength(map, "menton_y", r.menton_y_m, {});
  readLength(map, "menton_z", r.menton_z_m, {});

  readLength(map, "arch_front_y", r.arch_front_y_m, {});
  readAngle(map, "arch_divergence", r.arch_divergence_rad, Range::closed(0.0, 40.0 * deg));
  readLength(map, "arch_corner_arc", r.arch_corner_arc_m, positive);
  readLength(map, "arch_corner_length", r.arch_corner_length_m, positive);
  readLength(map, "upper_arch_offset", r.upper_arch_offset_m, Range::closed(0.0, 6.0 * mm));
  readTeeth(map, "lower_mesiodistal", r.lower_mesiodistal_m);
  readTeeth(map, "lower_buccolingual", r.lower_buccolingual_m);
  readTeeth(map, "upper_mesiodistal", r.upper_mesiodistal_m);
  readTeeth(map, "upper_buccolingual", r.upper_buccolingual_m);
  readLength(map, "crown_depth", r.crown_depth_m, Range::closed(1.0 * mm, 15.0 * mm));

  readLength(map, "monson_radius", r.monson_radius_m, Range::closed(90.0 * mm, 110.0 * mm));
  readLength(map, "monson_centre_y", r.monson_centre_y_m, {});
  readLength(map, "incisal_z", r.incisal_z_m, {});

  readLength(map, "cusp_height", r.cusp_height_m, Range::closed(0.0, 4.0 * mm));
  readLength(map, "molar_cusp_width", r.molar_cusp_width_m, positive);
  readLength(map, "premolar_cusp_width", r.premolar_cusp_width_m, positive);
  readLength(map, "crown_margin_width", r.crown_margin_width_m, positive);
  readLength(map, "crown_margin_drop", r.crown_margin_drop_m, non_negative);

  readAngle(map, "incisal_guidance", r.incisal_guidance_rad, Range::closed(20.0 * deg, 70.0 * deg));
  readAngle(map, "canine_guidance", r.canine_guidance_rad, Range::closed(20.0 * deg, 70.0 * deg));
  readLength(map, "upper_edge_inset", r.upper_edge_inset_m, non_negative);
  readLength(map, "lower_canine_tip_inset", r.lower_canine_tip_inset_m, non_negative);
  readLength(map, "lingual_fossa_depth", r.lingual_fossa_depth_m, non_negative);
  readLength(map, "lingual_fossa_width", r.lingual_fossa_width_m, positive);
  readLength(map, "edge_rounding", r.edge_rounding_m, positive);
  readLength(map, "anterior_clearance", r.anterior_clearance_m, Range::closed(0.0, 2.0 * mm));

  readLength(map, "condyle_centre_x", r.condyle_centre_x_m, positive);
  readLength(map, "condyle_centre_y", r.condyle_centre_y_m, {});
  readLength(map, "condyle_top_z", r.condyle_top_z_m, {});
  readLength(map, "condyle_mediolateral", r.condyle_mediolateral_m, positive);
  readLength(map, "condyle_anteroposterior", r.condyle_anteroposterior_m, positive);
  readLength(map, "condyle_vertical", r.condyle_vertical_m, positive);
  readAngle(map, "condyle_axis_angle", r.condyle_axis_angle_rad, Range::closed(0.0, 30.0 * deg));
  readAngle(map, "condyle_frontal_tilt", r.condyle_frontal_tilt_rad,
            Range::closed(0.0, 25.0 * deg));
  readLength(map, "joint_gap", r.joint_gap_m, {0.0, 3.0 * mm, false});  // (0, 3] mm
  readAngle(map, "eminence_slope", r.eminence_slope_rad, Range::closed(25.0 * deg, 40.0 * deg));
  readLength(map, "eminence_height", r.eminence_height_m, positive);
  readLength(map, "fossa_anteroposterior_radius", r.fossa_anteroposterior_radius_m, positive);
  readLength(map, "fossa_mediolateral_radius", r.fossa_mediolateral_radius_m, positive);
  readLength(map, "eminence_crest_radius", r.eminence_crest_radius_m, positive);
  readAngle(map, "postglenoid_slope", r.postglenoid_slope_rad,
            Range::closed(10.0 * deg, 70.0 * deg));
  readLength(map, "fossa_margin", r.fossa_margin_m, positive);
  readLength(map, "joint_block_depth", r.joint_block_depth_m, positive);

  validateHumanJawRecipe(r, map.file());
}

nlohmann::json humanJawRecipeJson(const HumanJawRecipe& r) {
  nlohmann::json j;
  writeLength(j, "edge", r.edge_m);
  j["back_edge_factor"] = r.back_edge_factor;
  j["teeth_per_jaw"] = r.teeth_per_jaw;

  writeLength(j, "length", r.length_m);
  writeLength(j, "width", r.width_m);
  writeLength(j, "height", r.height_m);
  writeLength(j, "menton_y", r.menton_y_m);
  writeLength(j, "menton_z", r.menton_z_m);

  writeLength(j, "arch_front_y", r.arch_front_y_m);
  writeAngle(j, "arch_divergence", r.arch_divergence_rad);
  writeLength(j, "arch_corner_arc", r.arch_corner_arc_m);
  writeLength(j, "arch_corner_length", r.arch_corner_length_m);
  writeLength(j, "upper_arch_offset", r.upper_arch_offset_m);
  writeToothLengths(j, "lower_mesiodistal", r.lower_mesiodistal_m);
  writeToothLengths(j, "lower_buccolingual", r.lower_buccolingual_m);
  writeToothLengths(j, "upper_mesiodistal", r.upper_mesiodistal_m);
  writeToothLengths(j, "upper_buccolingual", r.upper_buccolingual_m);
  writeLength(j, "crown_depth", r.crown_depth_m);

  writeLength(j, "monson_radius", r.monson_radius_m);
  writeLength(j, "monson_centre_y", r.monson_centre_y_m);
  writeLength(j, "incisal_z", r.incisal_z_m);

  writeLength(j, "cusp_height", r.cusp_height_m);
  writeLength(j, "molar_cusp_width", r.molar_cusp_width_m);
  writeLength(j, "premolar_cusp_width", r.premolar_cusp_width_m);
  writeLength(j, "crown_margin_width", r.crown_margin_width_m);
  writeLength(j, "crown_margin_drop", r.crown_margin_drop_m);

  writeAngle(j, "incisal_guidance", r.incisal_guidance_rad);
  writeAngle(j, "canine_guidance", r.canine_guidance_rad);
  writeLength(j, "upper_edge_inset", r.upper_edge_inset_m);
  writeLength(j, "lower_canine_tip_inset", r.lower_canine_tip_inset_m);
  writeLength(j, "lingual_fossa_depth", r.lingual_fossa_depth_m);
  writeLength(j, "lingual_fossa_width", r.lingual_fossa_width_m);
  writeLength(j, "edge_rounding", r.edge_rounding_m);
  writeLength(j, "anterior_clearance", r.anterior_clearance_m);

  writeLength(j, "condyle_centre_x", r.condyle_centre_x_m);
  writeLength(j, "condyle_centre_y", r.condyle_centre_y_m);
  writeLength(j, "condyle_top_z", r.condyle_top_z_m);
  writeLength(j, "condyle_mediolateral", r.condyle_mediolateral_m);
  writeLength(j, "condyle_anteroposterior", r.condyle_anteroposterior_m);
  writeLength(j, "condyle_vertical", r.condyle_vertical_m);
  writeAngle(j, "condyle_axis_angle", r.condyle_axis_angle_rad);
  writeAngle(j, "condyle_frontal_tilt", r.condyle_frontal_tilt_rad);
  writeLength(j, "joint_gap", r.joint_gap_m);
  writeAngle(j, "eminence_slope", r.eminence_slope_rad);
  writeLength(j, "eminence_height", r.eminence_height_m);
  writeLength(j, "fossa_anteroposterior_radius", r.fossa_anteroposterior_radius_m);
  writeLength(j, "fossa_mediolateral_radius", r.fossa_mediolateral_radius_m);
  writeLength(j, "eminence_crest_radius", r.eminence_crest_radius_m);
  writeAngle(j, "postglenoid_slope", r.postglenoid_slope_rad);
  writeLength(j, "fossa_margin", r.fossa_margin_m);
  writeLength(j, "joint_block_depth", r.joint_block_depth_m);
  return j;
}

HumanJawRecipe readHumanJawRecipe(const std::string& yaml_path) {
  return readRecipe<HumanJawRecipe>(yaml_path, "human jaw recipe", applyHumanJawRecipe);
}

void validateHumanJawRecipe(const HumanJawRecipe& r, const std::string& file) {
  auto fail = [&](const std::string& what) {
    throw InputError(file, "", -1, "human jaw recipe: " + what);
  };
  auto fmt = [](double v_m) {
    std::ostringstream s;
    s << v_m / mm << " mm";
    return s.str();
  };
  if (r.teeth_per_jaw != 14 && r.teeth_per_jaw != 16) fail("teeth_per_jaw must be 14 or 16");
  if (!(r.edge_m > 0.0)) fail("edge must be positive");

  // Scaling: the template's own size must be a jaw.
  const HumanJawLayout layout = humanJawLayout(r);
  if (!(layout.template_width_m > 0.0 && layout.template_length_m > 0.0 &&
        layout.template_height_m > 0.0))
    fail("the template has no positive size (condyles, incisors and menton out of place)");
  for (int k = 0; k < 3; ++k)
    if (!(layout.factor[k] >= 0.4 && layout.factor[k] <= 2.5))
      fail("length, width and height must stay within a factor 2.5 of the template's " +
           fmt(layout.template_length_m) + ", " + fmt(layout.template_width_m) + ", " +
           fmt(layout.template_height_m));

  // Crowns: convex quadrilaterals of one orientation, on the sphere with slopes under 60 degrees.
  const HumanArch arch(r);
  const double reach = std::sin(60.0 * units::kDegree) * r.monson_radius_m;
  for (const ToothPlan& t : humanLeftCrowns(r, arch)) {
    const CrownFootprint& f = t.footprint;
    for (double u : {0.0, 1.0})
      for (double v : {0.0, 1.0}) {
        if (!(f.jacobianDeterminant(u, v) < 0.0))
          fail("the arch is curved too tightly for the crowns' bucco-lingual widths (tooth " +
               std::to_string(t.number) + ")");
        const Eigen::Vector2d p = f.at(u, v);
        if (std::hypot(p.x(), p.y() - r.monson_centre_y_m) > reach)
          fail("monson_radius " + fmt(r.monson_radius_m) + " is too small for the arch");
      }
  }
  if (std::abs(r.arch_front_y_m - 0.5 * r.lower_buccolingual_m[0] - r.monson_centre_y_m) >= reach)
    fail("the Monson centre lies too far from the incisors");
  if (r.crown_margin_width_m >= 0.5 * r.lower_mesiodistal_m[0])
    fail("crown_margin_width must be under half the narrowest crown");

  // Joints: the seat is the condyle's top only if there the roof curves less than the condyle's
  // surface offset by the joint gap (roof radii > condyle radii + gap, in every direction), on
  // the scaled jaw: scaling by (s_x, s_y, s_z) turns a Hessian H into s_z D^-1 H D^-1,
  // D = diag(s_x, s_y); the offset surface's curvature is K (I + gap K)^-1. Taken before the
  // frontal tilt: the rotation keeps both curvatures and changes how scaling acts on them only at
  // order tilt^2 (sin^2 11 deg = 4 %), alike for both surfaces.
  const JointFrame joint = leftJointFrame(r);
  const Vec3& s = joint.semi_axes;
  Eigen::Matrix2d axes;
  axes.col(0) = joint.e_u.head<2>();
  axes.col(1) = joint.e_t.head<2>();
  const Eigen::Matrix2d d_inv =
      Eigen::Vector2d(1.0 / layout.factor.x(), 1.0 / layout.factor.y()).asDiagonal();
  auto scaledCurvature = [&](double along_axis, double across_axis) {
    const Eigen::Matrix2d k =
        axes * Eigen::Vector2d(along_axis, across_axis).asDiagonal() * axes.transpose();
    return Eigen::Matrix2d(layout.factor.z() * d_inv * k * d_inv);
  };
  const Eigen::Matrix2d k_condyle =
      scaledCurvature(s.z() / (s.x() * s.x()), s.z() / (s.y() * s.y()));
  const Eigen::Matrix2d k_roof =
      scaledCurvature(1.0 / r.fossa_mediolateral_radius_m, 1.0 / r.fossa_anteroposterior_radius_m);
  const Eigen::Matrix2d k_offset =
      k_condyle * (Eigen::Matrix2d::Identity() + r.joint_gap_m * k_condyle).inverse();
  const Eigen::Matrix2d margin = 0.5 * (k_offset - k_roof + (k_offset - k_roof).transpose());
  if (!(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(margin).eigenvalues().minCoeff() > 0.0))
    fail(
        "the fossa roof curves as tightly as the condyle plus the joint gap (on this subject's "
        "scaled jaw): raise fossa_anteroposterior_radius or fossa_mediolateral_radius");
  const GlenoidSpec g = leftGlenoid(r, joint, layout.occlusal_tilt_rad);
  if (!g.profile.valid())
    fail("eminence_height is too small for the fossa and crest radii: no straight slope is left");
  if (g.u_half_m >= std::sin(60.0 * units::kDegree) * r.fossa_mediolateral_radius_m)
    fail("fossa_mediolateral_radius is too small for the fossa's width");
  if (r.fossa_margin_m >= std::sin(60.0 * units::kDegree) * r.eminence_crest_radius_m)
    fail("fossa_margin must stay within the eminence crest's curve");
  if (joint.centre.x() - s.x() - r.fossa_margin_m <= 0.0)
    fail("the condyles reach the midsagittal plane");
}

}  // namespace quern::generators
