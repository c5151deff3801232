// scripts/plot_trajectory.py: the ATE RMSE it prints agrees with eval/ate.h
// (what `eslam eval` prints) to 1e-6 m on a synthetic ground truth and a
// moved, thinned, noisy, time-shifted estimate; it writes its three plots and
// fails with a message for a malformed file. Needs /usr/bin/python3 with
// matplotlib (python3-matplotlib): skipped without it, failed under CI.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "eval/ate.h"
#include "eval/trajectory.h"
#include "io/data_root.h"
#include "synth/scene.h"
#include "synth/trajectory.h"
#include "synth/writer.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace eslam {
namespace {

namespace fs = std::filesystem;

const std::string kScript = std::string(ESLAM_SOURCE_DIR) + "/scripts/plot_trajectory.py";

using eslam::test::ScriptRun;

ScriptRun run(const std::string& command) { return eslam::test::run_shell(command); }

class PlotTrajectory : public ::testing::Test {
 protected:
  void SetUp() override {
    if (run("/usr/bin/python3 -c 'import numpy, matplotlib'").status != 0) {
      if (running_under_ci())
        FAIL() << "CI: /usr/bin/python3 lacks matplotlib (python3-matplotlib)";
      GTEST_SKIP() << "/usr/bin/python3 without matplotlib: apt-get install python3-matplotlib";
    }
  }
  test::TempDir dir_{"plot"};
};

TEST_F(PlotTrajectory, AteAgreesWithEvalAndPlotsAreWritten) {
  const synth::Scene scene = synth::make_room_scene(2);
  synth::TrajectoryOptions options;
  options.frames = 150;
  const std::vector<Eigen::Isometry3d> poses = synth::hand_held_trajectory(scene, 2, options);
  std::vector<StampedPose> gt, est;
  const Eigen::Isometry3d T_est_w =
      Eigen::Translation3d(1, -2, 0.5) *
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.1, 1).normalized());
  for (size_t k = 0; k < poses.size(); ++k) {
    StampedPose p;
    p.timestamp = 1e9 + k / 30.0;
    p.timestamp_text = synth::frame_stamp(static_cast<int>(k), 30);
    p.t = poses[k].translation();
    p.q = Eigen::Quaterniond(poses[k].linear());
    gt.push_back(p);
    if (k % 3 == 2) continue;  // thinned
    StampedPose e = p;
    e.timestamp_text.clear();
    e.timestamp += 0.004;  // shifted
    e.t = T_est_w * p.t +
          0.01 * Eigen::Vector3d(std::sin(k * 1.3), std::cos(k * 2.1), std::sin(k * 0.7));
    est.push_back(e);
  }
  write_trajectory(dir_.file("gt.txt"), gt);
  write_trajectory(dir_.file("est.txt"), est);
  const AteResult ate = compute_ate(gt, est);

  const ScriptRun r =
      run("/usr/bin/python3 " + kScript + " --gt " + dir_.file("gt.txt") + " --est " +
          dir_.file("est.txt") + " --out " + dir_.file("plots") + " --title test");
  ASSERT_EQ(r.status, 0) << r.out;
  const size_t at = r.out.find("ate_rmse_m: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double rmse = std::stod(r.out.substr(at + 12));
  EXPECT_NEAR(rmse, ate.rmse, 1e-6) << r.out;
  EXPECT_GT(ate.rmse, 0.005);
  EXPECT_NE(r.out.find("ate.pairs: " + std::to_string(ate.count)), std::string::npos) << r.out;
  for (const char* png : {"trajectory_top.png", "trajectory_xyz.png", "translation_error.png"})
    EXPECT_GT(fs::file_size(dir_.path() / "plots" / png), 1000u) << png;
}

TEST_F(PlotTrajectory, FailsWithAMessageForBadInput) {
  std::ofstream(dir_.file("bad.txt")) << "# header\n1.0 2.0 3.0\n";
  std::ofstream(dir_.file("good.txt")) << "1.0 0 0 0 0 0 0 1\n";
  const std::string base = "/usr/bin/python3 " + kScript + " --out " + dir_.file("p");
  const ScriptRun bad =
      run(base + " --gt " + dir_.file("bad.txt") + " --est " + dir_.file("good.txt"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("bad.txt:2: expected 8 numbers"), std::string::npos) << bad.out;
  const ScriptRun missing = run(base + " --gt " + dir_.file("nope.txt") + " --est " +
                                dir_.file("good.txt"));
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("no such file"), std::string::npos) << missing.out;
  std::ofstream(dir_.file("later.txt")) << "5.0 0 0 0 0 0 0 1\n";
  const ScriptRun apart = run(base + " --gt " + dir_.file("good.txt") + " --est " +
                              dir_.file("later.txt"));
  EXPECT_EQ(apart.status, 1);
  EXPECT_NE(apart.out.find("within 0.02 s"), std::string::npos) << apart.out;
}

}  // namespace
}  // namespace eslam
