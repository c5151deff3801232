// OpenCV as front end, the software reference: cv::ORB with the golden
// pyramid's shape (4 levels, scale factor 1.2, up to max_features features,
// FAST threshold fast_threshold_low: cv::ORB has no fallback threshold, and
// it keeps the best max_features by Harris score anyway, so the low one keeps
// blurred frames trackable) and a brute-force Hamming matcher
// (cv::batchDistance) read out with brief_matcher.h's semantics. The
// descriptor kind of the config is ignored: cv::ORB has its own steered BRIEF.
#pragma once

#include "slam/front_end.h"

namespace eslam::slam {

class OpenCvFrontEnd : public FrontEnd {
 public:
  using FrontEnd::FrontEnd;

  std::vector<Feature> extract(const GreyImage& image) override;
  std::vector<MatchResult> match(const std::vector<Descriptor>& queries,
                                 const std::vector<Descriptor>& map) override;
  std::string name() const override { return "opencv/orb"; }
  // cv::ORB levels are round(extent / 1.2^n) wide, so level coordinates scale.
  Pixel to_level0(const Feature& f) const override;
  bool guided() const override { return false; }  // cv::ORB's pyramid is not the accelerator's
};

}  // namespace eslam::slam
