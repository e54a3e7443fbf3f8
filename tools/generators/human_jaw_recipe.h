// Parameters of the parametric human jaw (tools/generators/human_jaw.h), SI units.
//
// The defaults are those of assets/human/human_jaw.yaml, which gives the anatomical source of each
// value. In YAML every length carries its unit in the key (`edge_mm: 0.5`, `joint_gap_um: 1000`).
//
// Geometry in brief (the frame of ../shared/anatomy/human-f1: x to the subject's left, y
// posterior, z superior; the left side x > 0 is generated, the right is its mirror image):
// - template: the seed's original model (Table 5: 87 x 117 x 71 mm), placed like the F1 meshes.
//   Its length L0 (posterior border of the condyles to the most anterior point of the mandible,
//   the lower central incisors' labial faces at the midline, as in F1), width W0 (outer borders of
//   the condyles) and height H0 (condyle tops to the menton, the lowest point of the body, which
//   is not meshed) follow from the parameters below; the generated jaw is the template scaled
//   about the midpoint of the condyle-head centres by (width / W0, length / L0, height / H0), as
//   the seed scaled its mesh. Gaps set at rest (joint_gap, anterior_clearance) are not scaled.
// - arch: the lower crowns' centre line runs from (0, arch_front_y) with tangent angle
//     theta(s) = theta_inf (g((s - s_c) / l) - g(-s_c / l)) / (1 - g(-s_c / l)),
//     g = logistic, theta_inf = 90 deg - arch_divergence, s = arc length from the midline,
//   s_c = arch_corner_arc, l = arch_corner_length (a flat incisor segment, a rounded corner at
//   the canines, straight posterior segments). The upper crowns' centre line is its parallel
//   curve upper_arch_offset further out, so the upper arch is larger by the overjet.
// - crowns tile the arch: each tooth occupies its mesio-distal width along its centre line and
//   its bucco-lingual width across it; occlusal tables = Monson sphere + crown relief.
// - Monson sphere: centre (0, monson_centre_y, z_M), radius monson_radius, z_M set so the sphere
//   passes through the lower incisal edges at the midline at height incisal_z.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/units.h"
#include "engine/io/yaml_fields.h"

namespace quern::generators {

struct HumanJawRecipe {
  // Per tooth of a quadrant, from the central incisor (1) to the third molar (8), metres.
  using Teeth = std::array<double, 8>;
  static constexpr double mm = units::kMillimetre;
  static constexpr double deg = units::kDegree;

  // Meshing.
  double edge_m = 0.5 * mm;       // grid spacing of the occlusal and articular surfaces
  double back_edge_factor = 3.0;  // crown/fossa backs and side walls this much coarser
  int teeth_per_jaw = 16;         // 16, or 14 without the third molars

  // Subject (seed, Table 5; the original model by default).
  double length_m = 87.0 * mm;  // posterior border of the condyles to the lower incisors
  double width_m = 117.0 * mm;  // outer borders of the condyles
  double height_m = 71.0 * mm;  // condyle tops to the bottom of the body

  // Mandibular body (not meshed): its lowest point, where the seed's height ends.
  double menton_y_m = -39.8 * mm;
  double menton_z_m = 13.1 * mm;

  // Arch form (lower crowns' centre line, left side).
  double arch_front_y_m = -45.3 * mm;
  double arch_divergence_rad = 16.4 * deg;  // posterior segments' angle to the midsagittal plane
  double arch_corner_arc_m = 13.5 * mm;     // arc length from the midline to the canine corner
  double arch_corner_length_m = 2.4 * mm;   // length scale of the corner
  double upper_arch_offset_m = 2.5 * mm;    // upper centre line outside the lower one

  // Crown sizes: mesio-distal (along the arch) and bucco-lingual (across it).
  Teeth lower_mesiodistal_m{5.0 * mm, 5.5 * mm,  7.0 * mm,  7.0 * mm,
                            7.0 * mm, 11.0 * mm, 10.5 * mm, 10.0 * mm};
  Teeth lower_buccolingual_m{6.0 * mm, 6.5 * mm,  7.5 * mm,  7.5 * mm,
                             8.0 * mm, 10.5 * mm, 10.0 * mm, 9.5 * mm};
  Teeth upper_mesiodistal_m{8.5 * mm, 6.5 * mm,  7.5 * mm, 7.0 * mm,
                            6.5 * mm, 10.0 * mm, 9.0 * mm, 8.5 * mm};
  Teeth upper_buccolingual_m{7.0 * mm, 6.0 * mm,  8.0 * mm,  9.0 * mm,
                             9.0 * mm, 11.0 * mm, 11.0 * mm, 10.0 * mm};
  double crown_depth_m = 4.0 * mm;  // crown block from the occlusal table to its back face

  // Occlusal sphere (curves of Spee and Wilson).
  double monson_radius_m = 100.0 * mm;
  double monson_centre_y_m = -30.0 * mm;
  double incisal_z_m = 44.8 * mm;  // lower incisal edges at the midline

  // Posterior crowns: Gaussian cusps on the occlusal table.
  double cusp_height_m = 1.5 * mm;       // cusp tip above the fossa floor
  double molar_cusp_width_m = 3.5 * mm;  // full width at half height
  double premolar_cusp_width_m = 3.0 * mm;
  double crown_margin_width_m = 1.2 * mm;  // band along the crown edges that is rounded off
  double crown_margin_drop_m = 0.6 * mm;   // how far the crown edge lies behind the table

  // Anterior crowns.
  double incisal_guidance_rad =
      60.0 * deg;  // upper incisors' lingual surface to the occlusal plane
  double canine_guidance_rad =
      55.0 * deg;  // upper canines' lingual slope (assets/human/human_jaw.yaml)
  double upper_edge_inset_m = 0.7 * mm;  // upper incisal edge / canine tip from the labial face
  double lower_canine_tip_inset_m = 1.5 * mm;
  double lingual_fossa_depth_m = 2.0 * mm;  // lower incisors: lingual surface below the edge
  double lingual_fossa_width_m = 1.5 * mm;  // ... half of it this far behind the edge
  double edge_rounding_m = 0.5 * mm;        // radius-like rounding of edges and cusp tips
  double anterior_clearance_m = 0.3 * mm;   // incisors and canines: vertical gap at rest

  // Condyles (ellipsoidal heads) and glenoid fossae with articular eminences.
  double condyle_centre_x_m = 48.896 * mm;  // |x| of the head centre: lateral borders at +-58.5 mm
  double condyle_centre_y_m = 33.22 * mm;
  double condyle_top_z_m = 84.1 * mm;
  double condyle_mediolateral_m = 20.0 * mm;
  double condyle_anteroposterior_m = 10.0 * mm;
  double condyle_vertical_m = 9.0 * mm;
  double condyle_axis_angle_rad = 15.0 * deg;    // long axis turned toward the midline posteriorly
  double condyle_frontal_tilt_rad = 11.0 * deg;  // articular surfaces turned to face medially
  double joint_gap_m = 1.0 * mm;                 // articular surfaces apart at the seat
  double eminence_slope_rad = 30.0 * deg;        // posterior slope, to the occlusal plane
  double eminence_height_m = 7.0 * mm;           // fossa roof above the eminence crest
  double fossa_anteroposterior_radius_m = 9.0 * mm;  // roof curvature across the condyle's axis
  double fossa_mediolateral_radius_m = 30.0 * mm;    // roof curvature along it
  double eminence_crest_radius_m = 5.0 * mm;
  double postglenoid_slope_rad = 45.0 * deg;
  double fossa_margin_m =
      2.5 * mm;  // roof beyond the condyle: medial, lateral, posterior, anterior
  double joint_block_depth_m = 3.0 * mm;

  int lastTooth() const { return teeth_per_jaw == 14 ? 7 : 8; }
};

// Reads a recipe file: every key must be known (a typo is an InputError naming file, key, line).
HumanJawRecipe readHumanJawRecipe(const std::string& yaml_path);

// Overrides the fields of `recipe` given in `map` (any unit variant of each key). Does not call
// map.rejectUnknown(): the map may be part of a scenario with other keys of its own.
void applyHumanJawRecipe(io::YamlMap& map, HumanJawRecipe& recipe);

// Every parameter under its recipe key with the asset's unit (`edge_mm`, `eminence_slope_deg`):
// the resolved recipe of the effective scenario (summary.json, `quern info`).
nlohmann::json humanJawRecipeJson(const HumanJawRecipe& recipe);

// Throws InputError when the parameters cannot make a valid jaw (e.g. a Monson sphere too small
// for the arch, an eminence lower than its own curves); `file` names the source in the message.
void validateHumanJawRecipe(const HumanJawRecipe& recipe, const std::string& file = "");

}  // namespace quern::generators
