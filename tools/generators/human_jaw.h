// Parametric human jaw: one closed crown per tooth (FDI T11-T48), the condylar heads and the
// glenoid fossae with their articular eminences, in centric occlusion, as closed meshes.
//
// Frame: that of ../shared/anatomy/human-f1 (x to the subject's left, y posterior, z superior),
// metres; placed so that the original-size jaw's landmarks lie near F1's (lower incisal edges at
// y = -48.3 mm, z = 44.8 mm; condyle tops at z = 84.1 mm). Mandible and maxilla bone are not
// meshed: only the surfaces that meet are.
//
// Anatomy encoded (values in HumanJawRecipe, sources in assets/human/human_jaw.yaml):
// - arch form with a flat incisor segment, rounded canine corners and straight posterior segments
//   (tools/generators/human_arch.h); typical adult crown sizes (Wheeler's Dental Anatomy); the
//   upper arch larger by upper_arch_offset, so the upper incisors overlap the lower ones labially
//   (overbite 2.3 mm, overjet 2.3 mm from the upper incisal edge) and the upper buccal cusps lie
//   outside the lower ones;
// - crowns (tools/generators/human_tooth.h): incisal edges, canine cusps, premolars with buccal
//   and lingual cusps, molars with four cusps (lower first molar five), all smooth;
// - curves of Spee and Wilson: every crown's relief sits on one Monson sphere centred above the
//   arch in the midsagittal plane;
// - centric occlusion (rest pose): each upper crown is seated vertically on the lower dentition,
//   as teeth erupt until they meet their antagonists: premolars and molars until they touch
//   (smallest vertical gap 0, human_occlusion.h), incisors and canines to anterior_clearance;
//   a lower premolar or molar that no upper crown touches then rises until one does;
// - joints (tools/generators/human_joint.h): ellipsoidal condyles, long axes turned toward the
//   midline posteriorly, under a fossa roof continued anteriorly by the eminence's posterior
//   slope (eminence_slope to the occlusal plane through the incisal point and the lower first
//   molars' mesiobuccal cusp tips);
//   the roof is then moved vertically until the closest approach of the two articular meshes is
//   joint_gap, the seat straight above the condyle's top with a vertical common normal;
// - size: the template (the seed's original model, 87 x 117 x 71 mm) is scaled about the midpoint
//   of the condyle-head centres by (width, length, height) / (W0, L0, H0) (human_jaw_recipe.h),
//   the seed's individualisation; the rest pose is then established on the scaled meshes.
// Construction: the left side (x > 0) is generated and the right is its exact mirror image. Each
// crown and each fossa is a height-field solid (tools/generators/heightfield_solid.h) whose first
// vertices are its functional grid; the condyles are closed ellipsoids.
// Parts: upper_T11 ... upper_T18, upper_T21 ... upper_T28, lower_T31 ... lower_T38,
// lower_T41 ... lower_T48 (without the 8s for teeth_per_jaw 14), lower_LJ, lower_RJ, upper_LJ,
// upper_RJ; regions T11 ... T48, LJ, RJ.
// Landmarks: mandible_centre (centre of the mandible's outer dimensions: condyles, incisors,
// menton), LJ_head and RJ_head (condyle-head centres), LJ_seat and RJ_seat (condyle tops),
// incisal_point (between the lower central incisors' edges), bite_point_left and
// bite_point_right (midway between the lower and the upper first molar's occlusal-table
// centres: where a bolus between them is bitten), T36_mesiobuccal_cusp
// and T46_mesiobuccal_cusp (with the incisal point they span the occlusal plane), monson_centre
// (the scaled sphere centre), menton, and T##_centre (each crown's volume centroid).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tools/generators/generated_part.h"

namespace quern::generators {

struct HumanJawRecipe;  // defined in human_jaw_recipe.h

// The template's measured size and the scaling that makes the subject (human_jaw_recipe.h).
struct HumanJawLayout {
  double template_width_m = 0.0;    // W0: outer borders of the condyles
  double template_length_m = 0.0;   // L0: condyles' posterior border to the lower incisors
  double template_height_m = 0.0;   // H0: condyle tops to the menton
  Vec3 fixed_point = Vec3::Zero();  // midpoint of the condyle-head centres (template)
  Vec3 factor = Vec3::Ones();       // (width / W0, length / L0, height / H0)
  Vec3 incisal_point_template = Vec3::Zero();
  Vec3 monson_centre_template = Vec3::Zero();
  // Template occlusal plane (incisal point, lower first molars' mesiobuccal cusp tips) to the
  // x-y plane, rising posteriorly: the eminence slope is laid out from it.
  double occlusal_tilt_rad = 0.0;
  Vec3 apply(const Vec3& p) const { return fixed_point + factor.cwiseProduct(p - fixed_point); }
};

HumanJawLayout humanJawLayout(const HumanJawRecipe& recipe);

// What generation measured and did to reach the rest pose.
struct HumanJawReport {
  HumanJawLayout layout;
  double joint_gap_m = 0.0;    // closest approach of the articular meshes after seating
  double joint_shift_m = 0.0;  // vertical move of the fossae that made it joint_gap
  // Left-side crowns (right: the same): upper ones' vertical seating shift, lower ones' rise.
  std::vector<std::pair<std::string, double>> crown_shifts;
};

PartSet generateHumanJaw(const HumanJawRecipe& recipe);
PartSet generateHumanJaw(const HumanJawRecipe& recipe, HumanJawReport* report);

}  // namespace quern::generators
