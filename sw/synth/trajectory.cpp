#include "synth/trajectory.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "synth/random.h"
#include "synth/scene.h"

namespace eslam::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

// amplitude * sum_i w_i sin(2 pi f_i t + phase_i), |.| <= amplitude.
class Wobble {
 public:
  Wobble(double amplitude, SplitMix64* rng) : amplitude_(amplitude) {
    constexpr double kBase[3] = {0.13, 0.29, 0.51};  // Hz, not harmonics of each other
    for (int i = 0; i < 3; ++i) {
      frequency_[i] = kBase[i] * rng->uniform(0.8, 1.2);
      phase_[i] = rng->uniform(0, 2 * kPi);
    }
  }
  double operator()(double t) const {
    constexpr double kWeight[3] = {0.6, 0.3, 0.1};
    double s = 0;
    for (int i = 0; i < 3; ++i) s += kWeight[i] * std::sin(2 * kPi * frequency_[i] * t + phase_[i]);
    return amplitude_ * s;
  }

 private:
  double amplitude_;
  double frequency_[3] = {}, phase_[3] = {};
};

}  // namespace

Eigen::Matrix3d look_rotation(double yaw, double pitch, double roll) {
  const Eigen::Vector3d forward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                std::sin(pitch));
  const Eigen::Vector3d right0 = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down0 = forward.cross(right0);
  Eigen::Matrix3d R;
  R.col(0) = std::cos(roll) * right0 + std::sin(roll) * down0;
  R.col(1) = -std::sin(roll) * right0 + std::cos(roll) * down0;
  R.col(2) = forward;
  return R;
}

std::vector<Eigen::Isometry3d> hand_held_trajectory(const Scene& scene, uint64_t seed,
                                                    const TrajectoryOptions& options) {
  if (options.frames < 1 || !(options.fps > 0))
    throw std::runtime_error("synth trajectory: frames (" + std::to_string(options.frames) +
                             ") must be >= 1 and fps (" + std::to_string(options.fps) + ") > 0");
  SplitMix64 rng(derive_seed(seed, 2000));
  const Wobble x(scene.camera_extent.x(), &rng), y(scene.camera_extent.y(), &rng),
      z(scene.camera_extent.z(), &rng);
  const Wobble yaw(options.yaw_amplitude_rad, &rng), pitch(options.pitch_amplitude_rad, &rng),
      roll(options.roll_amplitude_rad, &rng);
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(static_cast<size_t>(options.frames));
  for (int k = 0; k < options.frames; ++k) {
    const double t = k / options.fps;
    Eigen::Isometry3d T_w_c = Eigen::Isometry3d::Identity();
    T_w_c.linear() =
        look_rotation(scene.heading_rad + yaw(t), options.pitch_mean_rad + pitch(t), roll(t));
    T_w_c.translation() = scene.camera_centre + Eigen::Vector3d(x(t), y(t), z(t));
    poses.push_back(T_w_c);
  }
  return poses;
}

}  // namespace eslam::synth
