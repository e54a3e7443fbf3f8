// Strokes of a recording found where the incisor point comes closest to rest between excursions.
#include "engine/motion/stroke_split.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/core/error.h"

namespace quern {
namespace {

constexpr double kMm = units::kMillimetre;

// Back-to-back raised-cosine strokes of 2 s (the shipped recording's shape), each along its own
// direction with its own amplitude, sampled at 50 Hz, with uniform noise of +-noise on every
// coordinate: the strokes meet at t = 2, 4, 6 s, where the point is at rest for an instant.
struct Recording {
  std::vector<double> t_s;
  std::vector<Vec3> p_W;
};

Recording bumps(const std::vector<Vec3>& amplitudes_W, double noise_m) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-noise_m, noise_m);
  Recording r;
  const int samples = static_cast<int>(amplitudes_W.size()) * 100;
  for (int k = 0; k <= samples; ++k) {
    const double t = k / 50.0;
    const std::size_t stroke = std::min(amplitudes_W.size() - 1, static_cast<std::size_t>(t / 2));
    const double s = std::sin(units::kPi * (t - 2.0 * static_cast<double>(stroke)) / 2.0);
    r.t_s.push_back(t);
    r.p_W.push_back(amplitudes_W[stroke] * s * s + Vec3(u(rng), u(rng), u(rng)));
  }
  return r;
}

// Opening 45 mm, protrusion 10 mm, excursions of 8 mm (the shipped recording's sizes) with the
// axiograph's +-0.1 mm noise. Near a joint at t = 2 s the smaller neighbour moves by
// A (pi dt / 2)^2, below the noise's sqrt(3) x 0.1 mm for |dt| < 2/pi sqrt(0.17 / 8) = 0.093 s
// with A = 8 mm: the least distance may fall anywhere in that window, so 0.1 s.
TEST(StrokeSplit, BoundariesAtTheRestsBetweenStrokes) {
  const Recording r = bumps({Vec3(0, -10, -44) * kMm, Vec3(0, -10, -1) * kMm, Vec3(8, 0, -1) * kMm,
                             Vec3(-8, 0, -1) * kMm},
                            0.1 * kMm);
  const std::vector<double> b = strokeBounds(r.t_s, r.p_W);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_DOUBLE_EQ(b.front(), 0.0);
  EXPECT_DOUBLE_EQ(b.back(), 8.0);
  for (int k = 1; k <= 3; ++k) EXPECT_NEAR(b[k], 2.0 * k, 0.1) << "boundary " << k;
}

// A still recording (noise only, ten times under the smallest excursion) is one stroke, and so is
// a single excursion.
TEST(StrokeSplit, NoiseOrOneExcursionIsOneStroke) {
  const Recording still = bumps({Vec3::Zero(), Vec3::Zero()}, 0.1 * kMm);
  EXPECT_EQ(strokeBounds(still.t_s, still.p_W), (std::vector<double>{0.0, 4.0}));
  const Recording one = bumps({Vec3(0, 0, -20) * kMm}, 0.1 * kMm);
  EXPECT_EQ(strokeBounds(one.t_s, one.p_W), (std::vector<double>{0.0, 2.0}));
}

// A spike of one sample over the threshold is not a stroke: it lasts less than min_stroke_s.
TEST(StrokeSplit, ShortSpikesAreNotStrokes) {
  Recording r = bumps({Vec3(0, 0, -20) * kMm, Vec3(0, 0, -20) * kMm}, 0.0);
  r.p_W[100] += Vec3(0, 0, -30) * kMm;  // at t = 2 s, the rest between the strokes
  r.p_W[101] = r.p_W[99];               // the neighbours agree on the rest
  const std::vector<double> b = strokeBounds(r.t_s, r.p_W);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b[1], 2.0, 0.05);
}

TEST(StrokeSplit, OnePointPerTime) {
  EXPECT_THROW(strokeBounds({0.0, 1.0}, {Vec3::Zero()}), InputError);
  EXPECT_TRUE(strokeBounds({}, {}).empty());
}

}  // namespace
}  // namespace quern
