// PO: Levenberg-Marquardt on the reprojection error (reprojection_error.h)
// with a Huber loss, in rounds: after each round every match is classified by
// its whitened squared error against chi2_threshold (5.991: 95 % for 2 degrees
// of freedom), and the next round uses the inliers only; a round that leaves
// the inlier set as it was ends PO (the next would solve the same problem from
// its own solution, which moved poses by less than 1e-7). Features with a depth
// reading also get a DepthError term when depth_baseline_m > 0 (then the test
// is against chi2_threshold_depth, 3 degrees of freedom). The residuals'
// Jacobians are hand-written (analytic_costs.h).
#pragma once

#include <vector>

#include "camera/camera.h"
#include "slam/pose.h"

namespace eslam::slam {

struct OptimizerConfig {
  int rounds = 4;
  int iterations = 10;          // LM iterations per round
  double huber_delta = 2.4477;  // sqrt(5.991), in sigmas
  double chi2_threshold = 5.991;
  double chi2_threshold_depth = 7.815;
  double depth_baseline_m = 0.08;  // virtual baseline of DepthError; 0: reprojection only
};

struct OptimizerResult {
  Pose T_c_w = Pose::Identity();
  std::vector<bool> inlier;  // per input match
  int inliers = 0;
};

OptimizerResult optimize_pose(const Pose& T_c_w_initial, const std::vector<Eigen::Vector2d>& uv,
                              const std::vector<double>& sigma_px,
                              const std::vector<Eigen::Vector3d>& p_w, const Camera& camera,
                              const OptimizerConfig& config);

// depth_m[i] > 0: the depth reading of match i (0 = none).
OptimizerResult optimize_pose(const Pose& T_c_w_initial, const std::vector<Eigen::Vector2d>& uv,
                              const std::vector<double>& sigma_px,
                              const std::vector<double>& depth_m,
                              const std::vector<Eigen::Vector3d>& p_w, const Camera& camera,
                              const OptimizerConfig& config);

}  // namespace eslam::slam
