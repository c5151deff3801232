// The absolute trajectory error (eval/ate.h) on hand-made trajectories with a
// known answer, and the "standing still" baseline on the real fr1/rpy frames.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dataset/tum_sequence.h"
#include "eval/ate.h"
#include "eval/rpe.h"
#include "support/poses.h"
#include "support/tum_data.h"

namespace eslam {
namespace {

using test::pose;

// A wiggly 3D ground-truth path at 100 Hz.
std::vector<StampedPose> ground_truth(int n) {
  std::vector<StampedPose> gt;
  for (int k = 0; k < n; ++k) {
    const double t = 0.01 * k;
    gt.push_back(pose(100 + t, Eigen::Vector3d(std::sin(t), std::cos(2 * t), 0.3 * t),
                      Eigen::Quaterniond(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()))));
  }
  return gt;
}

// T * pose: the same trajectory in another world frame.
StampedPose moved(const Eigen::Isometry3d& T, const StampedPose& p, double dt = 0) {
  return pose(p.timestamp + dt, T * p.t, Eigen::Quaterniond(T.linear()) * p.q);
}

Eigen::Isometry3d some_motion() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.2, -1, 0.5).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(4, -2, 7);
  return T;
}

TEST(Ate, RigidlyMovedCopyScoresZero) {
  const std::vector<StampedPose> gt = ground_truth(300);
  std::vector<StampedPose> est;
  for (size_t k = 0; k < gt.size(); k += 3) est.push_back(moved(some_motion(), gt[k], 0.004));
  const AteResult r = compute_ate(gt, est);
  EXPECT_EQ(r.count, est.size());
  EXPECT_LT(r.rmse, 1e-9);
  EXPECT_LT(r.max, 1e-9);
  // The alignment found is the inverse of the motion applied.
  const Eigen::Matrix3d R_expected = some_motion().linear().transpose();
  EXPECT_LT((r.R_gt_est - R_expected).norm(), 1e-9);
}

TEST(Ate, KnownOffsetPatternGivesHandComputedRmse) {
  // Ground truth: the corners of a 2 m square in z = 0. Estimate: the corners
  // with z offsets +a, -b, +a, -b, then moved rigidly. The offsets are
  // uncorrelated with x and y, so the best alignment is the inverse motion plus
  // a shift of (a - b) / 2 in z, and every pair is off by (a + b) / 2:
  // rmse = mean = median = max = (a + b) / 2 = 0.2 m for a = 0.1, b = 0.3.
  const double a = 0.1, b = 0.3;
  const std::vector<Eigen::Vector3d> corners = {{1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, -1, 0}};
  const std::vector<double> dz = {a, -b, a, -b};
  std::vector<StampedPose> gt, est;
  for (int k = 0; k < 4; ++k) {
    gt.push_back(pose(k, corners[k]));
    est.push_back(moved(some_motion(), pose(k + 0.01, corners[k] + Eigen::Vector3d(0, 0, dz[k]))));
  }
  // An estimated pose with no ground truth within 0.02 s is not paired.
  est.push_back(pose(1.5, Eigen::Vector3d(50, 50, 50)));
  const AteResult r = compute_ate(gt, est);
  EXPECT_EQ(r.count, 4u);
  EXPECT_NEAR(r.rmse, 0.2, 1e-9);
  EXPECT_NEAR(r.mean, 0.2, 1e-9);
  EXPECT_NEAR(r.median, 0.2, 1e-9);
  EXPECT_NEAR(r.max, 0.2, 1e-9);
  EXPECT_NEAR(r.std, 0, 1e-9);
}

TEST(Ate, UnevenErrorsStatistics) {
  // Collinear ground truth along x, the estimate off in y by e = (+c, -c, -c, +c)
  // at x = -3, -1, 1, 3 (sum e = 0 and sum x * e = 0, so neither a shift nor a
  // rotation reduces it).
  const double c = 0.05;
  const std::vector<double> xs = {-3, -1, 1, 3}, e = {c, -c, -c, c};
  std::vector<StampedPose> gt, est;
  for (int k = 0; k < 4; ++k) {
    gt.push_back(pose(k, Eigen::Vector3d(xs[k], 0, 0)));
    est.push_back(pose(k, Eigen::Vector3d(xs[k], e[k], 0)));
  }
  // Plus one exact pair far out along z; it keeps the z axis pinned.
  gt.push_back(pose(4, Eigen::Vector3d(0, 0, 5)));
  est.push_back(pose(4, Eigen::Vector3d(0, 0, 5)));
  const AteResult r = compute_ate(gt, est);
  EXPECT_EQ(r.count, 5u);
  // Errors (c, c, c, c, 0): rmse = c * sqrt(4/5), mean = 0.8 c, median = c.
  EXPECT_NEAR(r.rmse, c * std::sqrt(0.8), 1e-9);
  EXPECT_NEAR(r.mean, 0.8 * c, 1e-9);
  EXPECT_NEAR(r.median, c, 1e-9);
  EXPECT_NEAR(r.max, c, 1e-9);
  EXPECT_NEAR(r.min, 0, 1e-9);
}

TEST(Ate, NoCommonStampsIsAnError) {
  const std::vector<StampedPose> gt = ground_truth(10);
  const std::vector<StampedPose> est = {pose(5, Eigen::Vector3d::Zero())};
  try {
    compute_ate(gt, est);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("same sequence"), std::string::npos) << e.what();
  }
}

// The baseline of docs/accuracy.md: the identity pose at every RGB stamp of
// the 250 fr1/rpy frames.
TEST(AteRealData, StandingStillOnFr1Rpy) {
  ESLAM_REQUIRE_FRAMES(rgb, "rgbd_dataset_freiburg1_rpy");
  const TumSequence seq(sequence_dir("rgbd_dataset_freiburg1_rpy"));
  ASSERT_TRUE(seq.has_groundtruth());
  std::vector<StampedPose> still;
  for (const RgbdFrameInfo& f : seq.frames()) {
    StampedPose p;
    p.timestamp = f.timestamp;
    p.timestamp_text = f.timestamp_text;
    still.push_back(p);
  }
  ASSERT_EQ(still.size(), 250u);
  const AteResult ate = compute_ate(seq.groundtruth(), still);
  EXPECT_EQ(ate.count, 250u);
  EXPECT_NEAR(ate.rmse, 0.051, 0.002);
  const RpeResult rpe = compute_rpe(seq.groundtruth(), still);
  EXPECT_GT(rpe.pairs, 200u);
  EXPECT_NEAR(rpe.rotation_deg.rmse, 46, 2);
  std::cout << "standing still, fr1/rpy 250 frames: ATE rmse " << ate.rmse << " m, mean "
            << ate.mean << ", median " << ate.median << ", max " << ate.max << "; RPE 1 s pairs "
            << rpe.pairs << ", trans rmse " << rpe.translation_m.rmse << " m, mean "
            << rpe.translation_m.mean << "; rot rmse " << rpe.rotation_deg.rmse << " deg, mean "
            << rpe.rotation_deg.mean << "\n";
}

}  // namespace
}  // namespace eslam
