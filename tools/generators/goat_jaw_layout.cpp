#include "tools/generators/goat_jaw_layout.h"

#include <cmath>

namespace quern::generators {

namespace {

double lowerRowLength(const GoatJawRecipe& r) {
  double s = 0.0;
  for (double t : r.lower_tooth_lengths_m) s += t;
  return s;
}

}  // namespace

double goatRowOffsetZ(const GoatJawRecipe& r, double x_m) {
  const double x_ref = r.row_distal_x_m + 0.5 * lowerRowLength(r);
  return (x_ref - x_m) * std::tan(r.row_divergence_rad);
}

CheekRow goatCheekRow(const GoatJawRecipe& r, Jaw jaw) {
  static const char* const kNames[6] = {"P2", "P3", "P4", "M1", "M2", "M3"};
  const bool lower = jaw == Jaw::kLower;
  const GoatJawRecipe::Teeth& lengths = lower ? r.lower_tooth_lengths_m : r.upper_tooth_lengths_m;
  CheekRow row;
  row.centre_v_m = lower ? r.lower_row_z_m : r.upper_row_z_m;
  row.width_m = lower ? r.lower_tooth_width_m : r.upper_tooth_width_m;
  row.distal_x_m = r.row_distal_x_m;

  // Walk from the distal end of M3 forward; store mesial first.
  std::vector<CheekTooth> distal_first;
  double x = r.row_distal_x_m;
  for (int k = 5; k >= 0; --k) {
    CheekTooth t;
    t.name = kNames[k];
    t.distal_x_m = x;
    t.mesial_x_m = x + lengths[k];
    std::vector<double> weights;
    if (k < 3)
      weights = {1.0};  // premolar: one crescent
    else if (k == 5 && lower)
      weights = {r.m3_third_lobe_fraction, 1.0, 1.0};  // hypoconulid distal
    else
      weights = {1.0, 1.0};  // molar: two crescents
    double total = 0.0;
    for (double w : weights) total += w;
    double b = t.distal_x_m;
    t.lobe_bounds_x_m.push_back(b);
    for (double w : weights) {
      b += lengths[k] * w / total;
      t.lobe_bounds_x_m.push_back(b);
    }
    t.lobe_bounds_x_m.back() = t.mesial_x_m;
    x = t.mesial_x_m;
    distal_first.push_back(t);
  }
  row.mesial_x_m = x;
  row.teeth.assign(distal_first.rbegin(), distal_first.rend());
  return row;
}

}  // namespace quern::generators
