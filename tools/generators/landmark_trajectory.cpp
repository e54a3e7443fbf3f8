#include "tools/generators/landmark_trajectory.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "engine/core/units.h"
#include "engine/motion/tmj_joint.h"
#include "tools/generators/f1_landmarks.h"

namespace quern::generators {

namespace {

using units::kDegree;
using units::kMillimetre;

// Uniform in [-1, 1) from the engine's 32 bits (std::uniform_real_distribution is not specified
// bit for bit across standard libraries).
double symmetricUnit(std::mt19937& engine) {
  return 2.0 * (static_cast<double>(engine()) / 4294967296.0) - 1.0;
}

// The DOF values (Tz, Ry, Rx) at time t.
std::vector<double> strokeValues(const LandmarkMotionRecipe& r, double t) {
  const int stroke = std::min(3, static_cast<int>(t / r.stroke_s));
  const double tau = t - stroke * r.stroke_s;
  const double s = std::sin(units::kPi * tau / r.stroke_s);
  const double b = s * s;
  switch (stroke) {
    case 0:
      return {r.opening_slide_mm * kMillimetre * b, 0.0, r.opening_deg * kDegree * b};
    case 1:
      return {r.protrusion_mm * kMillimetre * b, 0.0, r.guidance_deg * kDegree * b};
    case 2:
      return {0.0, -r.lateral_deg * kDegree * b, r.guidance_deg * kDegree * b};
    default:
      return {0.0, r.lateral_deg * kDegree * b, r.guidance_deg * kDegree * b};
  }
}

BiteForkRegistration f1Fork(const LandmarkMotionRecipe& r) {
  BiteForkRegistration fork;
  fork.X_WF.linear().col(0) = -Vec3::UnitY();  // anterior
  fork.X_WF.linear().col(1) = f1::kSuperior_W;
  fork.X_WF.linear().col(2) = -Vec3::UnitY().cross(f1::kSuperior_W);
  fork.X_WF.translation() = r.fork_origin_mm * kMillimetre;
  return fork;  // superior_F = +y, posterior_F = -x: the defaults
}

}  // namespace

GeneratedLandmarkMotion generateF1LandmarkMotion(const LandmarkMotionRecipe& r) {
  GeneratedLandmarkMotion out;
  TmjSettings tmj;
  tmj.condylar_inclination_rad = f1::kCondylarInclination_deg * kDegree;
  tmj.rx.max = tmj.rx.comfort_max = r.opening_deg * kDegree;  // the recipe's own range, unclamped
  tmj.ry.min = tmj.ry.comfort_min = -r.lateral_deg * kDegree;
  tmj.ry.max = tmj.ry.comfort_max = r.lateral_deg * kDegree;
  tmj.tz.max = tmj.tz.comfort_max = std::max(r.opening_slide_mm, r.protrusion_mm) * kMillimetre;
  const TmjJoint joint = makeTmjJoint(f1::kTmjLeft_mm * kMillimetre, f1::kTmjRight_mm * kMillimetre,
                                      f1::kSuperior_W, Iso3::Identity(), tmj);
  out.fork = f1Fork(r);
  out.p_L = {f1::kIncisor_mm * kMillimetre, f1::kTmjLeft_mm * kMillimetre,
             f1::kTmjRight_mm * kMillimetre};
  LandmarkTrajectory& rec = out.recording;
  rec.file = "generated F1 landmark motion";
  rec.names = {"incisor", "tmj_left", "tmj_right"};
  const Iso3 X_RW = recorderFrame(out.fork).inverse();
  std::mt19937 engine(r.seed);
  const int samples = static_cast<int>(std::lround(4 * r.stroke_s * r.sample_rate_Hz)) + 1;
  for (int k = 0; k < samples; ++k) {
    const double t = k / r.sample_rate_Hz;
    const Iso3 X_WL = joint.X_WL(strokeValues(r, t));
    out.X_WL.push_back(X_WL);
    rec.t_s.push_back(t);
    rec.line.push_back(-1);
    for (const Vec3& p : out.p_L) {
      Vec3 noise;
      for (int a = 0; a < 3; ++a) noise[a] = r.noise_mm * kMillimetre * symmetricUnit(engine);
      rec.p_R.push_back(X_RW * (X_WL * p) + noise);
    }
  }
  return out;
}

std::vector<std::string> landmarkMotionComments(const LandmarkMotionRecipe& r) {
  char fork[160], noise[160];
  std::snprintf(fork, sizeof fork,
                "registration: bite fork origin (%.1f, %.1f, %.1f) mm in F1, x anterior, y "
                "superior; recorder frame = fork frame + 40 mm superior + 142 mm posterior",
                r.fork_origin_mm.x(), r.fork_origin_mm.y(), r.fork_origin_mm.z());
  std::snprintf(noise, sizeof noise,
                "noise: uniform +-%.2f mm per coordinate (seed %u); %.0f Hz; strokes of %.1f s: "
                "opening %.0f deg, protrusion %.0f mm, right and left %.0f deg",
                r.noise_mm, static_cast<unsigned>(r.seed), r.sample_rate_Hz, r.stroke_s,
                r.opening_deg, r.protrusion_mm, r.lateral_deg);
  return {"Quern sample axiograph recording for F1 (tools/generators/landmark_trajectory.h)",
          "landmarks: F1 lower incisor point, left and right TMJ reference points", fork, noise};
}

}  // namespace quern::generators
