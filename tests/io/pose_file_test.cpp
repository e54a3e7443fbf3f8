// A run's pose.csv read back as a motion: the jaw's pose from the control node and the rotation,
// moved from this scenario's start pose, and one error per mistake naming the column and the line.
#include "engine/io/pose_file.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>

#include "tests/support/expect_error.h"
#include "tests/support/matchers.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using testing::expectErrorAt;
using testing::expectInputError;
using testing::IsNearVec;

const char* kHeader = "time_s,NCx_mm,NCy_mm,NCz_mm,dNCx_mm,dNCy_mm,dNCz_mm,qw,qx,qy,qz,kinetic_J\n";

// One row: the node at p (mm), moved by d (mm) from its start, the jaw turned by q.
std::string row(double t, const Vec3& p, const Vec3& d, const Eigen::Quaterniond& q) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%.6g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,0\n", t, p.x(),
                p.y(), p.z(), d.x(), d.y(), d.z(), q.w(), q.x(), q.y(), q.z());
  return line;
}

// A jaw turned by 10 degrees about x through its node NC0 = (0, -50, 40) mm and then moved 1 mm
// down: every point p goes to R (p - NC0) + NC0 + (0, 0, -1) mm, whatever the start pose, and the
// poses are that motion applied after this scenario's start pose X_WL0.
TEST(PoseFile, PosesAreTheRunsMotionFromThisStartPose) {
  testing::TempDir dir;
  const Vec3 nc0(0, -50, 40), d(0, 0, -1);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(10 * units::kDegree, Vec3::UnitX()));
  const std::string file = dir.write(
      "pose.csv", std::string(kHeader) + row(0, nc0, Vec3::Zero(), Eigen::Quaterniond::Identity()) +
                      row(0.5, nc0 + d, d, q));
  Iso3 X_WL0 = Iso3::Identity();
  X_WL0.translation() = Vec3(0, 0, -0.002);  // an opening at the start
  const RecordedMotion m = io::readPoseFile(file, X_WL0);
  ASSERT_EQ(m.samples.size(), 2u);
  EXPECT_TRUE(m.samples[1].accepted);
  EXPECT_EQ(m.samples[1].line, 3);
  const Vec3 p_L(0.01, -0.04, 0.03);  // any point of the jaw
  const Vec3 p0_W = X_WL0 * p_L, nc0_W = nc0 * 1e-3;
  const Vec3 expected = q.toRotationMatrix() * (p0_W - nc0_W) + nc0_W + d * 1e-3;
  EXPECT_THAT(m.samples[0].X_WL * p_L, IsNearVec(p0_W, 1e-15));
  EXPECT_THAT(m.samples[1].X_WL * p_L, IsNearVec(expected, 1e-12));  // 12 digits written
  EXPECT_NEAR(m.samples[1].rotation_rad, 10 * units::kDegree, 1e-9);
}

TEST(PoseFile, EachMistakeIsNamedAtItsColumnAndLine) {
  testing::TempDir dir;
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  const std::string first = row(0, Vec3::Zero(), Vec3::Zero(), id);
  struct Case {
    std::string text, key;
    int line;
    std::string says;
  } cases[] = {
      {"time_s,NCx_mm\n0,0\n", "NCy_mm", 1, "missing column"},
      {std::string(kHeader), "time_s", 1, "no poses"},
      {std::string(kHeader) + first + first, "time_s", 3, "times must increase"},
      {std::string(kHeader) + row(0, Vec3::Zero(), Vec3::Zero(), Eigen::Quaterniond(2, 0, 0, 0)),
       "qw", 2, "unit quaternion"},
  };
  for (const Case& c : cases) {
    const std::string file = dir.write("pose.csv", c.text);
    expectErrorAt(expectInputError([&] { io::readPoseFile(file, Iso3::Identity()); }), file, c.key,
                  c.line, c.says, c.text);
  }
}

}  // namespace
}  // namespace quern
