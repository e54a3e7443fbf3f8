// Mass, centre of mass and inertia of a closed solid bounded by a triangle mesh at uniform density.
//
// Integrals over the enclosed volume follow from the divergence theorem applied to each
// tetrahedron (origin, a, b, c); see D. Eberly, "Polyhedral Mass Properties (Revisited)", 2009.
#pragma once

#include "engine/geometry/tri_mesh.h"

namespace quern {

struct MassProperties {
  double mass_kg = 0.0;
  Vec3 p_com_M = Vec3::Zero();      // centre of mass in the mesh's frame M
  Mat3 inertia_com = Mat3::Zero();  // inertia tensor about the centre of mass, mesh frame axes
  double volume_m3 = 0.0;
};

MassProperties massProperties(const TriMesh& closed_mesh, double density_kg_per_m3);
// Sum of bodies given in the same frame.
MassProperties combine(const MassProperties& a, const MassProperties& b);

// Principal axes: R_FP (columns are the principal directions in frame F) and moments, ascending.
struct PrincipalAxes {
  Mat3 R_FP = Mat3::Identity();
  Vec3 moments = Vec3::Zero();
};
PrincipalAxes principalAxes(const Mat3& inertia);

}  // namespace quern
