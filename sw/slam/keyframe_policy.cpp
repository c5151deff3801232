#include "slam/keyframe_policy.h"

namespace eslam::slam {

bool is_keyframe(const KeyFrameInputs& in, const KeyFrameConfig& config) {
  const Pose T_kf_c = in.T_w_kf.inverse() * in.T_w_c;
  if (T_kf_c.translation().norm() > config.min_translation_m) return true;
  if (rotation_angle(T_kf_c) > config.min_rotation_rad) return true;
  if (in.tracked < config.min_tracked) return true;
  return in.frames_since_keyframe >= config.max_interval;
}

}  // namespace eslam::slam
