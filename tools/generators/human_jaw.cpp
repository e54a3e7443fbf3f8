#include "tools/generators/human_jaw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "engine/geometry/mass_properties.h"
#include "tools/generators/human_arch.h"
#include "tools/generators/human_jaw_recipe.h"
#include "tools/generators/human_joint.h"
#include "tools/generators/human_occlusion.h"
#include "tools/generators/human_tooth.h"

namespace quern::generators {

namespace {

constexpr double kBucket_m = 1.0e-3;  // plan buckets of the rest-pose searches

// FDI label: quadrant 1 upper right, 2 upper left, 3 lower left, 4 lower right.
std::string toothName(Jaw jaw, bool left, int number) {
  const int quadrant = jaw == Jaw::kUpper ? (left ? 2 : 1) : (left ? 3 : 4);
  std::string s(3, 'T');
  s[1] = static_cast<char>('0' + quadrant);
  s[2] = static_cast<char>('0' + number);
  return s;
}

// "<jaw>_<region>" (appended, not "literal" + temporary: GCC 12 warns falsely on that).
std::string partName(Jaw jaw, const std::string& region) {
  std::string s = jawName(jaw);
  s += '_';
  s += region;
  return s;
}

GeneratedPart mirrored(const GeneratedPart& left, std::string name, std::string region) {
  GeneratedPart right{std::move(name), left.jaw, std::move(region), left.mesh_W, true};
  for (Vec3& p : right.mesh_W.vertices) p.x() = -p.x();
  flipOrientation(right.mesh_W);
  return right;
}

Vec3 mirror(Vec3 p) {
  p.x() = -p.x();
  return p;
}

void lift(TriMesh& mesh, double dz) {
  for (Vec3& p : mesh.vertices) p.z() += dz;
}

int cellsFor(double length_m, double edge_m) {
  return std::max(2, static_cast<int>(std::lround(length_m / edge_m)));
}

int evenCellsFor(double length_m, double edge_m) {
  return 2 * std::max(1, static_cast<int>(std::lround(0.5 * length_m / edge_m)));
}

struct Crown {
  ToothPlan plan;
  GeneratedPart part;
  std::size_t functional = 0;
  std::unique_ptr<FacetPlan> surface;
};

double monsonZ(const Vec3& centre, double radius, double x, double y) {
  const double dx = x - centre.x(), dy = y - centre.y();
  return centre.z() - std::sqrt(radius * radius - dx * dx - dy * dy);
}

// The lower left first molar's occlusal-table centre and mesiobuccal cusp tip, template frame,
// before seating.
struct FirstMolar {
  Vec3 centre, mesiobuccal;
};

FirstMolar lowerFirstMolar(const HumanJawRecipe& r, const Vec3& monson_centre) {
  const HumanArch arch(r);
  for (const ToothPlan& t : humanLeftCrowns(r, arch)) {
    if (t.jaw != Jaw::kLower || t.number != 6) continue;
    const CrownFootprint& f = t.footprint;
    const CrownRelief relief(r, Jaw::kLower, 6, f.mesiodistal_m, f.buccolingual_m);
    auto on = [&](double m, double d) {
      const Eigen::Vector2d p = f.at(m / f.mesiodistal_m + 0.5, d / f.buccolingual_m + 0.5);
      return Vec3(p.x(), p.y(),
                  monsonZ(monson_centre, r.monson_radius_m, p.x(), p.y()) + relief(m, d));
    };
    const Cusp& mb = relief.cusps().front();
    return {on(0.0, 0.0), on(mb.m, mb.d)};
  }
  throw std::logic_error("human jaw: no lower first molar");
}

}  // namespace

HumanJawLayout humanJawLayout(const HumanJawRecipe& r) {
  HumanJawLayout l;
  const double R = r.monson_radius_m;
  l.incisal_point_template =
      Vec3(0.0, r.arch_front_y_m - 0.5 * r.lower_buccolingual_m[0], r.incisal_z_m);
  const double dy = l.incisal_point_template.y() - r.monson_centre_y_m;
  l.monson_centre_template =
      Vec3(0.0, r.monson_centre_y_m, r.incisal_z_m + std::sqrt(R * R - dy * dy));
  const JointFrame joint = leftJointFrame(r);
  const Vec3 head = joint.headCentre();
  const double lateral = head.x() + joint.support(Vec3::UnitX());
  const double posterior = head.y() + joint.support(Vec3::UnitY());
  l.template_width_m = 2.0 * lateral;
  l.template_length_m = posterior - l.incisal_point_template.y();
  l.template_height_m = r.condyle_top_z_m - r.menton_z_m;
  l.fixed_point = Vec3(0.0, head.y(), head.z());
  l.factor = Vec3(r.width_m / l.template_width_m, r.length_m / l.template_length_m,
                  r.height_m / l.template_height_m);
  const Vec3 mb = lowerFirstMolar(r, l.monson_centre_template).mesiobuccal;
  const Vec3& inc = l.incisal_point_template;
  l.occlusal_tilt_rad = std::atan2(mb.z() - inc.z(), mb.y() - inc.y());
  return l;
}

PartSet generateHumanJaw(const HumanJawRecipe& recipe) {
  return generateHumanJaw(recipe, nullptr);
}

PartSet generateHumanJaw(const HumanJawRecipe& r, HumanJawReport* report) {
  validateHumanJawRecipe(r);
  const HumanJawLayout layout = humanJawLayout(r);
  const double h = r.edge_m;
  const double back = r.back_edge_factor * h;
  const Vec3 c_m = layout.monson_centre_template;
  const double R = r.monson_radius_m;
  auto sphere = [&c_m, R](double x, double y) { return monsonZ(c_m, R, x, y); };
  auto scaled = [&layout](const Vec3& p) { return layout.apply(p); };
  auto scaledPlan = [&layout](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(layout.factor.x() * p.x(), layout.factor.y() * p.y());
  };

  // 1. Crowns of the left side, template frame, then scaled; the right lower ones mirrored.
  const HumanArch arch(r);
  std::vector<Crown> upper, lower;
  for (const ToothPlan& plan : humanLeftCrowns(r, arch)) {
    const CrownFootprint& f = plan.footprint;
    CrownGrid grid;
    grid.cells_u = cellsFor((scaledPlan(f.at(1.0, 0.5)) - scaledPlan(f.at(0.0, 0.5))).norm(), h);
    grid.cells_v = cellsFor((scaledPlan(f.at(0.5, 1.0)) - scaledPlan(f.at(0.5, 0.0))).norm(), h);
    grid.back_spacing_m = back;
    const CrownRelief relief(r, plan.jaw, plan.number, f.mesiodistal_m, f.buccolingual_m);
    TriMesh mesh = crownSolid(f, plan.jaw, sphere, relief, r.crown_depth_m, grid);
    for (Vec3& p : mesh.vertices) p = scaled(p);
    const std::string region = toothName(plan.jaw, true, plan.number);
    Crown c{plan,
            {partName(plan.jaw, region), plan.jaw, region, std::move(mesh), true},
            static_cast<std::size_t>(grid.cells_u + 1) * static_cast<std::size_t>(grid.cells_v + 1),
            nullptr};
    (plan.jaw == Jaw::kUpper ? upper : lower).push_back(std::move(c));
  }
  const std::size_t n = lower.size();
  for (std::size_t j = 0; j < n; ++j) {
    const std::string region = toothName(Jaw::kLower, false, lower[j].plan.number);
    Crown c{lower[j].plan, mirrored(lower[j].part, partName(Jaw::kLower, region), region),
            lower[j].functional, nullptr};
    lower.push_back(std::move(c));
  }
  for (std::vector<Crown>* set : {&upper, &lower})
    for (Crown& c : *set)
      c.surface = std::make_unique<FacetPlan>(c.part.mesh_W, c.functional, kBucket_m);

  // 2. Centric occlusion. gap[i][j]: upper-left crown i over lower crown j (left, then right).
  // Vertical shifts change vertical gaps by exactly their difference, so the table stays valid.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> gap(upper.size(), std::vector<double>(lower.size(), inf));
  for (std::size_t i = 0; i < upper.size(); ++i)
    for (std::size_t j = 0; j < lower.size(); ++j) {
      const Aabb& a = upper[i].surface->box();
      const Aabb& b = lower[j].surface->box();
      if (a.max.x() < b.min.x() || b.max.x() < a.min.x() || a.max.y() < b.min.y() ||
          b.max.y() < a.min.y())
        continue;
      gap[i][j] = minimumVerticalGap(*lower[j].surface, *upper[i].surface).gap_m;
    }
  std::vector<double> upper_shift(upper.size(), 0.0), lower_raise(n, 0.0);
  for (std::size_t i = 0; i < upper.size(); ++i) {
    const double g = *std::min_element(gap[i].begin(), gap[i].end());
    if (!std::isfinite(g)) continue;
    const bool posterior = toothKind(upper[i].plan.number) == ToothKind::kPremolar ||
                           toothKind(upper[i].plan.number) == ToothKind::kMolar;
    upper_shift[i] = (posterior ? 0.0 : r.anterior_clearance_m) - g;
  }
  for (std::size_t j = 0; j < n; ++j) {
    const ToothKind kind = toothKind(lower[j].plan.number);
    if (kind != ToothKind::kPremolar && kind != ToothKind::kMolar) continue;
    double g = inf;  // against the upper crowns of both sides (the right ones by symmetry)
    for (std::size_t i = 0; i < upper.size(); ++i)
      g = std::min(g, std::min(gap[i][j], gap[i][j + n]) + upper_shift[i]);
    if (std::isfinite(g) && g > 0.0) lower_raise[j] = g;
  }
  for (std::size_t i = 0; i < upper.size(); ++i) lift(upper[i].part.mesh_W, upper_shift[i]);
  for (std::size_t j = 0; j < n; ++j) {
    lift(lower[j].part.mesh_W, lower_raise[j]);
    lift(lower[j + n].part.mesh_W, lower_raise[j]);
  }

  // 3. Joints. The occlusal plane runs through the incisal point and the lower first molars'
  // mesiobuccal cusp tips; its tilt (template, before seating) sets the eminence.
  const FirstMolar m1 = lowerFirstMolar(r, c_m);
  const Vec3& inc = layout.incisal_point_template;
  const double tilt = layout.occlusal_tilt_rad;
  const JointFrame joint = leftJointFrame(r);
  auto scaledLength = [&layout](const Vec3& axis, double length) {
    return layout.factor.cwiseProduct(axis).norm() * length;
  };
  // Designed about a vertical axis, then both parts turned by the frontal tilt, then scaled.
  const Vec3 e_u = joint.R_tilt * joint.e_u, e_t = joint.R_tilt * joint.e_t;
  const Eigen::Vector3i cells(
      evenCellsFor(scaledLength(e_u, 0.5 * units::kPi * joint.semi_axes.x()), h),
      evenCellsFor(scaledLength(e_t, 0.5 * units::kPi * joint.semi_axes.y()), h),
      evenCellsFor(scaledLength(joint.normal(), 0.5 * units::kPi * joint.semi_axes.z()), h));
  TriMesh condyle = ellipsoidSolid(joint, cells);
  tiltJointMesh(joint, condyle);
  for (Vec3& p : condyle.vertices) p = scaled(p);
  const GlenoidSpec glenoid = leftGlenoid(r, joint, tilt);
  const int fu = cellsFor(scaledLength(e_u, 2.0 * glenoid.u_half_m), h);
  const int fv = cellsFor(scaledLength(e_t, glenoid.t_posterior_m + glenoid.t_anterior_m), h);
  TriMesh fossa = glenoidSolid(glenoid, fu, fv, back);
  tiltJointMesh(joint, fossa);
  for (Vec3& p : fossa.vertices) p = scaled(p);
  // Move the roof until the closest approach is joint_gap; along the common normal a vertical
  // shift s changes it by s n_z, so this converges at once (a second pass catches a new pair).
  const FacetPlan condyle_plan(condyle, kBucket_m);
  const std::size_t fossa_functional =
      static_cast<std::size_t>(fu + 1) * static_cast<std::size_t>(fv + 1);
  const FacetPlan fossa_plan(fossa, fossa_functional, kBucket_m);
  // The roof's height over the condyle's pole bounds the closest approach from above; a closer
  // pair lies within that distance in plan too.
  const Vec3 pole = scaled(joint.pole());
  double search = fossa_plan.heightAt(pole.x(), pole.y(), false).value() - pole.z();
  Approach seat;
  double joint_shift = 0.0;
  for (int iteration = 0; iteration < 8; ++iteration) {
    seat = closestApproach(condyle_plan, fossa_plan, search);
    if (std::abs(r.joint_gap_m - seat.distance_m) <= 1e-12) break;  // round-off of 0.1 m
    const Vec3 normal = (seat.on_upper - seat.on_lower).normalized();
    const double dz = (r.joint_gap_m - seat.distance_m) / normal.z();
    lift(fossa, dz);
    search = seat.distance_m + std::abs(dz);  // the same pair, moved, bounds the next one
    joint_shift += dz;
  }

  // 4. Parts: upper right, upper left, lower left, lower right, joints.
  PartSet jaw;
  for (const Crown& c : upper) {
    const std::string region = toothName(Jaw::kUpper, false, c.plan.number);
    jaw.parts.push_back(mirrored(c.part, partName(Jaw::kUpper, region), region));
  }
  for (const Crown& c : upper) jaw.parts.push_back(c.part);
  for (const Crown& c : lower) jaw.parts.push_back(c.part);
  const GeneratedPart lower_lj{"lower_LJ", Jaw::kLower, "LJ", std::move(condyle), true};
  const GeneratedPart upper_lj{"upper_LJ", Jaw::kUpper, "LJ", std::move(fossa), true};
  jaw.parts.push_back(lower_lj);
  jaw.parts.push_back(mirrored(lower_lj, "lower_RJ", "RJ"));
  jaw.parts.push_back(upper_lj);
  jaw.parts.push_back(mirrored(upper_lj, "upper_RJ", "RJ"));

  // 5. Landmarks.
  const Vec3 lj_head = scaled(joint.headCentre());
  const double top_z = boundingBox(lower_lj.mesh_W).max.z();  // the turned condyle's highest node
  const Vec3 menton = scaled(Vec3(0.0, r.menton_y_m, r.menton_z_m));
  const double posterior =
      layout.fixed_point.y() +
      layout.factor.y() * (layout.template_length_m + inc.y() - layout.fixed_point.y());
  const Vec3 incisal = scaled(inc);
  // Bite point: midway between the lower and the upper first molar's occlusal-table centres.
  Vec3 lower_m1 = scaled(m1.centre), mb_cusp = scaled(m1.mesiobuccal), upper_m1 = lower_m1;
  for (std::size_t j = 0; j < n; ++j)
    if (lower[j].plan.number == 6) lower_m1.z() += lower_raise[j], mb_cusp.z() += lower_raise[j];
  for (std::size_t i = 0; i < upper.size(); ++i) {
    if (upper[i].plan.number != 6) continue;
    const CrownFootprint& f = upper[i].plan.footprint;
    const Eigen::Vector2d p = f.at(0.5, 0.5);
    const CrownRelief relief(r, Jaw::kUpper, 6, f.mesiodistal_m, f.buccolingual_m);
    upper_m1 = scaled(Vec3(p.x(), p.y(), sphere(p.x(), p.y()) - relief(0.0, 0.0)));
    upper_m1.z() += upper_shift[i];
  }
  const Vec3 bite = 0.5 * (lower_m1 + upper_m1);
  jaw.landmarks = {
      {"mandible_centre", Vec3(0.0, 0.5 * (posterior + incisal.y()), 0.5 * (top_z + menton.z()))},
      {"LJ_head", lj_head},
      {"RJ_head", mirror(lj_head)},
      {"LJ_seat", seat.on_lower},
      {"RJ_seat", mirror(seat.on_lower)},
      {"incisal_point", incisal},
      {"bite_point_left", bite},
      {"bite_point_right", mirror(bite)},
      {"T36_mesiobuccal_cusp", mb_cusp},
      {"T46_mesiobuccal_cusp", mirror(mb_cusp)},
      {"monson_centre", scaled(c_m)},
      {"menton", menton},
  };
  for (const GeneratedPart& p : jaw.parts)
    if (p.region.size() == 3 && p.region[0] == 'T')
      jaw.landmarks.push_back({p.region + "_centre", massProperties(p.mesh_W, 1.0).p_com_M});
  jaw.template_to_W = Eigen::Translation3d(layout.fixed_point) * Eigen::Scaling(layout.factor) *
                      Eigen::Translation3d(-layout.fixed_point);

  if (report) {
    report->layout = layout;
    report->joint_gap_m = seat.distance_m;
    report->joint_shift_m = joint_shift;
    report->crown_shifts.clear();
    for (std::size_t i = 0; i < upper.size(); ++i)
      report->crown_shifts.push_back({upper[i].part.region, upper_shift[i]});
    for (std::size_t j = 0; j < n; ++j)
      report->crown_shifts.push_back({lower[j].part.region, lower_raise[j]});
  }
  return jaw;
}

}  // namespace quern::generators
