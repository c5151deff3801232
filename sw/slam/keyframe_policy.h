// When a tracked frame becomes a key frame (paper section 2.1: "the
// translation or rotation of the camera is larger than a threshold"), plus the
// usual guards: too few tracked points, or too long since the last key frame.
#pragma once

#include "slam/pose.h"

namespace eslam::slam {

struct KeyFrameConfig {
  double min_translation_m = 0.08;
  double min_rotation_rad = 0.14;  // 8 degrees
  int min_tracked = 120;           // fewer inliers than this: key frame
  int max_interval = 20;           // frames since the last key frame
};

struct KeyFrameInputs {
  Pose T_w_c = Pose::Identity();   // this frame
  Pose T_w_kf = Pose::Identity();  // the last key frame
  int tracked = 0;                 // pose-optimisation inliers
  int frames_since_keyframe = 0;
};

bool is_keyframe(const KeyFrameInputs& in, const KeyFrameConfig& config);

}  // namespace eslam::slam
