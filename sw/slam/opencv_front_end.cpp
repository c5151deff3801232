#include "slam/opencv_front_end.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "common/tables.h"

namespace eslam::slam {
namespace {

constexpr double kScaleFactor = 1.2;

double scale_of(int level) { return std::pow(kScaleFactor, level); }

}  // namespace

std::vector<Feature> OpenCvFrontEnd::extract(const GreyImage& image) {
  check_image_size(image.width, image.height);
  // cv::Mat over the pixels (not modified by detectAndCompute).
  const cv::Mat grey(image.height, image.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
  cv::Ptr<cv::ORB> orb = cv::ORB::create(config_.max_features, static_cast<float>(kScaleFactor),
                                         tables::kPyramidLevels, 31, 0, 2, cv::ORB::HARRIS_SCORE,
                                         31, config_.fast_threshold_low);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  orb->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);

  std::vector<Feature> out;
  out.reserve(keypoints.size());
  for (size_t i = 0; i < keypoints.size(); ++i) {
    const cv::KeyPoint& kp = keypoints[i];
    Feature f;
    f.level = kp.octave;
    const double s = scale_of(kp.octave);
    f.x = static_cast<int>(std::lround(kp.pt.x / s));
    f.y = static_cast<int>(std::lround(kp.pt.y / s));
    f.score = static_cast<int32_t>(std::lround(kp.response * 1e6));
    f.strong = true;
    const double angle = kp.angle < 0 ? 0.0 : kp.angle;
    f.orientation = static_cast<int>(angle / (360.0 / tables::kOrbBins)) % tables::kOrbBins;
    std::memcpy(f.descriptor.data(), descriptors.ptr<uint8_t>(static_cast<int>(i)),
                f.descriptor.size());
    out.push_back(f);
  }
  return out;
}

std::vector<MatchResult> OpenCvFrontEnd::match(const std::vector<Descriptor>& queries,
                                               const std::vector<Descriptor>& map) {
  std::vector<MatchResult> out(queries.size());
  if (queries.empty() || map.empty()) return out;
  const int bytes = static_cast<int>(sizeof(Descriptor));
  const cv::Mat q(static_cast<int>(queries.size()), bytes, CV_8UC1,
                  const_cast<uint8_t*>(queries.front().data()));
  const cv::Mat m(static_cast<int>(map.size()), bytes, CV_8UC1,
                  const_cast<uint8_t*>(map.front().data()));
  cv::Mat dist;  // CV_32S, queries x map
  cv::batchDistance(q, m, dist, CV_32S, cv::noArray(), cv::NORM_HAMMING);
  for (int i = 0; i < dist.rows; ++i) {
    const int* row = dist.ptr<int>(i);
    MatchResult& r = out[static_cast<size_t>(i)];
    for (int j = 0; j < dist.cols; ++j)
      offer(r, static_cast<uint16_t>(row[j]), static_cast<uint32_t>(j));
  }
  return out;
}

Pixel OpenCvFrontEnd::to_level0(const Feature& f) const {
  const double s = scale_of(f.level);
  return {f.x * s, f.y * s};
}

}  // namespace eslam::slam
