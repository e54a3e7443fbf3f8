// Human temporomandibular joint: the condylar head (an ellipsoid) and the glenoid fossa with its
// articular eminence (a roof over the condyle), left side, template frame, metres.
//
// Joint frame of the left condyle: e_u along its long axis toward the lateral pole, turned by
// condyle_axis_angle so that the lateral pole lies anterior of the medial one (the long axes meet
// behind the condyles); e_t across the axis, anteriorly and medially (e_t = e_u x e_z); e_z up.
// The condyle is the ellipsoid of semi-axes (ml/2 along e_u, ap/2 along e_t, vertical/2) about the
// head centre, its top (the pole) at condyle_top_z.
//
// The roof is a downward-facing height field over a rectangle in (u, t) about the seat, the point
// straight above the pole: z = z_seat + h(t) + k(u) with
//   k(u) = sqrt(R_ml^2 - u^2) - R_ml                                   (along the axis)
//   h(t): the fossa, a circle of radius R_f through the seat (h = 0, slope 0), continued
//   anteriorly by a straight posterior slope of the eminence at angle theta_t down to a circle of
//   radius R_e whose lowest point is the crest, eminence_height below the seat; posteriorly by a
//   straight postglenoid slope. C1 everywhere. theta_t is chosen so that the sagittal section
//   (along -y) of the tilted roof (below) falls at eminence_slope + the occlusal plane's tilt to
//   the horizontal, i.e. at eminence_slope to the occlusal plane; without frontal tilt
//   tan theta_t = tan(slope + tilt) / cos(axis angle).
// Both surfaces have their tops straight above the same point, with horizontal tangent planes
// there, so their common normal at the seat is e_z; moving the condyle anteriorly (+t) closes the
// gap, so it must descend along the eminence.
//
// Frontal tilt: the joint so designed (condyle and roof block together) is then turned rigidly by
// condyle_frontal_tilt about the antero-posterior axis through the pole, the superior surfaces
// toward the midline (-x on the left), as F1's condyles face: the seat, the joint gap and the
// common normal (now e_n, tilted by that angle) turn with it, so the two joints' normals converge
// above the jaw and the articular surfaces lie near a sphere centred there. The recipe's head
// centre and condyle top are those of the turned condyle (its centre and highest point); the
// designed frame is placed so that it lands there. The sagittal section of the turned roof is
// steeper than the designed one's; theta_t allows for it (leftGlenoid).
#pragma once

#include <Eigen/Core>

#include "engine/geometry/tri_mesh.h"
#include "tools/generators/human_jaw_recipe.h"

namespace quern::generators {

class EminenceProfile {
 public:
  EminenceProfile(double fossa_radius_m, double slope_rad, double eminence_height_m,
                  double crest_radius_m, double postglenoid_slope_rad);
  double operator()(double t) const;  // height below the seat at t anterior of it (<= 0)
  double crestT() const { return t_c_; }
  // False when the eminence is too low for its own curves (no straight slope left).
  bool valid() const { return t_b_ > t_a_; }

 private:
  double r_f_, tan_, r_e_, tan_p_;
  double t_a_, h_a_, t_b_, t_c_, h_c_, t_p_, h_p_;
};

// The designed joint (e_z vertical) and its frontal tilt about the pole.
struct JointFrame {
  Vec3 centre;  // condyle head centre, designed
  Vec3 e_u, e_t, e_z;
  Vec3 semi_axes;                  // along e_u, e_t, e_z
  Mat3 R_tilt = Mat3::Identity();  // the frontal tilt: a rotation about the y axis
  Vec3 pole() const { return centre + semi_axes.z() * e_z; }
  // A designed point turned about the antero-posterior axis through the pole.
  Vec3 tilted(const Vec3& p) const { return pole() + R_tilt * (p - pole()); }
  Vec3 headCentre() const { return tilted(centre); }
  Vec3 normal() const { return R_tilt * e_z; }  // e_n: the articular surfaces' normal at the pole
  // Extent of the turned condyle from its head centre along the unit vector d.
  double support(const Vec3& d) const;
};

JointFrame leftJointFrame(const HumanJawRecipe& recipe);

// Closed ellipsoid about frame.centre with the frame's semi-axes: a cube's faces (cells per axis,
// even, so the pole is a vertex) pushed onto the ellipsoid at equal angles; designed, not tilted.
TriMesh ellipsoidSolid(const JointFrame& frame, const Eigen::Vector3i& cells);

// Turns a designed joint mesh (condyle or roof block) by the frame's frontal tilt.
void tiltJointMesh(const JointFrame& frame, TriMesh& mesh);

struct GlenoidSpec {
  JointFrame frame;
  EminenceProfile profile;
  double mediolateral_radius_m;
  double seat_z_m;                               // roof height straight above the pole
  double u_half_m, t_posterior_m, t_anterior_m;  // footprint in (u, t) about the seat
  double block_depth_m;
  double roofZ(double x, double y) const;
};

GlenoidSpec leftGlenoid(const HumanJawRecipe& recipe, const JointFrame& frame,
                        double occlusal_tilt_rad);

// The closed roof block, designed (not tilted); its first (cells_u + 1)(cells_v + 1) vertices are
// the articular grid.
TriMesh glenoidSolid(const GlenoidSpec& spec, int cells_u, int cells_v, double back_spacing_m);

}  // namespace quern::generators
