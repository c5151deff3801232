#include "synth/renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "synth/scene.h"

namespace eslam::synth {
namespace {

// Pixels whose rays may hit box b: its projected corners' bounding box plus
// a margin, or the whole image when a corner is not in front of the camera.
struct PixelRect {
  double x0, y0, x1, y1;
};

std::vector<PixelRect> box_rects(const Scene& scene, const Intrinsics& camera,
                                 const Eigen::Isometry3d& T_w_c) {
  std::vector<PixelRect> rects;
  for (const Box& box : scene.boxes) {
    PixelRect r{1e300, 1e300, -1e300, -1e300};
    for (int c = 0; c < 8; ++c) {
      Eigen::Vector2d px;
      double z = 0;
      if (!project(camera, T_w_c, box_corner(box, c), &px, &z) || z < 1e-3) {
        r = {-1e300, -1e300, 1e300, 1e300};
        break;
      }
      r = {std::min(r.x0, px.x()), std::min(r.y0, px.y()), std::max(r.x1, px.x()),
           std::max(r.y1, px.y())};
    }
    rects.push_back({r.x0 - 2, r.y0 - 2, r.x1 + 2, r.y1 + 2});
  }
  return rects;
}

// The Lambert shade of each surface (its normal is fixed: room faces are seen
// from inside, box faces from outside).
std::vector<float> surface_shades(const Scene& scene) {
  std::vector<float> shade(scene.textures.size());
  for (size_t s = 0; s < shade.size(); ++s) {
    const int face = static_cast<int>(s % 6);
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    normal[face / 2] = ((face % 2 == 1) == (s >= 6)) ? 1.0 : -1.0;
    shade[s] = static_cast<float>(0.72 + 0.28 * std::max(0.0, normal.dot(scene.light_dir)));
  }
  return shade;
}

}  // namespace

Intrinsics freiburg1_intrinsics() {
  Intrinsics c;
  c.fx = 517.306408;
  c.fy = 516.469215;
  c.cx = 318.643040;
  c.cy = 255.313989;
  return c;
}

View render_view(const Scene& scene, const Intrinsics& camera, const Eigen::Isometry3d& T_w_c) {
  check_image_size(camera.width, camera.height);
  if (!(camera.fx > 0) || !(camera.fy > 0))
    throw std::runtime_error("synth render: focal lengths must be > 0");
  View view;
  view.grey = GreyImage(camera.width, camera.height);
  view.depth_m.assign(static_cast<size_t>(camera.width) * camera.height, 0.0);
  const Eigen::Matrix3d R = T_w_c.linear();
  const Eigen::Vector3d origin = T_w_c.translation();
  // World direction of the camera ray (x, y, 1): R (x, y, 1), linear in x and y.
  const Eigen::Vector3d step_u = R.col(0) / camera.fx, step_v = R.col(1) / camera.fy;
  const Eigen::Vector3d base = R.col(2) - camera.cx * step_u - camera.cy * step_v;
  constexpr double kSub[2] = {-0.25, 0.25};
  // A box is a convex solid: a ray can only hit it inside its corners' projection.
  const std::vector<PixelRect> rects = box_rects(scene, camera, T_w_c);
  const std::vector<float> shade = surface_shades(scene);
  Hit hit;
  for (int v = 0; v < camera.height; ++v) {
    uint32_t row_mask = 0;
    for (size_t b = 0; b < rects.size(); ++b)
      if (rects[b].y0 <= v && v <= rects[b].y1) row_mask |= 1u << b;
    for (int u = 0; u < camera.width; ++u) {
      uint32_t mask = 0;
      for (size_t b = 0; b < rects.size(); ++b)
        if (((row_mask >> b) & 1u) && rects[b].x0 <= u && u <= rects[b].x1) mask |= 1u << b;
      const Eigen::Vector3d centre =
          base + static_cast<double>(u) * step_u + static_cast<double>(v) * step_v;
      // The camera z of the hit: the ray is (x, y, 1) in the camera frame.
      if (cast_ray(scene, origin, centre, &hit, mask))
        view.depth_m[static_cast<size_t>(v) * camera.width + u] = hit.t;
      float sum = 0;
      for (const double dv : kSub)
        for (const double du : kSub)
          if (cast_ray(scene, origin, centre + du * step_u + dv * step_v, &hit, mask))
            sum += scene.textures[static_cast<size_t>(hit.surface)].sample(hit.u, hit.v) *
                   shade[static_cast<size_t>(hit.surface)];
      view.grey.at(u, v) = static_cast<uint8_t>(std::clamp(0.25f * sum + 0.5f, 0.0f, 255.0f));
    }
  }
  return view;
}

bool project(const Intrinsics& camera, const Eigen::Isometry3d& T_w_c, const Eigen::Vector3d& p_w,
             Eigen::Vector2d* pixel, double* z_c) {
  const Eigen::Vector3d p_c = T_w_c.inverse() * p_w;
  *z_c = p_c.z();
  if (!(p_c.z() > 0)) return false;
  *pixel = Eigen::Vector2d(camera.fx * p_c.x() / p_c.z() + camera.cx,
                           camera.fy * p_c.y() / p_c.z() + camera.cy);
  return true;
}

}  // namespace eslam::synth
