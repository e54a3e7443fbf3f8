// Closed primitive solids for tests and closed-form benchmarks. All outward-oriented, metres.
#pragma once

#include "engine/geometry/tri_mesh.h"

namespace quern {

// Axis-aligned box [min, max] with each face split into a regular grid of n[i] x n[j] cells.
TriMesh makeBox(const Vec3& min, const Vec3& max, const Eigen::Vector3i& cells);
// Icosphere: an icosahedron subdivided `levels` times, vertices on the sphere.
TriMesh makeIcosphere(const Vec3& centre, double radius, int levels);
// UV sphere: `rings` latitude bands, `segments` longitude segments.
TriMesh makeUvSphere(const Vec3& centre, double radius, int rings, int segments);
// Thick spherical shell: outer sphere facing out, inner sphere facing in (a closed solid whose
// inner surface is a spherical socket).
TriMesh makeSphericalShell(const Vec3& centre, double inner_radius, double outer_radius,
                           int levels);

}  // namespace quern
