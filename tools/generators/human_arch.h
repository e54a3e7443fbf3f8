// Where the human teeth lie: the dental arch form and the crown footprints along it.
//
// Template frame (human_jaw_recipe.h), left side (x >= 0), plan view (x, y), metres.
// The lower crowns' centre line L(s) is given by its tangent angle theta(s) along the arc length s
// from the midline (theta = 0: along +x, labial face toward -y):
//   L(s) = (0, arch_front_y) + integral_0^s (cos theta, sin theta) ds.
// Its outward (buccal, labial) normal is n(s) = (sin theta, -cos theta). With theta rising along
// a logistic step (human_jaw_recipe.h) the arch has a flat incisor segment, rounded canine corners
// and straight, diverging posterior segments, like a catenary's; with the recipe's crown widths
// it passes within 1.1 mm of F1's lower crown centroids, where the best parabola-like (hyperbolic)
// arch misses them by up to 2.9 mm. The upper crowns' centre
// line is the parallel curve U(s) = L(s) + D n(s) (D = upper_arch_offset); its arc length is
// s + D theta(s), since d(arc)/ds = 1 + D dtheta/ds and theta(0) = 0.
//
// Each crown occupies its mesio-distal width along its centre line, from the midline on: its
// footprint is the quadrilateral between the normals at its mesial and distal contact points,
// its bucco-lingual width across the line (the lower incisors' labial faces flush with the
// central incisor's, so that their incisal edges form one curve). Neighbouring crowns share the
// normal between them, so footprints of one quadrant never overlap, and the central incisors meet
// at x = 0.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/core/jaw.h"
#include "tools/generators/human_jaw_recipe.h"

namespace quern::generators {

class HumanArch {
 public:
  explicit HumanArch(const HumanJawRecipe& recipe);

  double theta(double s) const;
  Eigen::Vector2d point(double s) const;  // L(s)
  Eigen::Vector2d normal(double s) const;
  // Upper centre line arc length at lower parameter s, and its inverse.
  double upperArc(double s) const { return s + offset_ * theta(s); }
  double lowerParameterOfUpperArc(double upper_arc) const;

 private:
  double theta_inf_, corner_arc_, corner_length_, front_y_, offset_, g0_;
  double step_;                         // table spacing along s
  std::vector<Eigen::Vector2d> table_;  // L at s = k step
  Eigen::Vector2d integrate(double s0, double s1) const;
};

// A crown's plan: the bilinear map of (u, v) in [0, 1]^2, u from mesial to distal, v from lingual
// to buccal, onto the quadrilateral of its corners. Crown coordinates (m, d) = ((u - 1/2) md,
// (v - 1/2) bl) are the distances along and across the arch, measured on the centre line.
struct CrownFootprint {
  Eigen::Vector2d mesial_lingual, distal_lingual, mesial_buccal, distal_buccal;
  double mesiodistal_m = 0.0;
  double buccolingual_m = 0.0;

  Eigen::Vector2d at(double u, double v) const {
    return (1.0 - u) * (1.0 - v) * mesial_lingual + u * (1.0 - v) * distal_lingual +
           (1.0 - u) * v * mesial_buccal + u * v * distal_buccal;
  }
  // det d(x, y) / d(u, v) at (u, v); negative on the left side (u runs distally, v buccally).
  double jacobianDeterminant(double u, double v) const;
};

struct ToothPlan {
  Jaw jaw = Jaw::kLower;
  int number = 1;  // FDI tooth number within the quadrant: 1 central incisor ... 8 third molar
  CrownFootprint footprint;
};

// The left side's crowns (quadrants 2 and 3), recipe.lastTooth() per jaw, mesial first.
std::vector<ToothPlan> humanLeftCrowns(const HumanJawRecipe& recipe, const HumanArch& arch);

}  // namespace quern::generators
