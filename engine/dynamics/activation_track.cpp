#include "engine/dynamics/activation_track.h"

#include <cmath>
#include <stdexcept>

namespace quern {

ActivationTrack::ActivationTrack(const Musculature& muscles, double grid_dt_s)
    : muscles_(muscles), dt_s_(grid_dt_s) {
  std::vector<double> a0;
  for (const Muscle& m : muscles_.muscles) a0.push_back(excitationAt(m.excitation, 0.0));
  window_.push_back(std::move(a0));
}

long ActivationTrack::gridIndex(double t_s) const {
  return static_cast<long>(std::floor(t_s / dt_s_));
}

void ActivationTrack::extendTo(long k) {
  if (k < first_) throw std::logic_error("activation track: time before the released one");
  while (first_ + static_cast<long>(window_.size()) <= k) {
    // The same arithmetic as the explicit step's: t = k dt.
    const double t = static_cast<double>(first_ + static_cast<long>(window_.size())) * dt_s_;
    std::vector<double> next = window_.back();
    for (std::size_t i = 0; i < next.size(); ++i) {
      const Muscle& m = muscles_.muscles[i];
      next[i] = advanceActivation(m.activation, next[i], excitationAt(m.excitation, t), dt_s_);
    }
    window_.push_back(std::move(next));
  }
}

const std::vector<double>& ActivationTrack::atStep(long k) {
  extendTo(k);
  return window_[static_cast<std::size_t>(k - first_)];
}

std::vector<double> ActivationTrack::at(double t_s) {
  const long k = gridIndex(t_s);
  std::vector<double> a = atStep(k);
  const double gone_s = t_s - static_cast<double>(k) * dt_s_;
  if (gone_s <= 0.0) return a;
  const double t_next = static_cast<double>(k + 1) * dt_s_;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Muscle& m = muscles_.muscles[i];
    a[i] = advanceActivation(m.activation, a[i], excitationAt(m.excitation, t_next), gone_s);
  }
  return a;
}

void ActivationTrack::release(double t_s) {
  const long k = gridIndex(t_s);
  if (k <= first_) return;
  extendTo(k);
  window_.erase(window_.begin(), window_.begin() + (k - first_));
  first_ = k;
}

}  // namespace quern
