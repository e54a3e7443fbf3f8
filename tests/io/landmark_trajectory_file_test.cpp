// Reading and writing landmark trajectories: CSV and TXT layouts, declared units, and one error
// per mistake naming the file, the column and the line.
#include "engine/io/landmark_trajectory_file.h"

#include <gtest/gtest.h>

#include "tests/support/expect_error.h"
#include "tests/support/matchers.h"
#include "tests/support/temp_dir.h"

namespace quern {
namespace {

using testing::expectErrorAt;
using testing::expectInputError;
using testing::IsNearVec;

const char* kHeader = "t_s,a_x_mm,a_y_mm,a_z_mm,b_x_mm,b_y_mm,b_z_mm,c_x_mm,c_y_mm,c_z_mm\n";

TEST(LandmarkTrajectoryFile, ReadsCsvInDeclaredUnits) {
  testing::TempDir dir;
  const std::string file =
      dir.write("r.csv", std::string("# a comment\n\n") + kHeader +
                             "0.00,1,2,3,4,5,6,7,8,9\n0.02,1.5,2,3,4,5,6,7,8,-9.25\n");
  const LandmarkTrajectory t = io::readLandmarkTrajectory(file);
  EXPECT_EQ(t.names, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.samples(), 2u);
  EXPECT_EQ(t.line, (std::vector<int>{4, 5}));
  EXPECT_DOUBLE_EQ(t.t_s[1], 0.02);
  EXPECT_THAT(t.sample(1)[0], IsNearVec(Vec3(1.5e-3, 2e-3, 3e-3), 1e-18));
  EXPECT_THAT(t.sample(1)[2], IsNearVec(Vec3(7e-3, 8e-3, -9.25e-3), 1e-18));
}

TEST(LandmarkTrajectoryFile, ReadsWhitespaceTextWithOtherUnits) {
  testing::TempDir dir;
  const std::string file =
      dir.write("r.txt",
                "t_ms\tp_x_um p_y_um p_z_um  q_x_m q_y_m q_z_m r_x_mm r_y_mm r_z_mm\r\n"
                "10\t100 200 300  0.1 0.2 0.3 1 2 3\r\n");
  const LandmarkTrajectory t = io::readLandmarkTrajectory(file);
  EXPECT_DOUBLE_EQ(t.t_s[0], 0.01);
  EXPECT_THAT(t.sample(0)[0], IsNearVec(Vec3(1e-4, 2e-4, 3e-4), 1e-18));
  EXPECT_THAT(t.sample(0)[1], IsNearVec(Vec3(0.1, 0.2, 0.3), 1e-18));
  EXPECT_THAT(t.sample(0)[2], IsNearVec(Vec3(1e-3, 2e-3, 3e-3), 1e-18));
}

TEST(LandmarkTrajectoryFile, WritesWhatItReads) {
  testing::TempDir dir;
  LandmarkTrajectory t;
  t.names = {"incisor", "tmj_left", "tmj_right"};
  t.t_s = {0.0, 0.02};
  t.p_R = {Vec3(0.01, -0.047, 0.0417),    Vec3(0.0518, 0.0314, 0.0796),
           Vec3(-0.0518, 0.0314, 0.0796), Vec3(0.0101, -0.04701234, 0.04),
           Vec3(0.05, 0.03, 0.08),        Vec3(-1e-9, 0.03, 0.08)};
  const std::string file = dir.file("w.csv");
  io::writeLandmarkTrajectory(file, t, {"made by a test"});
  const std::string text = testing::readFile(file);
  EXPECT_EQ(text.rfind("# made by a test\nt_s,incisor_x_mm,incisor_y_mm,incisor_z_mm,", 0), 0u);
  EXPECT_NE(text.find(",0.0000,"), std::string::npos);  // -1e-9 m rounds to 0, never -0.0000
  EXPECT_EQ(text.find("-0.0000"), std::string::npos);
  const LandmarkTrajectory back = io::readLandmarkTrajectory(file);
  EXPECT_EQ(back.names, t.names);
  ASSERT_EQ(back.samples(), 2u);
  for (std::size_t i = 0; i < t.p_R.size(); ++i)
    EXPECT_THAT(back.p_R[i], IsNearVec(t.p_R[i], 0.51e-7 * std::sqrt(3.0)));  // 4 decimals of mm
}

struct BadCase {
  std::string text, column, message;
  int line;
};

TEST(LandmarkTrajectoryFile, EachMistakeNamesFileColumnAndLine) {
  const std::string row = "0,1,2,3,4,5,6,7,8,9\n";
  const BadCase cases[] = {
      {"time,a_x_mm,a_y_mm,a_z_mm,b_x_mm,b_y_mm,b_z_mm,c_x_mm,c_y_mm,c_z_mm\n", "time",
       "the first column is the time", 1},
      {"t_s,a_x_mm,a_y_mm,a_z_mm,b_x_mm,b_y_mm,b_z_mm\n", "header", "three landmarks or more", 1},
      {"t_s,a_x_mm,a_y_mm,a_z_mm,b_x_mm,b_z_mm,b_y_mm,c_x_mm,c_y_mm,c_z_mm\n", "b_z_mm",
       "expected the column b_y_<unit>", 1},
      {"t_s,a_x_mm,a_y_mm,a_z_in,b_x_mm,b_y_mm,b_z_mm,c_x_mm,c_y_mm,c_z_mm\n", "a_z_in",
       "the unit must be one of m, mm, um, cm", 1},
      {std::string(kHeader) + "0,1,2,3,4,5,6,7,x8,9\n", "c_y_mm", "not a finite number: 'x8'", 2},
      {std::string(kHeader) + "0,1,2,3,4,5,6,7,nan,9\n", "c_y_mm", "not a finite number", 2},
      {std::string(kHeader) + "0,1,2,3,4,5,6,7,8\n", "c_z_mm", "expected 10 values, found 9", 2},
      {std::string(kHeader) + row + "# pause\n" + row, "t_s", "times must increase", 4},
      {"# only comments\n", "header", "no header line", 1},
      {"\f\n", "header", "names no column", 1},  // found by fuzz_landmark_trajectory
      {kHeader, "", "no samples", 1},
  };
  testing::TempDir dir;
  for (const BadCase& c : cases) {
    const std::string file = dir.write("bad.csv", c.text);
    const InputError e = expectInputError([&] { io::readLandmarkTrajectory(file); });
    expectErrorAt(e, file, c.column, c.line, c.message, c.text);
  }
  const InputError missing =
      expectInputError([&] { io::readLandmarkTrajectory(dir.file("no.csv")); });
  EXPECT_NE(std::string(missing.what()).find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace quern
