#include "engine/io/model_bite_plate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.h"
#include "engine/geometry/long_axis.h"
#include "engine/geometry/primitives.h"
#include "engine/motion/tmj_joint.h"

namespace quern::io {

namespace {

constexpr const char* kPlate = "bite_plate";
const Eigen::Vector3i kPlateCells(8, 4, 1);  // the same in the placeholder and the placed box

InputError plateError(const BitePlateSettings& b, const std::string& message) {
  return InputError(b.file, "bite_plate", b.line, message);
}

// A frame whose third axis is n and whose first lies along `across` (the intercondylar axis).
Mat3 plateFrame(const Vec3& n, const Vec3& across) {
  const Vec3 e1 = (across - across.dot(n) * n).normalized();
  Mat3 R;
  R << e1, n.cross(e1), n;
  return R;
}

// The world motion that turns the jaw about the hinge by the opening DOF, from X_WL0.
struct Hinge {
  TmjJoint joint;
  Iso3 X_LW0;
  int rx = -1;
  Iso3 motion(double theta) const {
    std::vector<double> q = joint.restValues();
    q[static_cast<std::size_t>(rx)] = theta;
    return joint.X_WL(q) * X_LW0;
  }
};

// The hinge angle at which the incisor point has dropped by `opening` along `up` (bisection: the
// drop grows with the angle over the joint's range).
double openingAngle(const Hinge& h, const Vec3& p_I, const Vec3& up, double opening,
                    const BitePlateSettings& b) {
  auto drop = [&](double theta) { return up.dot(p_I - h.motion(theta) * p_I); };
  double lo = 0, hi = h.joint.dofs[static_cast<std::size_t>(h.rx)].limits.max;
  if (!(drop(hi) > opening))
    throw plateError(b, "the hinge cannot open the incisor point by the plate's thickness");
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (drop(mid) < opening ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

void addBitePlatePart(const Scenario& s, PartSet& parts) {
  if (!s.bite_plate.present) return;
  Part part;
  part.name = kPlate;
  part.jaw = Jaw::kUpper;
  part.region = kPlate;
  constexpr double kFarAway_m = 10.0;  // clear of everything until the jaw is opened
  part.mesh_W = makeBox(Vec3(0, 0, kFarAway_m), Vec3(0.01, 0.01, kFarAway_m + 0.001), kPlateCells);
  parts.parts.push_back(std::move(part));
}

PairSettings bitePlatePair(const Scenario& s) {
  const BitePlateSettings& b = s.bite_plate;
  PairSettings p;
  p.name = kPlate;
  p.upper = {kPlate};
  p.lower = b.teeth;
  p.law = s.default_law;
  p.mode = ContactMode::kLowerNodes;  // the teeth's nodes on the plate's flat facets
  p.written = {b.file, b.line};
  p.shares_parts = true;  // the teeth stay in their own pair with the upper teeth
  return p;
}

namespace {

// The plate's teeth's vertices where the opened jaw puts them (M after the overlap's shift).
std::vector<Vec3> toothPoints(const PartSet& parts, const std::string& label, const Iso3& M,
                              const Vec3& shift) {
  std::vector<Vec3> points;
  for (const Part& p : parts.parts)
    if (p.jaw == Jaw::kLower && p.region == label)
      for (const Vec3& v : p.mesh_W.vertices) points.push_back(M * (v + shift));
  return points;
}

// The box on the teeth (in W), and each tooth's gap below it, into `placed`.
TriMesh plateBox(const BitePlateSettings& b, const std::vector<std::vector<Vec3>>& teeth,
                 BitePlatePlacement& placed) {
  const Mat3 R = plateFrame(placed.normal_W, b.p_left_condyle_W - b.p_right_condyle_W);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& points : teeth)
    for (const Vec3& v : points) {
      lo = lo.cwiseMin(R.transpose() * v);
      hi = hi.cwiseMax(R.transpose() * v);
    }
  lo.head<2>() -= Vec3::Constant(b.margin_m).head<2>();
  hi.head<2>() += Vec3::Constant(b.margin_m).head<2>();
  lo.z() = hi.z();  // the lower face on the highest point of the teeth
  hi.z() = lo.z() + b.thickness_m;
  for (const auto& points : teeth) {
    double top = -std::numeric_limits<double>::infinity();
    for (const Vec3& v : points) top = std::max(top, placed.normal_W.dot(v));
    placed.gaps_m.push_back(lo.z() - top);
  }
  TriMesh box = makeBox(lo, hi, kPlateCells);
  for (Vec3& v : box.vertices) v = R * v;
  return box;
}

}  // namespace

void openToBitePlate(const Scenario& s, BuiltModel& out) {
  Model& model = out.model;
  out.X_WL_closed = model.lower_body.X_WL0;
  const BitePlateSettings& b = s.bite_plate;
  if (!b.present) return;
  const Vec3 up = model.vertical_W.normalized();
  // The points were given at the imported pose; the overlap's opening moved the jaw down.
  const Vec3 shift = -out.opened_m * up;
  const Iso3 X_WL0 = model.lower_body.X_WL0;
  Hinge h{makeTmjJoint(b.p_left_condyle_W + shift, b.p_right_condyle_W + shift, up, X_WL0),
          X_WL0.inverse()};
  h.rx = h.joint.dofIndex("Rx");
  BitePlatePlacement& placed = out.bite_plate;
  placed.opening_rad = openingAngle(h, b.p_incisor_W + shift, up, b.thickness_m, b);
  const Iso3 M = h.motion(placed.opening_rad);
  model.lower_body.X_WL0 = M * X_WL0;
  model.X_LW0 = model.lower_body.X_WL0.inverse();
  placed.teeth = b.teeth;
  std::vector<std::vector<Vec3>> teeth;
  for (const std::string& label : b.teeth) {
    teeth.push_back(toothPoints(out.parts, label, M, shift));
    if (teeth.back().size() < 4)
      throw plateError(b, "no lower tooth " + label + " in the geometry");
    placed.long_axes_W.push_back(longAxis(teeth.back(), up));
  }
  placed.normal_W = b.orientation == BitePlateSettings::Orientation::kVertical
                        ? up
                        : meanAxis(placed.long_axes_W, up);
  const TriMesh box = plateBox(b, teeth, placed);
  for (Part& p : out.parts.parts)
    if (p.region == kPlate) p.mesh_W = box;
  for (SurfaceModel& sm : model.surfaces) {
    if (sm.pair != kPlate || sm.jaw != Jaw::kUpper) continue;
    const int atom = sm.surface.nodeLabel(0);
    const std::size_t nodes = box.vertexCount(), triangles = box.triangleCount();
    sm.surface = ContactSurface(box, std::vector<double>(nodes, 0.0), std::vector<int>(nodes, atom),
                                std::vector<int>(triangles, atom));
  }
}

}  // namespace quern::io
