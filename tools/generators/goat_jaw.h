// Parametric goat jaw: the four-part model of Skirbutis et al. 2015 (left and right cheek-tooth
// arches, left and right temporomandibular joints, for the upper and the lower jaw), generated as
// closed meshes. Incisors are omitted, as in the seed: they never meet during mastication.
//
// Frame (the seed's axes): origin midway between the lower joint-surface centres, x anterior,
// y vertical (up, the clench direction), z lateral with +z the animal's right. Metres.
//
// Anatomy encoded (values in GoatJawRecipe, sources in assets/goat/goat_jaw.yaml):
// - six cheek teeth per side (P2-P4, M1-M3) with selenodont crescent enamel ridges;
// - anisognathism: the upper tooth rows lie farther apart than the lower rows, and the upper
//   teeth are wider, so lower and upper teeth overlap only partly at rest (one-sided grinding);
// - the occlusal surfaces lie on a sphere centred below the lower jaw, so the upper molars' cheek
//   (buccal) tubercles are up to about 5 mm lower than the lingual ones;
// - the joint surfaces are comparatively flat patches of a larger sphere centred above the
//   arches and displaced distally (posteriorly);
// - adult size: skull length about 230 mm, cheek-tooth row about 75 mm.
//
// Construction (tools/generators/heightfield_solid.h, goat_jaw_layout.h):
// - each part is one closed height-field block: the functional surface (occlusal or articular;
//   on top for lower parts, underneath for upper ones) on a grid of spacing edge, vertical side
//   walls, and a back face offset from the sphere, meshed back_edge_factor x coarser. The first
//   vertices of each mesh are its functional grid (see heightFieldSolid);
// - occlusal surface = occlusal sphere + relief: Gaussian enamel ridges along one half-ellipse
//   crescent per lobe (premolars 1, molars 2, lower M3 3 lobes), Gaussian interdental grooves
//   between crowns, rounded crown margins. All smooth, so contact converges under refinement;
// - rest pose: the upper and lower arches share one lattice, and the upper arch is lifted by the
//   largest node-wise overlap, so the meshes touch (gap exactly 0 at the highest ridge crossing,
//   nowhere negative). The upper articular patch lies on the joint sphere shrunk by joint_gap,
//   so the articular surfaces are joint_gap apart along every sphere normal;
// - the right side (z > 0) is generated and the left is its exact mirror image.
// Parts: lower_LDA, lower_RDA, lower_LJ, lower_RJ, upper_LDA, upper_RDA, upper_LJ, upper_RJ.
// Landmarks: lower_centre (centre of the lower parts' bounding box, the seed's NC), LJ_head and
// RJ_head (centres of the lower articular patches, NL and NR; their midpoint is the origin),
// occlusal_sphere_centre, joint_sphere_centre, LDA_M1_centre and RDA_M1_centre (lower M1 occlusal
// surface at the row centre line).
#pragma once

#include <string>

#include "tools/generators/generated_part.h"

namespace quern::generators {

struct GoatJawRecipe;  // defined in goat_jaw_recipe.h

GeneratedJaw generateGoatJaw(const GoatJawRecipe& recipe);

}  // namespace quern::generators
