// Ray-cast rendering of the synthetic scene through an undistorted pinhole
// camera (pixel centres at integer coordinates):
//   intensity: the mean of 2x2 rays at (u +- 1/4, v +- 1/4), each the texture
//              grey of the surface hit times a mild Lambert shade
//              (0.72 + 0.28 max(0, n.l), a fixed light direction);
//   depth:     of the ray through the pixel centre, exactly: the hit's z in the
//              camera frame (distance along the optical axis), in metres.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "common/image.h"

namespace eslam::synth {

struct Scene;

struct Intrinsics {
  int width = 640, height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

// TUM freiburg1's published pinhole calibration (the distortion left out).
Intrinsics freiburg1_intrinsics();

struct View {
  GreyImage grey;
  std::vector<double> depth_m;  // width * height, row-major; 0 = nothing hit
  double depth_at(int x, int y) const { return depth_m[static_cast<size_t>(y) * grey.width + x]; }
};

// T_w_c: camera to world, TUM axes (x right, y down, z forward). The camera
// must be inside the room and outside every box. Throws std::runtime_error for
// an image size outside the accelerator's range or a non-positive focal length.
View render_view(const Scene& scene, const Intrinsics& camera, const Eigen::Isometry3d& T_w_c);

// Where a world point lands: pixel (u, v) and camera z; false when z <= 0.
bool project(const Intrinsics& camera, const Eigen::Isometry3d& T_w_c, const Eigen::Vector3d& p_w,
             Eigen::Vector2d* pixel, double* z_c);

}  // namespace eslam::synth
