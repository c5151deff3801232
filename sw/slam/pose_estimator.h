// PE: the camera pose from 2-D/3-D matches by PnP inside RANSAC
// (cv::solvePnPRansac with AP3P minimal samples, then EPnP on the inliers).
// OpenCV's RANSAC seeds its generator with a constant on every call, so the
// result is a function of the input alone.
#pragma once

#include <optional>
#include <vector>

#include "camera/camera.h"
#include "slam/pose.h"

namespace eslam::slam {

struct PnpConfig {
  int iterations = 200;
  double reprojection_px = 4.0;  // RANSAC inlier threshold, undistorted level-0 pixels
  double confidence = 0.99;
  int min_inliers = 15;
};

struct PnpResult {
  Pose T_c_w = Pose::Identity();
  std::vector<int> inliers;  // indices into the input lists
};

// uv: undistorted pixels; p_w: the matched points. nullopt when there are
// fewer than 4 pairs, RANSAC fails or fewer than min_inliers agree.
std::optional<PnpResult> estimate_pose_pnp(const std::vector<Eigen::Vector2d>& uv,
                                           const std::vector<Eigen::Vector3d>& p_w,
                                           const Camera& camera, const PnpConfig& config);

}  // namespace eslam::slam
