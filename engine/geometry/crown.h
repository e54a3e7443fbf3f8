// A generic crown on a tooth's footprint, for restorations.
//
// The footprint is the convex hull of the tooth's vertices projected on the plane normal to the
// occlusal direction a, eroded by `inset` (every edge moved inward by it, so contacts with the
// neighbours stay the neighbours'); the rim follows that eroded polygon exactly. The
// crown is a closed solid: a flat base at the tooth's cervical level, vertical walls, and an
// occlusal table with a central fossa: its rim (the cusp ridges) lies `top_height` above the base
// and its centre `fossa_depth` lower, z(r) = top - fossa_depth (1 - r^2) for the relative radius r
// in the footprint, so that the antagonist's supporting cusp finds a fossa, as in a natural molar.
#pragma once

#include "engine/geometry/tri_mesh.h"

namespace quern {

struct CrownSettings {
  Vec3 occlusal_dir = Vec3::UnitZ();  // toward the antagonist (unit)
  double inset_m = 0.2e-3;
  double fossa_depth_m = 1.5e-3;
  // Resolution of the occlusal table: node spacing about `edge_m` (0: the tooth's median edge,
  // so that a per-node contact law sees the crown as it saw the tooth).
  double edge_m = 0;
  // Explicit resolution, overriding edge_m when positive: rings of the occlusal table (>= 2) and
  // vertices per ring (>= 12).
  int rings = 0;
  int segments = 0;
};

// tooth: the (removed) tooth whose footprint the crown takes. top_height_m: the crown's rim above
// the tooth's cervical level (its lowest point along occlusal_dir).
TriMesh makeCrown(const TriMesh& tooth, double top_height_m, const CrownSettings& settings = {});

// The original tooth's height along a: highest minus lowest vertex.
double toothHeight(const TriMesh& tooth, const Vec3& occlusal_dir);

}  // namespace quern
