// A TUM RGB-D sequence as a FrameSource: the associated RGB-depth pairs of
// dataset/tum_sequence.h, loaded with the camera's depth factor.
//
// A frame whose files cannot be used throws BadFrameError naming the file
// (dataset/bad_frame.h: missing, undecodable, 8-bit depth, depth of another
// size than its RGB image), and so does an RGB image of another size than the
// camera once a frame of the camera's size has loaded. The first frame that
// loads at all decides: if it is not of the camera's size, that is the
// settings' fault, not the frame's, and a plain std::runtime_error ("check
// --settings") stops the run.
#pragma once

#include "camera/camera.h"
#include "dataset/tum_sequence.h"
#include "slam/runner.h"

namespace eslam::slam {

class TumFrameSource : public FrameSource {
 public:
  // The first `limit` frames of `sequence` (all when limit is 0 or larger).
  TumFrameSource(const TumSequence& sequence, const Camera& camera, size_t limit = 0);

  size_t size() const override { return count_; }
  SlamInput load(size_t index) override;

 private:
  const TumSequence& sequence_;
  double depth_factor_;
  int width_, height_;     // the camera's image size
  std::string camera_name_;
  bool size_seen_ = false;  // a frame of the camera's size has loaded
  size_t count_;
};

}  // namespace eslam::slam
