// The muscles' activations as a function of time, for every integrator.
//
// Excitations are laws of time only (activation.h), so the activations are too: they do not
// depend on the jaw's state. The track integrates them on the grid of the explicit reference's
// step dt (time.dt_s), exactly as the explicit step always has,
//   a_0 = u(0),   a_k = u_k + (a_{k-1} - u_k) exp(-dt / tau),   u_k = u(k dt),
// that is the exact solution for the excitation held at u_k over ((k-1) dt, k dt]. Between grid
// points it takes the same exact solution from a_k over the part of the interval gone by, so an
// implicit step's trial state at any time t sees the activation the explicit reference has there
// (not the one of the step's start, which lags a ramp by the step's length).
//
// Grid values are computed once, forward, and kept from the last released time on: the
// implicit integrators' trial times never fall before the accepted state's.
#pragma once

#include <vector>

#include "engine/dynamics/musculature.h"

namespace quern {

class ActivationTrack {
 public:
  ActivationTrack(const Musculature& muscles, double grid_dt_s);

  // The activations at grid point k (explicit step k: t = k dt).
  const std::vector<double>& atStep(long k);
  // The activations at time t >= the last released time.
  std::vector<double> at(double t_s);
  // Grid values before t are no longer needed.
  void release(double t_s);

 private:
  long gridIndex(double t_s) const;
  void extendTo(long k);

  const Musculature& muscles_;
  double dt_s_;
  long first_ = 0;  // the grid index of window_.front()
  std::vector<std::vector<double>> window_;
};

}  // namespace quern
