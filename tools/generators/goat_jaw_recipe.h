// Parameters of the parametric goat jaw (tools/generators/goat_jaw.h), SI units.
//
// The defaults are those of assets/goat/goat_jaw.yaml, which gives the anatomical source of each
// value. In YAML every length carries its unit in the key (`edge_mm: 0.5`, `edge_m: 5e-4`).
//
// Geometry in brief (frame of goat_jaw.h: x anterior, y up, z to the animal's right):
// - occlusal sphere: centre (occlusal_sphere_x, y_o, 0), radius R_o; y_o is set so the sphere
//   passes occlusal_depth below the joint plane y = 0 on the lower row centre line at the middle
//   x_m of the lower row: y_o = -occlusal_depth - sqrt(R_o^2 - (x_m - occlusal_sphere_x)^2 -
//   z_L^2).
// - joint sphere: centre (joint_sphere_x, y_J, 0), radius R_J; y_J > 0 is set so the sphere
//   passes through both lower joint-surface centres (0, 0, +-bicondylar_width / 2).
// - cheek-tooth rows: straight, starting at row_distal_x (distal end of M3) and running
//   anteriorly; each row's centre line diverges posteriorly from the midline by
//   row_divergence: |z| = row_z + (x_ref - x) tan(row_divergence), x_ref = middle of the lower row.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/units.h"
#include "engine/io/yaml_fields.h"

namespace quern::generators {

struct GoatJawRecipe {
  using Teeth = std::array<double, 6>;  // P2, P3, P4, M1, M2, M3 mesio-distal crown lengths, m
  static constexpr double mm = units::kMillimetre;

  // Meshing.
  double edge_m = 0.5 * mm;       // grid spacing of the functional (occlusal, articular) surfaces
  double back_edge_factor = 2.0;  // back faces and side walls are meshed this much coarser

  // Skull-level layout.
  double bicondylar_width_m = 85.0 * mm;  // lower joint-surface centre to centre (along z)
  double row_distal_x_m = 45.0 * mm;      // distal end of the M3s, anterior of the joint centres
  double row_divergence_rad = 4.0 * units::kDegree;  // each row's angle to the midsagittal plane

  // Cheek teeth (P2-M3).
  Teeth lower_tooth_lengths_m{8.0 * mm, 9.0 * mm, 10.0 * mm, 13.0 * mm, 15.0 * mm, 21.0 * mm};
  Teeth upper_tooth_lengths_m{9.0 * mm, 10.0 * mm, 10.0 * mm, 14.0 * mm, 16.0 * mm, 16.0 * mm};
  double m3_third_lobe_fraction = 0.6;    // lower M3's third lobe, relative to its other two lobes
  double lower_row_z_m = 20.0 * mm;       // |z| of the lower row centre line at x_ref
  double upper_row_z_m = 26.0 * mm;       // |z| of the upper row centre line at x_ref
  double lower_tooth_width_m = 8.0 * mm;  // bucco-lingual crown width
  double upper_tooth_width_m = 12.0 * mm;

  // Occlusal surface: sphere plus selenodont relief.
  double occlusal_sphere_radius_m = 80.0 * mm;
  double occlusal_sphere_x_m = 83.0 * mm;
  double occlusal_depth_m = 40.0 * mm;  // lower occlusal surface below the joint plane y = 0
  double enamel_ridge_height_m = 0.45 * mm;
  double enamel_ridge_width_m = 1.2 * mm;  // full width at half height of the Gaussian profile
  double crescent_inset_m = 1.0 * mm;  // crescent apex from the crown edge, horns from lobe ends
  double interdental_groove_depth_m = 1.0 * mm;
  double interdental_groove_width_m = 1.5 * mm;  // full width at half depth
  double crown_margin_width_m = 1.0 * mm;        // band along the crown edges that is rounded off
  double crown_margin_drop_m = 0.4 * mm;         // how far the crown edge lies below the surface
  double arch_block_depth_m = 10.0 * mm;         // back face offset from the occlusal sphere

  // Temporomandibular joints.
  double joint_sphere_radius_m = 150.0 * mm;
  double joint_sphere_x_m = 30.0 * mm;
  double condyle_length_m = 12.0 * mm;  // antero-posterior (x) extent of the lower articular patch
  double condyle_width_m = 22.0 * mm;   // medio-lateral (z)
  double glenoid_length_m = 20.0 * mm;  // upper articular patch, larger so the condyle can slide
  double glenoid_width_m = 30.0 * mm;
  double glenoid_offset_x_m = 0.0;  // glenoid centre anterior of the condyle centre
  double joint_block_depth_m = 8.0 * mm;
  double joint_gap_m = 1.4 * mm;  // cartilage: 2 x 0.7 mm offsets (seed, Discussion)

  // Extent of the whole mandible (not meshed: only its contact surfaces are), for the landmark
  // "mandible_centre", the seed's "geometrical centre of the lower jaw" (node NC).
  double mandible_posterior_x_m = -6.0 * mm;  // posterior border of the condyles
  double mandible_anterior_x_m = 165.0 * mm;  // incisor tips
  double mandible_top_y_m = 15.0 * mm;        // coronoid process tips
  double mandible_ventral_y_m = -78.0 * mm;   // ventral border of the mandibular body
};

// Reads a recipe file: every key must be known (a typo is an InputError naming file, key, line).
GoatJawRecipe readGoatJawRecipe(const std::string& yaml_path);

// Overrides the fields of `recipe` given in `map` (any unit variant of each key). Does not call
// map.rejectUnknown(): the map may be part of a scenario with other keys of its own.
void applyGoatJawRecipe(io::YamlMap& map, GoatJawRecipe& recipe);

// Every parameter under its recipe key with the asset's unit (`edge_mm`, `row_divergence_deg`):
// the resolved recipe of the effective scenario (summary.json, `quern info`).
nlohmann::json goatJawRecipeJson(const GoatJawRecipe& recipe);

// Throws InputError when the parameters cannot make a valid jaw (e.g. rows that do not overlap,
// a sphere too small for the rows); `file` names the source in the message.
void validateGoatJawRecipe(const GoatJawRecipe& recipe, const std::string& file = "");

}  // namespace quern::generators
