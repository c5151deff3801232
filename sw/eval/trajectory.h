// Trajectory files in the TUM format: one pose per line,
//   timestamp tx ty tz qx qy qz qw
// the pose of the camera in the world (T_w_c: p_w = q * p_c + t), '#' lines
// are comments. groundtruth.txt and the SLAM output use it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace eslam {

struct StampedPose {
  double timestamp = 0;
  std::string timestamp_text;                   // as read, written back unchanged; may be empty
  Eigen::Vector3d t = Eigen::Vector3d::Zero();  // t_w_c
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // q_w_c, unit
};

// In file order. Separators are spaces, tabs or commas (as the TUM scripts
// accept). Throws std::runtime_error naming file:line for a missing file, a
// line without 8 numbers, a non-finite value or a quaternion whose norm is not
// 1 +- 0.01 (it is then normalised).
std::vector<StampedPose> read_trajectory(const std::string& path);

// Same format with a header comment; the timestamp is timestamp_text when set,
// else printed with 6 decimals. Throws std::runtime_error when the file cannot
// be written.
void write_trajectory(const std::string& path, const std::vector<StampedPose>& poses);

// The pose as a 4x4 rigid transform.
Eigen::Isometry3d to_isometry(const StampedPose& pose);

}  // namespace eslam
