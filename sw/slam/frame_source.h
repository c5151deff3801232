// Where the SLAM's frames come from (a TUM sequence, synthetic frames in
// tests): one grey image and its depth map per frame, in order.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>

#include "common/image.h"
#include "dataset/bad_frame.h"

namespace eslam::slam {

struct SlamInput {
  double timestamp = 0;
  std::string timestamp_text;
  GreyImage grey;
  cv::Mat depth_m;  // CV_32F metres, 0 = none; empty: no depth
};

// load() is called one call at a time, but not always on the thread that
// called run_slam: with the pipeline a prefetching thread of its own loads
// the frames in order (frame_prefetcher.h). So load() may touch only the
// source's own state.
//
// load() throws eslam::BadFrameError (dataset/bad_frame.h) when the frame's
// own files cannot be used: the runner skips that frame (or, strict, stops
// there) and goes on with the next. Any other exception stops the run.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual size_t size() const = 0;
  virtual SlamInput load(size_t index) = 0;
};

}  // namespace eslam::slam
