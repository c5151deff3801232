// A smooth hand-held-like camera path through the scene's camera region:
// every coordinate (x, y, z, yaw, pitch, roll) is a sum of three sinusoids of
// 0.1-0.6 Hz with seeded frequencies and phases, so the path is bounded (the
// camera never leaves the region, however long the sequence) and moves 1-3 cm
// and about a degree per frame at 30 Hz.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace eslam::synth {

struct Scene;

struct TrajectoryOptions {
  int frames = 120;
  double fps = 30;
  double yaw_amplitude_rad = 0.55;  // about the scene's heading
  double pitch_mean_rad = -0.08;    // slightly down (negative: looking down)
  double pitch_amplitude_rad = 0.10;
  double roll_amplitude_rad = 0.08;
};

// Camera to world, T_w_c, TUM's camera axes: x right, y down, z forward.
// Throws std::runtime_error for frames < 1 or fps <= 0.
std::vector<Eigen::Isometry3d> hand_held_trajectory(const Scene& scene, uint64_t seed,
                                                    const TrajectoryOptions& options = {});

// The camera-to-world rotation of a camera looking along heading `yaw` (about
// world z up, 0 = +x), `pitch` up, then rolled by `roll` about its optical axis.
Eigen::Matrix3d look_rotation(double yaw, double pitch, double roll);

}  // namespace eslam::synth
