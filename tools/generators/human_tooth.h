// Human crowns: the relief of each crown's functional surface about the occlusal (Monson) sphere,
// and the closed crown solid.
//
// Relief: height toward the opposing jaw at crown coordinates (m, d) (human_arch.h: m distal,
// d buccal/labial, both from the footprint centre), metres. A lower crown's surface is
// z = S(x, y) + relief, an upper crown's z = S(x, y) - relief (S: the lower cap of the sphere).
// All reliefs are smooth (C1 or better) so that contact converges under mesh refinement:
// - incisors: a straight incisal edge. Lower: on the labial face (d = bl/2), the lingual surface
//   falling F (1 - exp(-e^2 / 2 sigma^2)) behind it (e = bl/2 - d). Upper: upper_edge_inset inside
//   the labial face, a rounded V: the lingual surface rising at the incisal guidance angle, the
//   labial one at 75 degrees, P(x) = sqrt(x^2 + rho^2) - rho (rho = edge_rounding).
// - canines: one cusp tip, P-shaped slopes: cusp ridges mesially and distally, labial and lingual
//   slopes (upper lingual slope at the canine guidance angle).
// - premolars (2 cusps: buccal, lingual) and molars (upper 4, lower first molar 5, other lower
//   molars 4): Gaussian cusps of height h on a fossa floor at -cusp_height,
//   relief = -cusp_height + sum_k h_k exp(-|(m, d) - c_k|^2 / 2 sigma^2);
// - every crown: rounded margins, drop (1 - e/w)^2 within w of the edge (e: distance to it), on the
//   sides where the crown meets its neighbours or ends (not on the lower incisal edge).
//
// Solid: a heightFieldSolid (tools/generators/heightfield_solid.h) over the rectangle
// [0, md] x [0, bl] of crown parameters, its vertices then carried onto the footprint by the
// bilinear map (vertical walls stay vertical). The first (cells_u + 1)(cells_v + 1) vertices are
// the functional grid, node (i, j) at index i (cells_v + 1) + j, u = i / cells_u, v = j / cells_v.
#pragma once

#include <functional>
#include <vector>

#include "engine/geometry/tri_mesh.h"
#include "tools/generators/human_arch.h"

namespace quern::generators {

enum class ToothKind { kIncisor, kCanine, kPremolar, kMolar };

inline ToothKind toothKind(int number) {
  return number <= 2   ? ToothKind::kIncisor
         : number == 3 ? ToothKind::kCanine
         : number <= 5 ? ToothKind::kPremolar
                       : ToothKind::kMolar;
}

struct Cusp {
  double m, d;  // tip position, crown coordinates, metres
  double height;
};

class CrownRelief {
 public:
  CrownRelief(const HumanJawRecipe& recipe, Jaw jaw, int number, double mesiodistal_m,
              double buccolingual_m);
  double operator()(double m, double d) const;
  const std::vector<Cusp>& cusps() const { return cusps_; }  // posterior crowns only

 private:
  double margin(double e) const;
  Jaw jaw_;
  ToothKind kind_;
  double half_md_, half_bl_;
  double margin_w_, margin_drop_, rho_;
  double floor_, sigma_;              // posterior
  double edge_d_;                     // incisors: edge / canines: tip, crown coordinate d
  double lingual_k_, labial_k_;       // slopes of P on either side of the edge or tip
  double ridge_k_;                    // canine cusp ridges (mesial, distal)
  double fossa_depth_, fossa_sigma_;  // lower incisors
  std::vector<Cusp> cusps_;
};

struct CrownGrid {
  int cells_u = 2;  // along the arch
  int cells_v = 2;  // across it
  double back_spacing_m = 0.0;
};

// The closed crown solid in the template frame: functional surface
// z = sphere_z(x, y) +- relief(m, d) (+ for the lower jaw), back face crown_depth behind it.
TriMesh crownSolid(const CrownFootprint& footprint, Jaw jaw,
                   const std::function<double(double x, double y)>& sphere_z,
                   const CrownRelief& relief, double crown_depth_m, const CrownGrid& grid);

}  // namespace quern::generators
