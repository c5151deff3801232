// PE (PnP + RANSAC) and PO (Ceres LM with Huber loss and outlier rounds) on
// synthetic points with a known pose and 30 % outliers.
#include <gtest/gtest.h>

#include "slam/pose_estimator.h"
#include "slam/pose_optimizer.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

double translation_error(const Pose& a, const Pose& b) {
  return (a.inverse().translation() - b.inverse().translation()).norm();
}
double rotation_error_deg(const Pose& a, const Pose& b) {
  return rotation_angle(a * b.inverse()) * 180.0 / M_PI;
}

class PoseEstimation : public ::testing::TestWithParam<unsigned> {};

TEST_P(PoseEstimation, PnpThenLmRecoversThePoseDespite30PercentOutliers) {
  const Camera cam = test::pinhole_camera();
  const Pose T_c_w = test::make_pose(0.4, {0.3, -1, 0.2}, {0.2, -0.1, 0.3});
  const test::Scene s = test::make_scene(T_c_w, cam, 300, 0.3, 1.0, GetParam());

  const std::optional<PnpResult> pnp = estimate_pose_pnp(s.uv, s.p_w, cam, PnpConfig{});
  ASSERT_TRUE(pnp.has_value());
  EXPECT_LT(translation_error(pnp->T_c_w, T_c_w), 0.02);
  EXPECT_LT(rotation_error_deg(pnp->T_c_w, T_c_w), 0.5);

  const std::vector<double> sigma(s.uv.size(), 1.0);
  const OptimizerResult opt = optimize_pose(pnp->T_c_w, s.uv, sigma, s.p_w, cam, OptimizerConfig{});
  EXPECT_LT(translation_error(opt.T_c_w, T_c_w), 0.005);
  EXPECT_LT(rotation_error_deg(opt.T_c_w, T_c_w), 0.1);
  // Every outlier rejected, at most 10 % of the inliers lost (chi2 95 %).
  int kept_outliers = 0, kept_inliers = 0;
  for (size_t i = 0; i < s.uv.size(); ++i) {
    if (!opt.inlier[i]) continue;
    (s.outlier[i] ? kept_outliers : kept_inliers)++;
  }
  EXPECT_EQ(kept_outliers, 0);
  EXPECT_GT(kept_inliers, 0.9 * 210);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PoseEstimation, ::testing::Values(1u, 2u, 3u, 4u, 5u));

TEST(PoseEstimation, PnpIsDeterministic) {
  const Camera cam = test::pinhole_camera();
  const Pose T_c_w = test::make_pose(0.1, {0, 1, 0}, {0.05, 0, 0});
  const test::Scene s = test::make_scene(T_c_w, cam, 200, 0.4, 1.0, 7);
  const auto a = estimate_pose_pnp(s.uv, s.p_w, cam, PnpConfig{});
  const auto b = estimate_pose_pnp(s.uv, s.p_w, cam, PnpConfig{});
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->inliers, b->inliers);
  EXPECT_TRUE(a->T_c_w.matrix() == b->T_c_w.matrix());
}

TEST(PoseEstimation, LmFromAPerturbedStartConverges) {
  const Camera cam = test::pinhole_camera();
  const Pose T_c_w = test::make_pose(-0.2, {1, 0.5, 0}, {-0.1, 0.2, 0.1});
  const test::Scene s = test::make_scene(T_c_w, cam, 150, 0.3, 0.5, 11);
  const Pose start = test::make_pose(0.03, {0, 0, 1}, {0.02, -0.01, 0.03}) * T_c_w;
  const std::vector<double> sigma(s.uv.size(), 1.0);
  const OptimizerResult opt = optimize_pose(start, s.uv, sigma, s.p_w, cam, OptimizerConfig{});
  EXPECT_LT(translation_error(opt.T_c_w, T_c_w), 0.005);
  EXPECT_LT(rotation_error_deg(opt.T_c_w, T_c_w), 0.1);
}

TEST(PoseEstimation, LmWithDepthReadingsConvergesAndRejectsBadDepth) {
  const Camera cam = test::pinhole_camera();
  const Pose T_c_w = test::make_pose(0.25, {0, 1, 0.3}, {0.1, 0.05, -0.2});
  const test::Scene s = test::make_scene(T_c_w, cam, 200, 0.0, 0.5, 13);
  std::vector<double> depth;
  for (size_t i = 0; i < s.p_w.size(); ++i) depth.push_back((T_c_w * s.p_w[i]).z());
  for (size_t i = 0; i < 40; ++i) depth[i] *= 2.0;  // 20 % of the readings twice too far
  const Pose start = test::make_pose(0.02, {1, 0, 0}, {0.03, 0, -0.02}) * T_c_w;
  const std::vector<double> sigma(s.uv.size(), 1.0);
  const OptimizerResult opt =
      optimize_pose(start, s.uv, sigma, depth, s.p_w, cam, OptimizerConfig{});
  EXPECT_LT(translation_error(opt.T_c_w, T_c_w), 0.005);
  EXPECT_LT(rotation_error_deg(opt.T_c_w, T_c_w), 0.1);
  for (size_t i = 0; i < 40; ++i) EXPECT_FALSE(opt.inlier[i]) << i;
  EXPECT_GT(opt.inliers, 150);
}

TEST(PoseEstimation, TooFewPointsGiveNoPose) {
  const Camera cam = test::pinhole_camera();
  const test::Scene s = test::make_scene(Pose::Identity(), cam, 10, 0.0, 0.5, 3);
  EXPECT_FALSE(estimate_pose_pnp(s.uv, s.p_w, cam, PnpConfig{}).has_value());  // < min_inliers
}

TEST(PoseEstimation, MismatchedListsThrow) {
  const Camera cam = test::pinhole_camera();
  EXPECT_THROW(estimate_pose_pnp({Eigen::Vector2d(1, 2)}, {}, cam, PnpConfig{}),
               std::runtime_error);
}

}  // namespace
}  // namespace eslam::slam
