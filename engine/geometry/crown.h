// A generic crown on a tooth's footprint, for restorations.
//
// The footprint is the convex hull of the tooth's vertices projected on the plane normal to the
// occlusal direction a, shrunk by `inset` (contacts with the neighbours stay the neighbours'). The
// crown is a closed solid: a flat base at the tooth's cervical level, vertical walls, and a domed
// occlusal table whose highest point lies `top_height` above the base and whose rim lies
// `dome_depth` lower (z(r) = top - dome_depth r^2, r the relative radius in the footprint).
#pragma once

#include "engine/geometry/tri_mesh.h"

namespace quern {

struct CrownSettings {
  Vec3 occlusal_dir = Vec3::UnitZ();   // toward the antagonist (unit)
  double inset_m = 0.2e-3;
  double dome_depth_m = 1.0e-3;
  int rings = 12;                      // radial resolution of the occlusal table
  int segments = 48;                   // angular resolution
};

// tooth: the (removed) tooth whose footprint the crown takes. top_height_m: the crown's highest
// point above the tooth's cervical level (its lowest point along occlusal_dir).
TriMesh makeCrown(const TriMesh& tooth, double top_height_m, const CrownSettings& settings = {});

// The original tooth's height along a: highest minus lowest vertex.
double toothHeight(const TriMesh& tooth, const Vec3& occlusal_dir);

}  // namespace quern
