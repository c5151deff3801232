// Rolling-shutter rectification of a frame's features. A rolling-shutter
// camera (the Kinect's colour camera among them) exposes its rows one after
// the other: raw row v at
//   tau(v) = readout_s * (v / (height - 1) - 1/2)
// seconds after the middle row, whose time the frame's pose and time stamp
// stand for. A camera turning at omega (rad/s, in its own frame) sees a point
// at tau at p_c(tau) = Exp(omega tau) p_c(0), to first order in its
// translation, so rectification turns each feature's bearing back by
// Exp(-omega tau): its uv becomes where the camera of the middle row would
// have seen it, and every later stage (PE, PO, MU's new points, BA) works with
// one pose a frame. Rotation only: at fr1/rpy's 1.5 rad/s and a 17 ms readout,
// the rotation moves a feature by up to 7 px from the middle row, a
// translation of 0.1 m/s at 1 m by 0.8 mm, under 0.5 px.
#pragma once

#include <Eigen/Core>

#include "camera/camera.h"
#include "slam/frame.h"
#include "slam/pose.h"

namespace eslam::slam {

// The angular velocity (rad/s, camera frame) of a camera whose motion over dt
// seconds is V = T_c_w(t + dt) T_c_w(t)^-1 (MotionModel::velocity): the
// rotation vector of V's rotation over dt. dt must be > 0.
Eigen::Vector3d angular_velocity(const Pose& V, double dt);

// tau(v) above: the time (s) raw row v is exposed after the middle row.
double row_time_s(const Camera& camera, double raw_row);

// Moves each feature's uv (undistorted level-0 pixel) to the middle row's
// time, as above; the raw row of a feature is where camera.distort() puts its
// uv. Nothing moves when camera.readout_s is 0. The depth readings stay: they
// come from the depth camera, whose own timing this does not model.
void rectify_rolling_shutter(Frame& frame, const Camera& camera, const Eigen::Vector3d& omega_c);

}  // namespace eslam::slam
