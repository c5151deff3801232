// One frame as the tracker sees it: the front end's features with their
// undistorted level-0 pixel position and depth. Built once after FE; read by
// every later stage.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "feature/feature.h"
#include "slam/front_end.h"

namespace eslam::slam {

struct Frame {
  int index = 0;
  double timestamp = 0;
  std::string timestamp_text;
  std::vector<Feature> features;
  std::vector<Eigen::Vector2d> uv;  // undistorted level-0 pixel, per feature
  std::vector<double> depth_m;      // metres at the feature's pixel, 0 = none
  std::vector<double> sigma_px;     // measurement sigma: 1.2^level pixels
  int width = 0;
  int height = 0;

  size_t size() const { return features.size(); }
};

// Undistorts the features (Camera::undistort) and reads their depth from
// depth_m (CV_32F metres, 0 = no reading; empty for no depth at all). Depth
// outside [min_depth, max_depth] counts as none. Throws std::runtime_error when
// the depth image has another type or size than the camera.
Frame make_frame(int index, double timestamp, const std::string& timestamp_text,
                 std::vector<Feature> features, const FrontEnd& front_end, const Camera& camera,
                 const cv::Mat& depth_m, double min_depth, double max_depth);

// Back-projection of feature i with its depth: p_c. Only for depth_m[i] > 0.
Eigen::Vector3d back_project(const Frame& frame, size_t i, const Camera& camera);

}  // namespace eslam::slam
