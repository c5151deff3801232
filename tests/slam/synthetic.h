// Synthetic scenes with known truth for the SLAM tests.
#pragma once

#include <random>
#include <vector>

#include "camera/camera.h"
#include "slam/map.h"
#include "slam/pose.h"

namespace eslam::slam::test {

// The freiburg1 intrinsics without distortion.
inline Camera pinhole_camera() { return Camera{"synthetic", 640, 480, 517.3, 516.5, 318.6, 255.3}; }

struct Scene {
  std::vector<Eigen::Vector2d> uv;   // observations in the camera
  std::vector<Eigen::Vector3d> p_w;  // the points
  std::vector<bool> outlier;
};

// n points 1..4 m in front of a camera at T_c_w, seen with Gaussian pixel noise;
// the first outlier_fraction * n observations are moved to random pixels.
inline Scene make_scene(const Pose& T_c_w, const Camera& cam, int n, double outlier_fraction,
                        double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(20, cam.width - 20), uy(20, cam.height - 20),
      uz(1.0, 4.0);
  std::normal_distribution<double> noise(0, noise_px);
  Scene s;
  const Pose T_w_c = T_c_w.inverse();
  const int outliers = static_cast<int>(outlier_fraction * n);
  for (int i = 0; i < n; ++i) {
    const double u = ux(rng), v = uy(rng), z = uz(rng);
    const Eigen::Vector3d p_c((u - cam.cx) / cam.fx * z, (v - cam.cy) / cam.fy * z, z);
    s.p_w.push_back(T_w_c * p_c);
    if (i < outliers) {
      s.uv.emplace_back(ux(rng), uy(rng));
      s.outlier.push_back(true);
    } else {
      s.uv.emplace_back(u + noise(rng), v + noise(rng));
      s.outlier.push_back(false);
    }
  }
  return s;
}

inline Pose make_pose(double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// The pure rotation Exp(rotation_vector) (the identity for a zero vector).
inline Pose rotation_pose(const Eigen::Vector3d& rotation_vector) {
  Pose T = Pose::Identity();
  const double angle = rotation_vector.norm();
  if (angle != 0) T.linear() = Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
  return T;
}

// A map point that projects to pixel (u, v) at depth z for the identity pose.
inline MapPoint point_at(const Camera& cam, double u, double v, double z, const Descriptor& d) {
  MapPoint p;
  p.p_w = {(u - cam.cx) / cam.fx * z, (v - cam.cy) / cam.fy * z, z};
  p.descriptor = d;
  return p;
}

}  // namespace eslam::slam::test
