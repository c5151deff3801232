#include "slam/tum_frame_source.h"

#include <stdexcept>

namespace eslam::slam {

TumFrameSource::TumFrameSource(const TumSequence& sequence, const Camera& camera, size_t limit)
    : sequence_(sequence), depth_factor_(camera.depth_factor) {
  const size_t all = sequence.frames().size();
  count_ = (limit == 0 || limit > all) ? all : limit;
}

SlamInput TumFrameSource::load(size_t index) {
  if (index >= count_)
    throw std::runtime_error("frame " + std::to_string(index) + " of " + sequence_.dir() +
                             " requested but there are " + std::to_string(count_));
  RgbdFrame f = load_rgbd_frame(sequence_.frames()[index], depth_factor_);
  SlamInput in;
  in.timestamp = f.timestamp;
  in.timestamp_text = f.timestamp_text;
  in.grey = std::move(f.grey);
  in.depth_m = f.depth_m;
  return in;
}

}  // namespace eslam::slam
