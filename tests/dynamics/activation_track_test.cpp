// Unit tests of engine/dynamics/activation_track.h: on its grid the track is the explicit step's
// recurrence, bit for bit; between grid points it is the exact first-order response, so a trial
// state of an implicit step at any time sees the activation of its own time.
#include "engine/dynamics/activation_track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace quern {
namespace {

constexpr double kDt_s = 1e-5;

Muscle muscleWith(const LoadLaw& excitation) {
  return {{},
          MusclePath({{PathFrame::kWorld, Vec3(0, 0, 0.05)}, {PathFrame::kMandible, Vec3::Zero()}}),
          {},
          {},
          excitation};
}

LoadLaw ramp() {
  LoadLaw u;
  u.kind = LoadLaw::Kind::kRamp;
  u.t0_s = 0.001;
  u.t1_s = 0.004;
  u.v0 = 0.1;
  u.v1 = 0.9;
  return u;
}

// Off at t = 0, fully on just after: a(t) = 1 - exp(-t / tau_act) exactly.
LoadLaw stepOn() {
  LoadLaw u;
  u.kind = LoadLaw::Kind::kConstant;
  u.start_s = 1e-9;
  u.value = 1.0;
  return u;
}

TEST(ActivationTrack, OnItsGridItIsTheExplicitStepsRecurrence) {
  Musculature m;
  m.muscles.push_back(muscleWith(ramp()));
  ActivationTrack track(m, kDt_s);
  const Muscle& mu = m.muscles[0];
  double a = excitationAt(mu.excitation, 0.0);
  for (long k = 0; k <= 600; ++k) {
    if (k > 0) {
      const double t = static_cast<double>(k) * kDt_s;
      a = advanceActivation(mu.activation, a, excitationAt(mu.excitation, t), kDt_s);
    }
    ASSERT_EQ(track.atStep(k)[0], a) << k;  // bitwise: explicit runs keep their golden hashes
    track.release(static_cast<double>(k) * kDt_s);
  }
}

TEST(ActivationTrack, BetweenGridPointsItIsTheExactResponse) {
  Musculature m;
  m.muscles.push_back(muscleWith(stepOn()));
  ActivationTrack track(m, kDt_s);
  const double tau = m.muscles[0].activation.activation_time_s;
  // Times off the grid, as an implicit step's stages fall; rounding only (1e-12 of a unit).
  for (double t : {3.3e-6, 1.2345e-3, 7.77e-3, 0.0250001}) {
    EXPECT_NEAR(track.at(t)[0], 1.0 - std::exp(-t / tau), 1e-12) << t;
    track.release(t);
  }
}

TEST(ActivationTrack, ATrialTimeFollowsARampWithoutTheStepsLag) {
  // Held at the step's start, a 2 ms step's end would see the activation of 2 ms before; the
  // track gives the same value as the grid's own at the step's end.
  Musculature m;
  m.muscles.push_back(muscleWith(ramp()));
  ActivationTrack track(m, kDt_s);
  const double a_start = track.at(0.002)[0];
  const double a_end = track.at(0.004)[0];
  // The ramp raises u by 0.53 over these 2 ms; with tau_act = 10 ms a follows by ~0.1 (0.096),
  // what holding a over the step would miss.
  EXPECT_GT(a_end - a_start, 0.05);
  EXPECT_DOUBLE_EQ(a_end, track.atStep(400)[0]);
}

TEST(ActivationTrack, TimesBeforeTheReleasedOneAreRefused) {
  Musculature m;
  m.muscles.push_back(muscleWith(ramp()));
  ActivationTrack track(m, kDt_s);
  track.release(0.003);
  EXPECT_NO_THROW(track.at(0.003));
  EXPECT_THROW(track.at(0.001), std::logic_error);
}

}  // namespace
}  // namespace quern
