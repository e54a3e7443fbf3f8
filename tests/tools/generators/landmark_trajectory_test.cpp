// The sample axiograph recording: the shipped file is the generator's output; read back and
// registered, it gives back the generated motion within the noise; mirrored, it is rejected.
#include "tools/generators/landmark_trajectory.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/io/landmark_trajectory_file.h"
#include "tests/support/temp_dir.h"
#include "tools/generators/f1_landmarks.h"

namespace quern {
namespace {

namespace f1 = generators::f1;
using units::kMillimetre;
const std::string kShipped =
    std::string(QUERN_SOURCE_DIR) + "/scenarios/data/human_f1_landmarks.csv";

std::string generatedText(const generators::GeneratedLandmarkMotion& g,
                          const generators::LandmarkMotionRecipe& recipe,
                          const testing::TempDir& dir) {
  const std::string file = dir.file("generated.csv");
  io::writeLandmarkTrajectory(file, g.recording, generators::landmarkMotionComments(recipe));
  return testing::readFile(file);
}

// Rerun with QUERN_UPDATE_GOLDEN=1 after a deliberate change of the generator.
TEST(LandmarkTrajectoryGenerator, ShippedFileIsTheGeneratorsOutput) {
  const generators::LandmarkMotionRecipe recipe;
  const auto g = generators::generateF1LandmarkMotion(recipe);
  testing::TempDir dir;
  const std::string text = generatedText(g, recipe, dir);
  if (std::getenv("QUERN_UPDATE_GOLDEN")) {
    std::filesystem::copy_file(dir.file("generated.csv"), kShipped,
                               std::filesystem::copy_options::overwrite_existing);
  }
  EXPECT_EQ(testing::readFile(kShipped), text);
}

// The rigid fit projects the noise n (9 coordinates) onto the 6 motions a rigid body has: a
// landmark's recovered position errs by the projection, whose norm is at most |n| (three
// landmarks, each coordinate within 0.1 mm: |n| <= 0.1 mm sqrt(9) = 0.3 mm). Uniform noise has an
// rms of 0.1 / sqrt(3) mm per coordinate, so the projection's rms per landmark is
// 0.1 mm sqrt(6/9) = 0.082 mm: the test asks for 0.1 mm.
TEST(LandmarkTrajectoryGenerator, RecoversTheMotionWithinTheNoise) {
  const auto g = generators::generateF1LandmarkMotion();
  const RecordedMotion m = solveRecordedMotion(io::readLandmarkTrajectory(kShipped),
                                               recorderFrame(g.fork), g.p_L, Iso3::Identity());
  ASSERT_EQ(m.samples.size(), g.X_WL.size());
  EXPECT_EQ(m.rejected, 0);
  const std::vector<Vec3> points = {f1::kIncisor_mm * kMillimetre, f1::kTmjLeft_mm * kMillimetre,
                                    f1::kTmjRight_mm * kMillimetre, f1::kBiteLeft_mm * kMillimetre};
  double worst = 0, sum = 0;
  int count = 0;
  for (std::size_t k = 0; k < g.X_WL.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) {
      const double e = (m.samples[k].X_WL * points[i] - g.X_WL[k] * points[i]).norm();
      worst = std::max(worst, e), sum += e * e, ++count;
    }
  EXPECT_LT(worst, 0.3 * kMillimetre);
  EXPECT_LT(std::sqrt(sum / count), 0.1 * kMillimetre);
  // A point inside the triangle (the left bite point) errs no more than the landmarks do.
  double bite = 0;
  for (std::size_t k = 0; k < g.X_WL.size(); ++k)
    bite = std::max(bite, (m.samples[k].X_WL * points[3] - g.X_WL[k] * points[3]).norm());
  EXPECT_LT(bite, 0.3 * kMillimetre);
}

// The motions the seed recorded: a wide opening, a protrusion, excursions to both sides.
TEST(LandmarkTrajectoryGenerator, HoldsOpeningProtrusionAndBothExcursions) {
  const auto g = generators::generateF1LandmarkMotion();
  const Vec3 incisor = f1::kIncisor_mm * kMillimetre, condyle = f1::kTmjLeft_mm * kMillimetre;
  double lowest = 0, most_anterior = 0, left = 0, right = 0, condyle_forward = 0;
  for (const Iso3& X : g.X_WL) {
    const Vec3 d = X * incisor - incisor;
    lowest = std::min(lowest, d.z()), most_anterior = std::min(most_anterior, d.y());
    left = std::max(left, d.x()), right = std::min(right, d.x());
    condyle_forward = std::max(condyle_forward, -(X * condyle - condyle).y());
  }
  EXPECT_LT(lowest, -40 * kMillimetre);  // the widest opening
  // Protrusion: the condyles 10 mm down F1's 40-degree path (7.66 mm forward), the incisors
  // 6.3 mm (the 2-degree opening of the guidance takes 1.4 mm back).
  EXPECT_NEAR(condyle_forward, 10 * kMillimetre * std::cos(40 * units::kDegree), 1e-6);
  EXPECT_LT(most_anterior, -6 * kMillimetre);
  EXPECT_GT(left, 7 * kMillimetre);  // 6 degrees at 78 mm in front of the condyles: 8.2 mm
  EXPECT_LT(right, -7 * kMillimetre);
  // The noise stays within the axiograph's accuracy on every coordinate.
  const auto clean = [] {
    generators::LandmarkMotionRecipe r;
    r.noise_mm = 0;
    return generators::generateF1LandmarkMotion(r);
  }();
  double largest = 0;
  for (std::size_t i = 0; i < g.recording.p_R.size(); ++i)
    largest =
        std::max(largest, (g.recording.p_R[i] - clean.recording.p_R[i]).cwiseAbs().maxCoeff());
  EXPECT_LE(largest, 0.1 * kMillimetre);
  EXPECT_GT(largest, 0.09 * kMillimetre);  // and uses it
}

// The recorder's lateral axis flipped (a left-handed export): every sample fits only with the jaw
// turned over, and the recording is refused with the file and line named.
TEST(LandmarkTrajectoryGenerator, AMirroredRecordingIsRejected) {
  const auto g = generators::generateF1LandmarkMotion();
  LandmarkTrajectory t = io::readLandmarkTrajectory(kShipped);
  for (Vec3& p : t.p_R) p.z() = -p.z();  // the fork's z: the subject's lateral axis
  try {
    solveRecordedMotion(t, recorderFrame(g.fork), g.p_L, Iso3::Identity());
    FAIL() << "a mirrored recording passed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kShipped);
    EXPECT_EQ(e.line(), t.line.front());
    EXPECT_NE(std::string(e.what()).find("mirrored"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quern
