// Constant-velocity motion model: the prior for the next poses. With the last
// two poses T_c_w(m-1), T_c_w(m) the velocity is V = T_c_w(m) T_c_w(m-1)^-1,
// and frame m + n is predicted at V^n T_c_w(m).
#pragma once

#include <optional>
#include <vector>

#include "slam/pose.h"

namespace eslam::slam {

class MotionModel {
 public:
  // Appends the pose of the next frame (T_c_w), its rotation part made
  // orthonormal again when rounding has moved it by more than 1e-9 (a long run
  // of lost frames pushes predictions from predictions). Throws
  // std::runtime_error for a pose that is not finite.
  void push(const Pose& T_c_w);
  size_t known() const { return poses_.size(); }
  // Replaces the last pose by T_c_w and moves the one before it by the same
  // change of the camera in the world, so the velocity stays (for a key frame
  // that local BA moved).
  void correct_last(const Pose& T_c_w);
  // Prediction of frame `frame` from the poses of frames < known_frames only
  // (known_frames <= known()); nullopt when no pose is known. One known pose
  // predicts standing still.
  std::optional<Pose> predict(size_t frame, size_t known_frames) const;
  // The pose of frame known_frames - 1 (the constant-pose prediction);
  // nullopt when no pose is known.
  std::optional<Pose> last(size_t known_frames) const;
  // Velocity V between frames known_frames - 2 and known_frames - 1.
  Pose velocity(size_t known_frames) const;

 private:
  std::vector<Pose> poses_;  // T_c_w per frame
};

}  // namespace eslam::slam
