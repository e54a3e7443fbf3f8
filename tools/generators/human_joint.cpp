#include "tools/generators/human_joint.h"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/geometry/primitives.h"
#include "tools/generators/heightfield_solid.h"

namespace quern::generators {

EminenceProfile::EminenceProfile(double r_f, double slope, double height, double r_e,
                                 double postglenoid)
    : r_f_(r_f), tan_(std::tan(slope)), r_e_(r_e), tan_p_(std::tan(postglenoid)) {
  t_a_ = r_f * std::sin(slope);
  h_a_ = -r_f * (1.0 - std::cos(slope));
  const double straight = (height - (r_f + r_e) * (1.0 - std::cos(slope))) / tan_;
  t_b_ = t_a_ + straight;
  t_c_ = t_b_ + r_e * std::sin(slope);
  h_c_ = -height;
  t_p_ = -r_f * std::sin(postglenoid);
  h_p_ = -r_f * (1.0 - std::cos(postglenoid));
}

double EminenceProfile::operator()(double t) const {
  if (t < t_p_) return h_p_ - (t_p_ - t) * tan_p_;
  if (t <= t_a_) return std::sqrt(r_f_ * r_f_ - t * t) - r_f_;
  if (t <= t_b_) return h_a_ - (t - t_a_) * tan_;
  const double dt = std::min(std::abs(t - t_c_), r_e_);
  return h_c_ + r_e_ - std::sqrt(r_e_ * r_e_ - dt * dt);
}

double JointFrame::support(const Vec3& d) const {
  const Vec3 along(semi_axes.x() * (R_tilt * e_u).dot(d), semi_axes.y() * (R_tilt * e_t).dot(d),
                   semi_axes.z() * (R_tilt * e_z).dot(d));
  return along.norm();
}

JointFrame leftJointFrame(const HumanJawRecipe& r) {
  JointFrame f;
  const double a = r.condyle_axis_angle_rad;
  f.e_u = Vec3(std::cos(a), -std::sin(a), 0.0);   // toward the lateral pole, anteriorly
  f.e_t = Vec3(-std::sin(a), -std::cos(a), 0.0);  // anteriorly and medially
  f.e_z = Vec3::UnitZ();
  f.semi_axes =
      0.5 * Vec3(r.condyle_mediolateral_m, r.condyle_anteroposterior_m, r.condyle_vertical_m);
  // About +y a negative angle turns e_z toward -x, the midline of the left side.
  f.R_tilt = Eigen::AngleAxisd(-r.condyle_frontal_tilt_rad, Vec3::UnitY()).toRotationMatrix();
  // The turned condyle's centre at the recipe's (x, y), its highest point at condyle_top_z; the
  // designed centre lies straight below the pole, which the tilt leaves in place.
  const Vec3 head(r.condyle_centre_x_m, r.condyle_centre_y_m,
                  r.condyle_top_z_m - f.support(Vec3::UnitZ()));
  const Vec3 pole = head + f.semi_axes.z() * (f.R_tilt * f.e_z);
  f.centre = pole - f.semi_axes.z() * f.e_z;
  return f;
}

TriMesh ellipsoidSolid(const JointFrame& f, const Eigen::Vector3i& cells) {
  TriMesh mesh = makeBox(Vec3::Constant(-1.0), Vec3::Constant(1.0), cells);
  // (e_u, e_t, e_z) is left-handed (e_t = -(e_z x e_u)); use e_v = -e_t so the map keeps the
  // box's outward winding.
  const Vec3 e_v = -f.e_t;
  for (Vec3& p : mesh.vertices) {
    const Vec3 w(std::tan(0.25 * units::kPi * p.x()), std::tan(0.25 * units::kPi * p.y()),
                 std::tan(0.25 * units::kPi * p.z()));
    const Vec3 s = w.normalized();
    p = f.centre + f.semi_axes.x() * s.x() * f.e_u + f.semi_axes.y() * s.y() * e_v +
        f.semi_axes.z() * s.z() * f.e_z;
  }
  return mesh;
}

void tiltJointMesh(const JointFrame& f, TriMesh& mesh) {
  for (Vec3& p : mesh.vertices) p = f.tilted(p);  // a rotation keeps the winding
}

double GlenoidSpec::roofZ(double x, double y) const {
  const Vec3 d(x - frame.centre.x(), y - frame.centre.y(), 0.0);
  const double u = d.dot(frame.e_u), t = d.dot(frame.e_t);
  const double r = mediolateral_radius_m;
  return seat_z_m + profile(t) + std::sqrt(r * r - u * u) - r;
}

GlenoidSpec leftGlenoid(const HumanJawRecipe& r, const JointFrame& frame, double tilt) {
  // The sagittal section runs along -y, at angle a to e_t, and the frontal tilt phi then turns the
  // roof (slopes p_x, p_y) to the sagittal slope p_y / (cos phi - p_x sin phi). With p_x = T sin a,
  // p_y = T cos a on the straight slope (T = tan theta_t), that is tan(slope + tilt) when
  //   T = tan(slope + tilt) cos phi / (cos a + tan(slope + tilt) sin a sin phi).
  const double a = r.condyle_axis_angle_rad, phi = r.condyle_frontal_tilt_rad;
  const double sagittal = std::tan(r.eminence_slope_rad + tilt);
  const double slope_t =
      std::atan(sagittal * std::cos(phi) / (std::cos(a) + sagittal * std::sin(a) * std::sin(phi)));
  GlenoidSpec g{frame,
                EminenceProfile(r.fossa_anteroposterior_radius_m, slope_t, r.eminence_height_m,
                                r.eminence_crest_radius_m, r.postglenoid_slope_rad),
                r.fossa_mediolateral_radius_m,
                frame.pole().z() + r.joint_gap_m,
                frame.semi_axes.x() + r.fossa_margin_m,
                frame.semi_axes.y() + r.fossa_margin_m,
                0.0,
                r.joint_block_depth_m};
  g.t_anterior_m = g.profile.crestT() + r.fossa_margin_m;
  return g;
}

TriMesh glenoidSolid(const GlenoidSpec& g, int cells_u, int cells_v, double back_spacing) {
  // Height-field coordinates (X, Z) = (x, y); built facing -"y" and then y <-> z swapped.
  const Vec3 o = g.frame.centre - g.u_half_m * g.frame.e_u - g.t_posterior_m * g.frame.e_t;
  HeightFieldSolidSpec s;
  s.origin_xz = Eigen::Vector2d(o.x(), o.y());
  const Vec3 eu = 2.0 * g.u_half_m * g.frame.e_u;
  const Vec3 ev = (g.t_posterior_m + g.t_anterior_m) * g.frame.e_t;
  s.edge_u_xz = Eigen::Vector2d(eu.x(), eu.y());
  s.edge_v_xz = Eigen::Vector2d(ev.x(), ev.y());
  s.cells_u = cells_u;
  s.cells_v = cells_v;
  s.back_spacing_m = back_spacing;
  s.facing = HeightFieldSolidSpec::Facing::kDown;
  s.surface_y = [&g](double x, double y) { return g.roofZ(x, y); };
  s.back_y = [&g](double x, double y) { return g.roofZ(x, y) + g.block_depth_m; };
  TriMesh mesh = heightFieldSolid(s);
  for (Vec3& v : mesh.vertices) v = Vec3(v.x(), v.z(), v.y());
  flipOrientation(mesh);  // swapping two axes is a reflection
  return mesh;
}

}  // namespace quern::generators
