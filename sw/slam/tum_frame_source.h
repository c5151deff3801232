// A TUM RGB-D sequence as a FrameSource: the associated RGB-depth pairs of
// dataset/tum_sequence.h, loaded with the camera's depth factor.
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
  size_t count_;
};

}  // namespace eslam::slam
