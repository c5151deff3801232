// A TUM RGB-D sequence folder: rgb.txt, depth.txt and (optionally)
// groundtruth.txt, with the RGB frames paired to depth frames as TUM's
// associate.py pairs them (eval/associate.h: offset 0, max_difference 0.02 s).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/image.h"
#include "dataset/bad_frame.h"
#include "eval/trajectory.h"

namespace eslam {

struct RgbdFrameInfo {
  double timestamp = 0;        // of the RGB image
  std::string timestamp_text;  // of the RGB image, as written in rgb.txt
  std::string rgb_path;        // DIR + "/" + the listed path (absolute or relative to cwd)
  std::string depth_path;
  double depth_timestamp = 0;
};

class TumSequence {
 public:
  // Reads DIR/rgb.txt, DIR/depth.txt and DIR/groundtruth.txt when present.
  // Throws std::runtime_error naming file:line for a malformed line, a missing
  // list, or a sequence where no RGB frame has a depth frame within 0.02 s.
  explicit TumSequence(const std::string& dir);

  const std::string& dir() const { return dir_; }
  // Associated RGB-depth pairs, sorted by RGB timestamp. RGB frames without a
  // depth frame within 0.02 s are left out.
  const std::vector<RgbdFrameInfo>& frames() const { return frames_; }
  size_t rgb_count() const { return rgb_count_; }  // lines of rgb.txt

  bool has_groundtruth() const { return !groundtruth_path_.empty(); }
  const std::string& groundtruth_path() const { return groundtruth_path_; }     // "" if none
  const std::vector<StampedPose>& groundtruth() const { return groundtruth_; }  // empty if none

  // "freiburg1" / "freiburg2" / "freiburg3" when the folder is named
  // rgbd_dataset_freiburgN..., else "".
  std::string camera_name() const;

 private:
  std::string dir_;
  std::vector<RgbdFrameInfo> frames_;
  size_t rgb_count_ = 0;
  std::string groundtruth_path_;
  std::vector<StampedPose> groundtruth_;
};

struct RgbdFrame {
  double timestamp = 0;
  std::string timestamp_text;
  GreyImage grey;
  cv::Mat depth_m;  // CV_32F, metres, 0 = no reading; same size as grey
};

// Grey through eslam::load_grey_image (io/image_io.h); depth = PNG value /
// depth_factor. Throws BadFrameError (dataset/bad_frame.h: the frame's own
// files) naming the file when the RGB image is missing, undecodable or not an
// 8-bit image, or the depth image is missing, undecodable, not 16-bit single
// channel, or of another size than the RGB image; std::runtime_error for
// depth_factor <= 0 (the camera's, not the frame's).
RgbdFrame load_rgbd_frame(const RgbdFrameInfo& info, double depth_factor);

}  // namespace eslam
