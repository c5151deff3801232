#include "slam/motion_model.h"

#include <stdexcept>

namespace eslam::slam {

void MotionModel::push(const Pose& T_c_w) { poses_.push_back(T_c_w); }

void MotionModel::correct_last(const Pose& T_c_w) {
  if (poses_.empty()) throw std::runtime_error("motion model: no pose to correct");
  const Pose W = T_c_w.inverse() * poses_.back();  // T_w_c(new) T_c_w(old)
  if (poses_.size() >= 2) poses_[poses_.size() - 2] = poses_[poses_.size() - 2] * W.inverse();
  poses_.back() = T_c_w;
}

Pose MotionModel::velocity(size_t known_frames) const {
  if (known_frames > poses_.size())
    throw std::runtime_error("motion model: asked about " + std::to_string(known_frames) +
                             " known poses but has " + std::to_string(poses_.size()));
  if (known_frames < 2) return Pose::Identity();
  return poses_[known_frames - 1] * poses_[known_frames - 2].inverse();
}

std::optional<Pose> MotionModel::last(size_t known_frames) const {
  if (known_frames > poses_.size())
    throw std::runtime_error("motion model: asked about " + std::to_string(known_frames) +
                             " known poses but has " + std::to_string(poses_.size()));
  if (known_frames == 0) return std::nullopt;
  return poses_[known_frames - 1];
}

std::optional<Pose> MotionModel::predict(size_t frame, size_t known_frames) const {
  if (known_frames == 0) return std::nullopt;
  if (frame < known_frames)
    throw std::runtime_error("motion model: frame " + std::to_string(frame) +
                             " is not after the known ones");
  const Pose V = velocity(known_frames);
  Pose T = poses_[known_frames - 1];
  for (size_t n = known_frames - 1; n < frame; ++n) T = V * T;
  return T;
}

}  // namespace eslam::slam
