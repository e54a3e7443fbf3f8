// Seeded random geometry for the unit tests: every test draws from its own fixed seed, so a
// failure reproduces exactly.
#pragma once

#include <cmath>
#include <random>

#include "engine/core/types.h"

namespace quern::testing {

class Random {
 public:
  explicit Random(std::uint32_t seed) : engine_(seed) {}

  double uniform(double lo = 0.0, double hi = 1.0) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  double normal(double sigma = 1.0) {
    return std::normal_distribution<double>(0.0, sigma)(engine_);
  }
  int integer(int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(engine_);
  }  // [lo, hi]

  Vec3 inBox(const Vec3& lo, const Vec3& hi) {
    return Vec3(uniform(lo.x(), hi.x()), uniform(lo.y(), hi.y()), uniform(lo.z(), hi.z()));
  }
  // Uniform on the unit sphere (normalised Gaussian).
  Vec3 unitVector() {
    for (;;) {
      const Vec3 g(normal(), normal(), normal());
      const double n = g.norm();
      if (n > 1e-6) return g / n;
    }
  }
  // Uniform in the ball of the given radius.
  Vec3 inBall(double radius) { return radius * std::cbrt(uniform()) * unitVector(); }
  // Uniformly distributed rotation (normalised Gaussian quaternion).
  Mat3 rotation() {
    Quat q(normal(), normal(), normal(), normal());
    q.normalize();
    return q.toRotationMatrix();
  }
  Iso3 transform(double translation_scale) {
    Iso3 X = Iso3::Identity();
    X.linear() = rotation();
    X.translation() = translation_scale * Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    return X;
  }

  std::mt19937& engine() { return engine_; }

 private:
  std::mt19937 engine_;
};

}  // namespace quern::testing
