// The stroke-type presets drive F1's TMJ through one cycle; the classifier reads their incisor
// paths back as their own types, for chewing on either side. The presets' width over height:
// chopping 0.07, normal, inverted and contralateral 0.33, crossover 0.41, grinding 0.82 (the
// thresholds 0.15 and 0.55 lie well between); their mean closing offset is +-0.57 W (retracing
// below 0.05 W).
#include "engine/motion/stroke_type.h"

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/core/units.h"
#include "tools/generators/f1_landmarks.h"

namespace quern {
namespace {

namespace f1 = generators::f1;
using units::kMillimetre;

TmjJoint f1Joint() {
  return makeTmjJoint(f1::kTmjLeft_mm * kMillimetre, f1::kTmjRight_mm * kMillimetre,
                      f1::kSuperior_W, Iso3::Identity());
}

// The incisor point through one cycle of the curve, 400 phases.
std::vector<Vec3> incisorPath(const MasticationCurveSettings& curve) {
  const TmjJoint joint = f1Joint();
  std::vector<Vec3> path;
  for (int k = 0; k <= 400; ++k)
    path.push_back(joint.X_WL(curveDofValues(joint, curve, k / 400.0)) *
                   (f1::kIncisor_mm * kMillimetre));
  return path;
}

StrokeClassification classify(const std::vector<Vec3>& path,
                              std::optional<ChewingSide> side = std::nullopt) {
  return classifyStroke(path, f1::kLeft_W, f1::kSuperior_W, side);
}

class StrokePresets : public ::testing::TestWithParam<std::tuple<StrokeType, ChewingSide>> {};

TEST_P(StrokePresets, ClassifyAsTheirOwnType) {
  const auto [type, side] = GetParam();
  const std::vector<Vec3> path = incisorPath(strokePreset(type, side));
  const StrokeClassification c = classify(path, side);
  EXPECT_EQ(c.type, type) << strokeTypeName(c.type) << " " << c.reason << ", W " << c.width_m
                          << " H " << c.height_m << " mean D " << c.mean_closing_offset_m;
  EXPECT_EQ(c.working_side, side);
  // Without the chewing side the working side is read off the path; only the contralateral type
  // needs the side to be told.
  if (type != StrokeType::kContralateral) {
    const StrokeClassification blind = classify(path);
    EXPECT_EQ(blind.type, type) << strokeTypeName(blind.type);
    EXPECT_EQ(blind.working_side, side);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllTypes, StrokePresets,
    ::testing::Combine(::testing::Values(StrokeType::kNormal, StrokeType::kChopping,
                                         StrokeType::kGrinding, StrokeType::kInverted,
                                         StrokeType::kContralateral, StrokeType::kCrossover),
                       ::testing::Values(ChewingSide::kLeft, ChewingSide::kRight)));

TEST(StrokeType, PresetsKeepTheCurvesHeight) {
  for (StrokeType t : {StrokeType::kNormal, StrokeType::kGrinding, StrokeType::kCrossover}) {
    const StrokeClassification c = classify(incisorPath(strokePreset(t, ChewingSide::kRight)));
    // 13 degrees about the condyles drop F1's incisor point by 16-18 mm (87 mm away).
    EXPECT_GT(c.height_m, 16 * kMillimetre) << strokeTypeName(t);
    EXPECT_LT(c.height_m, 18 * kMillimetre) << strokeTypeName(t);
  }
  EXPECT_THROW(strokePreset(StrokeType::kIrregular, ChewingSide::kLeft), InputError);
}

// The seed's own curve (no lateral harmonics) opens and closes along one straight segment.
TEST(StrokeType, TheSeedsCurveRetracesOnePath) {
  const StrokeClassification c = classify(incisorPath(MasticationCurveSettings{}));
  EXPECT_EQ(c.type, StrokeType::kIrregular);
  EXPECT_EQ(c.reason, "opening and closing retrace one path");
}

TEST(StrokeType, HandDrawnPaths) {
  std::vector<Vec3> vertical, flat, twice;
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0, drop = 0.015 * std::sin(units::kPi * s);
    vertical.push_back(Vec3(0.0005 * std::sin(2 * units::kPi * s), 0, -drop));
    flat.push_back(Vec3(0.005 * std::sin(units::kPi * s), 0, 0));
    twice.push_back(
        Vec3(0.003 * std::sin(units::kPi * s), 0, -0.015 * std::abs(std::sin(2 * units::kPi * s))));
  }
  EXPECT_EQ(classify(vertical).type, StrokeType::kChopping);
  // A recorded opening: straight down and up, its branches crossing in 0.2 mm of noise.
  std::vector<Vec3> noisy;
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0;
    noisy.push_back(
        Vec3(0.0001 * std::sin(6 * units::kPi * s), 0, -0.04 * std::sin(units::kPi * s)));
  }
  EXPECT_EQ(classify(noisy).type, StrokeType::kChopping);
  EXPECT_EQ(classify(flat).reason, "no opening");
  EXPECT_EQ(classify(twice).reason, "a second stroke inside the cycle");
  std::vector<Vec3> open_only(vertical.begin(), vertical.begin() + 50);
  EXPECT_EQ(classify(open_only).reason, "does not return to occlusion");
}

TEST(StrokeType, NamesRoundTrip) {
  for (int i = 0; i <= static_cast<int>(StrokeType::kIrregular); ++i) {
    const auto t = static_cast<StrokeType>(i);
    EXPECT_EQ(strokeTypeFromName(strokeTypeName(t)), t);
  }
  EXPECT_FALSE(strokeTypeFromName("teardrop"));
}

}  // namespace
}  // namespace quern
