#include "tools/generators/human_arch.h"

#include <algorithm>
#include <cmath>

namespace quern::generators {

namespace {

double logistic(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

// 4-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                               0.8611363115940526};
constexpr double kGaussW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                               0.3478548451374538};

}  // namespace

HumanArch::HumanArch(const HumanJawRecipe& r)
    : theta_inf_(0.5 * units::kPi - r.arch_divergence_rad),
      corner_arc_(r.arch_corner_arc_m),
      corner_length_(r.arch_corner_length_m),
      front_y_(r.arch_front_y_m),
      offset_(r.upper_arch_offset_m),
      g0_(logistic(-r.arch_corner_arc_m / r.arch_corner_length_m)),
      step_(0.25 * HumanJawRecipe::mm) {
  // Tabulate L over more than the longest quadrant (upper arcs map to smaller s).
  double longest = 0.0;
  for (int k = 0; k < 8; ++k)
    longest += std::max(r.lower_mesiodistal_m[k], r.upper_mesiodistal_m[k]);
  const int n = static_cast<int>(std::ceil(1.5 * longest / step_)) + 2;
  table_.reserve(static_cast<std::size_t>(n) + 1);
  table_.emplace_back(0.0, front_y_);
  for (int k = 0; k < n; ++k)
    table_.push_back(table_.back() + integrate(k * step_, (k + 1) * step_));
}

double HumanArch::theta(double s) const {
  return theta_inf_ * (logistic((s - corner_arc_) / corner_length_) - g0_) / (1.0 - g0_);
}

Eigen::Vector2d HumanArch::integrate(double s0, double s1) const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const double half = 0.5 * (s1 - s0);
  const double mid = 0.5 * (s0 + s1);
  for (int i = 0; i < 4; ++i) {
    const double t = theta(mid + half * kGaussX[i]);
    sum += kGaussW[i] * Eigen::Vector2d(std::cos(t), std::sin(t));
  }
  return half * sum;
}

Eigen::Vector2d HumanArch::point(double s) const {
  const double clamped = std::clamp(s, 0.0, step_ * static_cast<double>(table_.size() - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(clamped / step_), table_.size() - 1);
  return table_[k] + integrate(static_cast<double>(k) * step_, clamped);
}

Eigen::Vector2d HumanArch::normal(double s) const {
  const double t = theta(s);
  return {std::sin(t), -std::cos(t)};
}

double HumanArch::lowerParameterOfUpperArc(double upper_arc) const {
  // upperArc is strictly increasing (theta increases with s); bisection to round-off.
  double lo = 0.0, hi = upper_arc;
  for (int i = 0; i < 100 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (upperArc(mid) < upper_arc ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double CrownFootprint::jacobianDeterminant(double u, double v) const {
  const Eigen::Vector2d du =
      (1.0 - v) * (distal_lingual - mesial_lingual) + v * (distal_buccal - mesial_buccal);
  const Eigen::Vector2d dv =
      (1.0 - u) * (mesial_buccal - mesial_lingual) + u * (distal_buccal - distal_lingual);
  return du.x() * dv.y() - du.y() * dv.x();
}

std::vector<ToothPlan> humanLeftCrowns(const HumanJawRecipe& r, const HumanArch& arch) {
  std::vector<ToothPlan> out;
  for (Jaw jaw : {Jaw::kUpper, Jaw::kLower}) {
    const bool upper = jaw == Jaw::kUpper;
    const HumanJawRecipe::Teeth& md = upper ? r.upper_mesiodistal_m : r.lower_mesiodistal_m;
    const HumanJawRecipe::Teeth& bl = upper ? r.upper_buccolingual_m : r.lower_buccolingual_m;
    double arc = 0.0;  // along this jaw's own centre line
    for (int k = 0; k < r.lastTooth(); ++k) {
      // Lower incisors stand with their labial faces flush (the incisal edges in one curve).
      const double flush = !upper && k < 2 ? 0.5 * (bl[0] - bl[k]) : 0.0;
      const double centre = (upper ? r.upper_arch_offset_m : 0.0) + flush;
      const double a0 = arc, a1 = arc + md[k];
      arc = a1;
      const double s0 = upper ? arch.lowerParameterOfUpperArc(a0) : a0;
      const double s1 = upper ? arch.lowerParameterOfUpperArc(a1) : a1;
      ToothPlan t;
      t.jaw = jaw;
      t.number = k + 1;
      CrownFootprint& f = t.footprint;
      f.mesiodistal_m = md[k];
      f.buccolingual_m = bl[k];
      const double in = centre - 0.5 * bl[k], out_ = centre + 0.5 * bl[k];
      f.mesial_lingual = arch.point(s0) + in * arch.normal(s0);
      f.mesial_buccal = arch.point(s0) + out_ * arch.normal(s0);
      f.distal_lingual = arch.point(s1) + in * arch.normal(s1);
      f.distal_buccal = arch.point(s1) + out_ * arch.normal(s1);
      out.push_back(t);
    }
  }
  return out;
}

}  // namespace quern::generators
