#include "slam/rolling_shutter.h"

#include <Eigen/Geometry>
#include <stdexcept>

namespace eslam::slam {

Eigen::Vector3d angular_velocity(const Pose& V, double dt) {
  if (!(dt > 0)) throw std::runtime_error("angular_velocity: the interval must be > 0 s");
  const Eigen::AngleAxisd aa(V.rotation());
  return aa.angle() / dt * aa.axis();
}

double row_time_s(const Camera& camera, double raw_row) {
  return camera.readout_s * (raw_row / (camera.height - 1) - 0.5);
}

void rectify_rolling_shutter(Frame& frame, const Camera& camera, const Eigen::Vector3d& omega_c) {
  if (camera.readout_s == 0 || camera.height < 2) return;
  for (Eigen::Vector2d& uv : frame.uv) {
    const double tau = row_time_s(camera, camera.distort(uv.x(), uv.y()).y);
    const Eigen::Vector3d turn = -tau * omega_c;  // Exp(-omega tau)
    const double angle = turn.norm();
    if (angle == 0) continue;
    const Eigen::Vector3d bearing((uv.x() - camera.cx) / camera.fx,
                                  (uv.y() - camera.cy) / camera.fy, 1.0);
    const Eigen::Vector3d b = Eigen::AngleAxisd(angle, turn / angle) * bearing;
    if (!(b.z() > 0)) continue;  // a turn of 90 degrees or more: not a rolling shutter's
    uv = {camera.fx * b.x() / b.z() + camera.cx, camera.fy * b.y() / b.z() + camera.cy};
  }
}

}  // namespace eslam::slam
