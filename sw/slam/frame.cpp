#include "slam/frame.h"

#include <cmath>
#include <stdexcept>

#include "feature/extractor.h"

namespace eslam::slam {
namespace {

// Depth at a feature: the reading at its pixel when the 5x5 neighbourhood
// (every second pixel) agrees with it to within 3 % (+ 1 cm); else none, as
// corners often sit on depth edges, where the depth map and the colour image
// disagree by a pixel or two.
double depth_at(const cv::Mat& depth_m, const cv::Point2f& pixel, double min_depth,
                double max_depth) {
  if (depth_m.empty()) return 0;
  const int x = static_cast<int>(std::lround(pixel.x));
  const int y = static_cast<int>(std::lround(pixel.y));
  if (x < 2 || y < 2 || x >= depth_m.cols - 2 || y >= depth_m.rows - 2) return 0;
  const double z = depth_m.at<float>(y, x);
  if (!(z >= min_depth && z <= max_depth)) return 0;
  const double tolerance = 0.03 * z + 0.01;
  for (int dy = -2; dy <= 2; dy += 2)
    for (int dx = -2; dx <= 2; dx += 2) {
      const double n = depth_m.at<float>(y + dy, x + dx);
      if (!(std::abs(n - z) <= tolerance)) return 0;
    }
  return z;
}

}  // namespace

Frame make_frame(int index, double timestamp, const std::string& timestamp_text,
                 std::vector<Feature> features, const FrontEnd& front_end, const Camera& camera,
                 const cv::Mat& depth_m, double min_depth, double max_depth) {
  if (!depth_m.empty()) {
    if (depth_m.type() != CV_32FC1)
      throw std::runtime_error("depth image of frame " + timestamp_text +
                               " is not CV_32F metres: convert it with the depth factor first");
    if (depth_m.cols != camera.width || depth_m.rows != camera.height)
      throw std::runtime_error("depth image of frame " + timestamp_text + " is " +
                               std::to_string(depth_m.cols) + "x" + std::to_string(depth_m.rows) +
                               " but camera '" + camera.name + "' is " +
                               std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                               ": check --settings");
  }
  Frame f;
  f.index = index;
  f.timestamp = timestamp;
  f.timestamp_text = timestamp_text;
  f.width = camera.width;
  f.height = camera.height;
  f.features = std::move(features);

  std::vector<cv::Point2f> pixels;
  pixels.reserve(f.features.size());
  for (const Feature& feat : f.features) {
    const Pixel p = front_end.to_level0(feat);
    pixels.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  }
  const std::vector<cv::Point2f> undistorted =
      camera.distorted() ? camera.undistort(pixels) : pixels;

  f.uv.reserve(pixels.size());
  f.depth_m.reserve(pixels.size());
  f.sigma_px.reserve(pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) {
    f.uv.emplace_back(undistorted[i].x, undistorted[i].y);
    f.sigma_px.push_back(level_scale(f.features[i].level));
    const double z = depth_at(depth_m, pixels[i], min_depth, max_depth);
    f.depth_m.push_back(z);
  }
  return f;
}

Eigen::Vector3d back_project(const Frame& frame, size_t i, const Camera& camera) {
  const double z = frame.depth_m[i];
  const Eigen::Vector2d& uv = frame.uv[i];
  return {(uv.x() - camera.cx) / camera.fx * z, (uv.y() - camera.cy) / camera.fy * z, z};
}

}  // namespace eslam::slam
