#include "slam/motion_model.h"

#include <stdexcept>

namespace eslam::slam {

namespace {

// The rotation part of T made orthonormal again when rounding has moved it
// more than 1e-9 from a rotation. A lost frame pushes the model's own
// prediction V T, with V from the two poses before it, so a run of lost
// frames feeds the model its own output, and the drift of the rotation part
// doubled every frame or two: after about 60 lost frames the poses ran to inf
// and NaN. The poses PE and PO give are orthonormal to about 1e-15 and are
// kept bit for bit.
Pose rigid(const Pose& T) {
  const Eigen::Matrix3d R = T.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() <= 1e-9) return T;
  Pose out = T;
  out.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  return out;
}

}  // namespace

void MotionModel::push(const Pose& T_c_w) {
  if (!T_c_w.matrix().allFinite())
    throw std::runtime_error(
        "motion model: a frame pose that is not finite (inf or NaN) was pushed: an internal "
        "error, please report it with the sequence");
  poses_.push_back(rigid(T_c_w));
}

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
