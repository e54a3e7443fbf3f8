#include "tools/generators/goat_jaw_recipe.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "tools/generators/goat_jaw_layout.h"
#include "tools/generators/recipe_fields.h"

namespace quern::generators {

namespace {

using io::Dimension;
using io::Range;

void readTeeth(io::YamlMap& map, const std::string& name, GoatJawRecipe::Teeth& teeth) {
  readToothLengths(
      map, name, teeth, "six crown lengths (P2, P3, P4, M1, M2, M3)",
      [](double v) { return v > 0.0; }, "crown lengths must be positive");
}

double sum(const GoatJawRecipe::Teeth& teeth) {
  double s = 0.0;
  for (double t : teeth) s += t;
  return s;
}

}  // namespace

void applyGoatJawRecipe(io::YamlMap& map, GoatJawRecipe& r) {
  const Range positive = Range::positive();
  const Range non_negative = Range::nonNegative();
  // Coarser than 1.5 mm fails validateGoatJawRecipe (no key or line) for the asset's rows: their
  // 4 mm overlap must span two cells. Up to 1.5 mm every part is closed (checked with quern info).
  readLength(map, "edge", r.edge_m,
             Range::closed(0.02 * GoatJawRecipe::mm, 1.5 * GoatJawRecipe::mm));
  r.back_edge_factor = map.number("back_edge_factor", r.back_edge_factor, Range::closed(1.0, 10.0));

  readLength(map, "bicondylar_width", r.bicondylar_width_m, positive);
  readLength(map, "row_distal_x", r.row_distal_x_m, {});
  r.row_divergence_rad = map.quantity("row_divergence", Dimension::kAngle, r.row_divergence_rad,
                                      Range::closed(-20.0 * units::kDegree, 20.0 * units::kDegree));

  readTeeth(map, "lower_tooth_lengths", r.lower_tooth_lengths_m);
  readTeeth(map, "upper_tooth_lengths", r.upper_tooth_lengths_m);
  r.m3_third_lobe_fraction =
      map.number("m3_third_lobe_fraction", r.m3_third_lobe_fraction, Range::closed(0.2, 1.5));
  readLength(map, "lower_row_z", r.lower_row_z_m, positive);
  readLength(map, "upper_row_z", r.upper_row_z_m, positive);
  readLength(map, "lower_tooth_width", r.lower_tooth_width_m, positive);
  readLength(map, "upper_tooth_width", r.upper_tooth_width_m, positive);

  readLength(map, "occlusal_sphere_radius", r.occlusal_sphere_radius_m, positive);
  readLength(map, "occlusal_sphere_x", r.occlusal_sphere_x_m, {});
  readLength(map, "occlusal_depth", r.occlusal_depth_m, {});
  readLength(map, "enamel_ridge_height", r.enamel_ridge_height_m, non_negative);
  readLength(map, "enamel_ridge_width", r.enamel_ridge_width_m, positive);
  readLength(map, "crescent_inset", r.crescent_inset_m, non_negative);
  readLength(map, "interdental_groove_depth", r.interdental_groove_depth_m, non_negative);
  readLength(map, "interdental_groove_width", r.interdental_groove_width_m, positive);
  readLength(map, "crown_margin_width", r.crown_margin_width_m, positive);
  readLength(map, "crown_margin_drop", r.crown_margin_drop_m, non_negative);
  readLength(map, "arch_block_depth", r.arch_block_depth_m, positive);

  readLength(map, "joint_sphere_radius", r.joint_sphere_radius_m, positive);
  readLength(map, "joint_sphere_x", r.joint_sphere_x_m, {});
  readLength(map, "condyle_length", r.condyle_length_m, positive);
  readLength(map, "condyle_width", r.condyle_width_m, positive);
  readLength(map, "glenoid_length", r.glenoid_length_m, positive);
  readLength(map, "glenoid_width", r.glenoid_width_m, positive);
  readLength(map, "glenoid_offset_x", r.glenoid_offset_x_m, {});
  readLength(map, "joint_block_depth", r.joint_block_depth_m, positive);
  readLength(map, "joint_gap", r.joint_gap_m, non_negative);
  readLength(map, "mandible_posterior_x", r.mandible_posterior_x_m, {});
  readLength(map, "mandible_anterior_x", r.mandible_anterior_x_m, {});
  readLength(map, "mandible_top_y", r.mandible_top_y_m, {});
  readLength(map, "mandible_ventral_y", r.mandible_ventral_y_m, {});

  validateGoatJawRecipe(r, map.file());
}

nlohmann::json goatJawRecipeJson(const GoatJawRecipe& r) {
  nlohmann::json j;
  writeLength(j, "edge", r.edge_m);
  j["back_edge_factor"] = r.back_edge_factor;

  writeLength(j, "bicondylar_width", r.bicondylar_width_m);
  writeLength(j, "row_distal_x", r.row_distal_x_m);
  writeAngle(j, "row_divergence", r.row_divergence_rad);

  writeToothLengths(j, "lower_tooth_lengths", r.lower_tooth_lengths_m);
  writeToothLengths(j, "upper_tooth_lengths", r.upper_tooth_lengths_m);
  j["m3_third_lobe_fraction"] = r.m3_third_lobe_fraction;
  writeLength(j, "lower_row_z", r.lower_row_z_m);
  writeLength(j, "upper_row_z", r.upper_row_z_m);
  writeLength(j, "lower_tooth_width", r.lower_tooth_width_m);
  writeLength(j, "upper_tooth_width", r.upper_tooth_width_m);

  writeLength(j, "occlusal_sphere_radius", r.occlusal_sphere_radius_m);
  writeLength(j, "occlusal_sphere_x", r.occlusal_sphere_x_m);
  writeLength(j, "occlusal_depth", r.occlusal_depth_m);
  writeLength(j, "enamel_ridge_height", r.enamel_ridge_height_m);
  writeLength(j, "enamel_ridge_width", r.enamel_ridge_width_m);
  writeLength(j, "crescent_inset", r.crescent_inset_m);
  writeLength(j, "interdental_groove_depth", r.interdental_groove_depth_m);
  writeLength(j, "interdental_groove_width", r.interdental_groove_width_m);
  writeLength(j, "crown_margin_width", r.crown_margin_width_m);
  writeLength(j, "crown_margin_drop", r.crown_margin_drop_m);
  writeLength(j, "arch_block_depth", r.arch_block_depth_m);

  writeLength(j, "joint_sphere_radius", r.joint_sphere_radius_m);
  writeLength(j, "joint_sphere_x", r.joint_sphere_x_m);
  writeLength(j, "condyle_length", r.condyle_length_m);
  writeLength(j, "condyle_width", r.condyle_width_m);
  writeLength(j, "glenoid_length", r.glenoid_length_m);
  writeLength(j, "glenoid_width", r.glenoid_width_m);
  writeLength(j, "glenoid_offset_x", r.glenoid_offset_x_m);
  writeLength(j, "joint_block_depth", r.joint_block_depth_m);
  writeLength(j, "joint_gap", r.joint_gap_m);
  writeLength(j, "mandible_posterior_x", r.mandible_posterior_x_m);
  writeLength(j, "mandible_anterior_x", r.mandible_anterior_x_m);
  writeLength(j, "mandible_top_y", r.mandible_top_y_m);
  writeLength(j, "mandible_ventral_y", r.mandible_ventral_y_m);
  return j;
}

GoatJawRecipe readGoatJawRecipe(const std::string& yaml_path) {
  return readRecipe<GoatJawRecipe>(yaml_path, "goat jaw recipe", applyGoatJawRecipe);
}

void validateGoatJawRecipe(const GoatJawRecipe& r, const std::string& file) {
  const double mm = GoatJawRecipe::mm;
  auto fail = [&](const std::string& what) {
    throw InputError(file, "", -1, "goat jaw recipe: " + what);
  };
  auto fmt = [](double v_m) {
    std::ostringstream s;
    s << v_m / GoatJawRecipe::mm << " mm";
    return s.str();
  };

  // Rows: the upper lingual edge must lie over the lower crown (anisognathic overlap).
  const double lower_buccal = r.lower_row_z_m + 0.5 * r.lower_tooth_width_m;
  const double upper_lingual = r.upper_row_z_m - 0.5 * r.upper_tooth_width_m;
  if (!(upper_lingual < lower_buccal - 2.0 * r.edge_m))
    fail("the upper rows (lingual edge at |z| = " + fmt(upper_lingual) +
         ") do not overlap the lower rows (buccal edge at |z| = " + fmt(lower_buccal) +
         ") by two grid cells");
  const double lower_row_length = sum(r.lower_tooth_lengths_m);
  const double upper_row_length = sum(r.upper_tooth_lengths_m);
  const double swing = 0.5 * std::max(lower_row_length, 2.0 * upper_row_length - lower_row_length) *
                       std::abs(std::tan(r.row_divergence_rad));
  if (r.lower_row_z_m - 0.5 * r.lower_tooth_width_m - swing <= 0.0)
    fail("the lower rows reach the midsagittal plane");

  // Crescents must fit their lobes and crowns.
  double min_lobe = std::numeric_limits<double>::infinity();
  for (Jaw jaw : {Jaw::kLower, Jaw::kUpper})
    for (const CheekTooth& t : goatCheekRow(r, jaw).teeth)
      for (int k = 0; k < t.lobes(); ++k)
        min_lobe = std::min(min_lobe, t.lobe_bounds_x_m[k + 1] - t.lobe_bounds_x_m[k]);
  if (0.5 * min_lobe - r.crescent_inset_m < 0.25 * mm)
    fail("crescent_inset leaves no room for the crescent of the smallest lobe (" + fmt(min_lobe) +
         ")");
  if (0.5 * std::min(r.lower_tooth_width_m, r.upper_tooth_width_m) - r.crescent_inset_m < 0.5 * mm)
    fail("crescent_inset leaves no room for the crescents across the crown");

  // Occlusal surfaces must stay height fields with slopes under 60 degrees.
  const double x_far =
      std::max(std::abs(r.row_distal_x_m - r.occlusal_sphere_x_m),
               std::abs(r.row_distal_x_m + std::max(lower_row_length, upper_row_length) -
                        r.occlusal_sphere_x_m));
  const double z_far = r.upper_row_z_m + 0.5 * r.upper_tooth_width_m + swing;
  if (std::hypot(x_far, z_far) > std::sin(60.0 * units::kDegree) * r.occlusal_sphere_radius_m)
    fail("occlusal_sphere_radius " + fmt(r.occlusal_sphere_radius_m) +
         " is too small for the tooth rows (slopes over 60 degrees)");

  // Joint patches likewise, on the joint sphere (the upper one on the smaller, gap-offset sphere).
  const double half_b = 0.5 * r.bicondylar_width_m;
  const double jx = std::max(0.5 * r.condyle_length_m,
                             0.5 * r.glenoid_length_m + std::abs(r.glenoid_offset_x_m)) +
                    std::abs(r.joint_sphere_x_m);
  const double jz = half_b + 0.5 * std::max(r.condyle_width_m, r.glenoid_width_m);
  if (std::hypot(jx, jz) >
      std::sin(60.0 * units::kDegree) * (r.joint_sphere_radius_m - r.joint_gap_m))
    fail("joint_sphere_radius " + fmt(r.joint_sphere_radius_m) + " is too small for the joints");
  if (r.glenoid_length_m < r.condyle_length_m || r.glenoid_width_m < r.condyle_width_m)
    fail("the glenoid (upper articular patch) must cover the condyle");
  if (r.condyle_width_m >= r.bicondylar_width_m)
    fail("condyle_width must be smaller than bicondylar_width");
  if (r.arch_block_depth_m <= r.interdental_groove_depth_m + 2.0 * r.crown_margin_drop_m + r.edge_m)
    fail("arch_block_depth must exceed the groove and margin depths");
}

}  // namespace quern::generators
