// The relative pose error over 1 s (eval/rpe.h) on hand-made trajectories:
// which pairs are formed, and the error of each.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval/rpe.h"
#include "support/poses.h"

namespace eslam {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::pose;

// Ground truth at 100 Hz from 0 to 3.5 s: moving along x at v m/s and turning
// about z at w deg/s.
std::vector<StampedPose> ground_truth(double v, double w_deg) {
  std::vector<StampedPose> gt;
  for (int k = 0; k <= 350; ++k) {
    const double t = 0.01 * k;
    gt.push_back(pose(
        t, Eigen::Vector3d(v * t, 0, 0),
        Eigen::Quaterniond(Eigen::AngleAxisd(w_deg * t * kPi / 180, Eigen::Vector3d::UnitZ()))));
  }
  return gt;
}

// The identity pose at 10 Hz from 0 to 3 s (31 poses).
std::vector<StampedPose> standing_still() {
  std::vector<StampedPose> est;
  for (int k = 0; k <= 30; ++k) est.push_back(pose(0.1 * k, Eigen::Vector3d::Zero()));
  return est;
}

TEST(Rpe, PairsOneSecondApartExceptTheLastPose) {
  // i = 0..19 pair with i + 10; i >= 20 would pair with the last pose (3.0 s),
  // which evaluate_rpe.py leaves out: 20 pairs.
  const RpeResult r = compute_rpe(ground_truth(0, 0), standing_still());
  ASSERT_EQ(r.pairs, 20u);
  for (size_t k = 0; k < r.details.size(); ++k) {
    EXPECT_EQ(r.details[k].est_i, k);
    EXPECT_EQ(r.details[k].est_j, k + 10);
    EXPECT_EQ(r.details[k].gt_i, 10 * k);
    EXPECT_EQ(r.details[k].gt_j, 10 * k + 100);
  }
  EXPECT_NEAR(r.translation_m.rmse, 0, 1e-12);
  EXPECT_NEAR(r.rotation_deg.rmse, 0, 1e-6);
}

TEST(Rpe, StandingStillAgainstMotionMeasuresTheMotion) {
  // 0.5 m/s and 30 deg/s: over 1 s the camera moves 0.5 m and turns 30 deg.
  // Standing still, E = G_j^-1 G_i: |trans| = 0.5 m, angle = 30 deg.
  const RpeResult r = compute_rpe(ground_truth(0.5, 30), standing_still());
  ASSERT_EQ(r.pairs, 20u);
  EXPECT_NEAR(r.translation_m.rmse, 0.5, 1e-9);
  EXPECT_NEAR(r.translation_m.mean, 0.5, 1e-9);
  EXPECT_NEAR(r.rotation_deg.rmse, 30, 1e-6);
  EXPECT_NEAR(r.rotation_deg.max, 30, 1e-6);
}

TEST(Rpe, InvariantToTheWorldFrameOfTheEstimate) {
  const std::vector<StampedPose> gt = ground_truth(0.5, 30);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(3, 2, 1);
  std::vector<StampedPose> est;
  for (size_t k = 0; k < gt.size(); k += 5)
    est.push_back(
        pose(gt[k].timestamp + 0.003, T * gt[k].t, Eigen::Quaterniond(T.linear()) * gt[k].q));
  const RpeResult r = compute_rpe(gt, est);
  EXPECT_GT(r.pairs, 40u);
  EXPECT_LT(r.translation_m.max, 1e-9);
  EXPECT_LT(r.rotation_deg.max, 1e-6);
}

TEST(Rpe, ErrorIsRelativeGroundTruthInverseTimesRelativeEstimate) {
  // Ground truth at rest. The estimate jumps at 0.95 s to a pose turned 90 deg
  // about z and 1 m along x, so the pairs (0.0, 1.0) ... (0.9, 1.9) see
  // P_i^-1 P_j = that jump: E = jump, |trans| = 1 m, angle 90 deg; every later
  // pair sees no motion.
  const std::vector<StampedPose> gt = ground_truth(0, 0);
  std::vector<StampedPose> est;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  for (int k = 0; k <= 30; ++k) {
    if (k < 10)
      est.push_back(pose(0.1 * k, Eigen::Vector3d::Zero()));
    else
      est.push_back(pose(0.1 * k, Eigen::Vector3d(1, 0, 0), turn));
  }
  const RpeResult r = compute_rpe(gt, est);
  ASSERT_EQ(r.pairs, 20u);
  for (size_t k = 0; k < r.details.size(); ++k) {
    const bool jumps = k < 10;
    EXPECT_NEAR(r.details[k].translation_m, jumps ? 1.0 : 0.0, 1e-9) << k;
    EXPECT_NEAR(r.details[k].rotation_deg, jumps ? 90.0 : 0.0, 1e-6) << k;
  }
  // 10 of 20 pairs off by 1 m and 90 deg: rmse sqrt(1/2) m and 90 sqrt(1/2) deg.
  EXPECT_NEAR(r.translation_m.rmse, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(r.translation_m.mean, 0.5, 1e-9);
  EXPECT_NEAR(r.rotation_deg.rmse, 90 * std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(r.rotation_deg.mean, 45, 1e-6);
}

TEST(Rpe, TheEstimateRotatingChangesTheTranslationalError) {
  // The definition matters when the estimate turns: ground truth moves 1 m
  // along x in 1 s without turning; the estimate moves 1 m along x while
  // turning 90 deg about z. P_i^-1 P_j = (Rz90, (1,0,0)), G_i^-1 G_j =
  // (I, (1,0,0)); E = (G_i^-1 G_j)^-1 (P_i^-1 P_j) = (Rz90, (0,0,0)):
  // translational error 0, rotational 90 deg. (evaluate_rpe.py's
  // (P_j^-1 P_i)^-1 (G_j^-1 G_i) would give |(1,0,0) - Rz90 (1,0,0)| = sqrt 2.)
  std::vector<StampedPose> gt, est;
  for (int k = 0; k <= 300; ++k) gt.push_back(pose(0.01 * k, Eigen::Vector3d(0.01 * k, 0, 0)));
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  est.push_back(pose(0.0, Eigen::Vector3d::Zero()));
  est.push_back(pose(1.0, Eigen::Vector3d(1, 0, 0), turn));
  est.push_back(pose(2.0, Eigen::Vector3d(2, 0, 0), turn));  // the last pose: never a j
  const RpeResult r = compute_rpe(gt, est);
  ASSERT_EQ(r.pairs, 1u);
  EXPECT_NEAR(r.details[0].translation_m, 0, 1e-9);
  EXPECT_NEAR(r.details[0].rotation_deg, 90, 1e-6);
}

TEST(Rpe, PairsWithoutNearbyGroundTruthAreDropped) {
  // Ground truth at 100 Hz with a hole from 0.45 s to 0.55 s: the estimated
  // pose at 0.5 s is 60 ms from any ground truth (> 2 x the median 10 ms), so
  // its pair (0.5 -> 1.5) is dropped (no pair ends at 0.5 s).
  std::vector<StampedPose> gt;
  for (const StampedPose& p : ground_truth(0, 0))
    if (p.timestamp < 0.445 || p.timestamp > 0.555) gt.push_back(p);
  const std::vector<StampedPose> est = standing_still();
  const RpeResult r = compute_rpe(gt, est);
  EXPECT_EQ(r.pairs, 19u);
  for (const RpePair& p : r.details) EXPECT_NE(p.est_i, 5u);
}

TEST(Rpe, ShortOrBadInput) {
  const std::vector<StampedPose> gt = ground_truth(0, 0);
  const std::vector<StampedPose> est = {pose(0, Eigen::Vector3d::Zero()),
                                        pose(0.5, Eigen::Vector3d::Zero())};
  EXPECT_EQ(compute_rpe(gt, est).pairs, 0u);
  EXPECT_THROW(compute_rpe({gt[0]}, est), std::runtime_error);
  RpeOptions bad;
  bad.delta_s = 0;
  EXPECT_THROW(compute_rpe(gt, est, bad), std::runtime_error);
}

TEST(Rpe, RotationAngle) {
  EXPECT_NEAR(rotation_angle(Eigen::Matrix3d::Identity()), 0, 1e-15);
  for (const double a : {1e-7, 0.3, 2.0, 3.1})
    EXPECT_NEAR(
        rotation_angle(
            Eigen::AngleAxisd(a, Eigen::Vector3d(1, -2, 2).normalized()).toRotationMatrix()),
        a, 1e-9);
}

}  // namespace
}  // namespace eslam
