#include "slam/tum_frame_source.h"

#include <stdexcept>

namespace eslam::slam {

TumFrameSource::TumFrameSource(const TumSequence& sequence, const Camera& camera, size_t limit)
    : sequence_(sequence),
      depth_factor_(camera.depth_factor),
      width_(camera.width),
      height_(camera.height),
      camera_name_(camera.name) {
  const size_t all = sequence.frames().size();
  count_ = (limit == 0 || limit > all) ? all : limit;
}

SlamInput TumFrameSource::load(size_t index) {
  if (index >= count_)
    throw std::runtime_error("frame " + std::to_string(index) + " of " + sequence_.dir() +
                             " requested but there are " + std::to_string(count_));
  const RgbdFrameInfo& info = sequence_.frames()[index];
  RgbdFrame f = load_rgbd_frame(info, depth_factor_);
  if (f.grey.width != width_ || f.grey.height != height_) {
    const std::string what = "RGB image " + info.rgb_path + " is " + std::to_string(f.grey.width) +
                             "x" + std::to_string(f.grey.height) + " but camera '" + camera_name_ +
                             "' ";
    const std::string size = std::to_string(width_) + "x" + std::to_string(height_);
    if (size_seen_)
      throw BadFrameError(what + "and the frames before it are " + size, info.timestamp_text);
    throw std::runtime_error(what + "is " + size +
                             " (the first frame that loads): check --settings");
  }
  size_seen_ = true;
  SlamInput in;
  in.timestamp = f.timestamp;
  in.timestamp_text = f.timestamp_text;
  in.grey = std::move(f.grey);
  in.depth_m = f.depth_m;
  return in;
}

}  // namespace eslam::slam
