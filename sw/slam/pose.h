// Rigid transforms of the SLAM code. T_a_b maps coordinates in frame b to
// frame a (p_a = T_a_b * p_b); frames: w world, c camera (z forward, x right,
// y down, as OpenCV and TUM use).
#pragma once

#include <Eigen/Geometry>

namespace eslam::slam {

using Pose = Eigen::Isometry3d;

// Rotation angle of a pose's rotation part, radians in [0, pi].
inline double rotation_angle(const Pose& T) { return Eigen::AngleAxisd(T.rotation()).angle(); }

}  // namespace eslam::slam
