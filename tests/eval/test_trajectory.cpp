// Trajectory files (eval/trajectory.h): round trip, TUM's separators, and
// errors naming file:line.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "eval/trajectory.h"
#include "support/errors.h"
#include "support/temp_dir.h"

namespace eslam {
namespace {

using test::error_of;

class TrajectoryFiles : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    return dir_.write(name, text);
  }
  test::TempDir dir_{"trajectory"};
};

TEST_F(TrajectoryFiles, RoundTripKeepsStampText) {
  std::vector<StampedPose> poses(2);
  poses[0].timestamp = 1305031229.528748;
  poses[0].timestamp_text = "1305031229.528748";
  poses[0].t = Eigen::Vector3d(1.25, -0.5, 3);
  poses[0].q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  poses[1].timestamp = 2.5;  // no text: printed with 6 decimals
  const std::string p = dir_.file("out.txt");
  write_trajectory(p, poses);
  const std::vector<StampedPose> back = read_trajectory(p);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].timestamp_text, "1305031229.528748");
  EXPECT_DOUBLE_EQ(back[0].timestamp, poses[0].timestamp);
  EXPECT_LT((back[0].t - poses[0].t).norm(), 1e-8);
  EXPECT_LT(back[0].q.angularDistance(poses[0].q), 1e-8);
  EXPECT_EQ(back[1].timestamp_text, "2.500000");
  EXPECT_DOUBLE_EQ(back[1].q.w(), 1);
  EXPECT_NE(error_of([&] {
              write_trajectory(dir_.file("no/dir.txt"), poses);
            }).find("cannot write trajectory"),
            std::string::npos);
}

TEST_F(TrajectoryFiles, SeparatorsCommentsAndOrder) {
  const std::string p = write("t.txt",
                              "# header\n\n  # indented comment\n"
                              "2.0 1 2 3 0 0 0 1\n"
                              "1.0,4,5,6,0,0,0,1\r\n"
                              "3.0\t7 8 9 0 0 0 -1\n");
  const std::vector<StampedPose> t = read_trajectory(p);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[0].timestamp, 2.0);  // file order, not sorted
  EXPECT_DOUBLE_EQ(t[1].t.y(), 5);
  EXPECT_DOUBLE_EQ(t[2].q.w(), -1);
}

TEST_F(TrajectoryFiles, ErrorsNameFileAndLine) {
  const std::string missing = dir_.file("absent.txt");
  EXPECT_NE(error_of([&] { read_trajectory(missing); }).find(missing), std::string::npos);
  const std::string p = write("bad.txt", "# h\n1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 0 1 9\n");
  std::string e = error_of([&] { read_trajectory(p); });
  EXPECT_NE(e.find(p + ":3:"), std::string::npos) << e;
  EXPECT_NE(e.find("9 fields"), std::string::npos) << e;
  const std::string p2 = write("nan.txt", "1.0 0 0 nan 0 0 0 1\n");
  e = error_of([&] { read_trajectory(p2); });
  EXPECT_NE(e.find(p2 + ":1: field 4 'nan'"), std::string::npos) << e;
  const std::string p3 = write("zero_q.txt", "1.0 0 0 0 0 0 0 0\n");
  e = error_of([&] { read_trajectory(p3); });
  EXPECT_NE(e.find(p3 + ":1: quaternion"), std::string::npos) << e;
}

}  // namespace
}  // namespace eslam
