#include "synth/plane_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "synth/texture.h"

namespace eslam::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Reference pixel (x, y) shows the texture at origin_m + ((x, y) - image
// centre) * distance / focal: the plane point on its ray.
GreyImage render(const Texture& texture, const PlaneViewOptions& o, double origin_m, double cx,
                 double cy, double angle_rad) {
  const double mid_x = 0.5 * o.width, mid_y = 0.5 * o.height;
  GreyImage img(o.width, o.height);
  const double metres_per_px = o.distance_m / o.focal_px;
  // Rotated view pixel q' shows reference point c + R(-angle) (q' - c).
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const int n = o.supersampling;
  for (int y = 0; y < o.height; ++y) {
    for (int x = 0; x < o.width; ++x) {
      float sum = 0;
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const double px = x + (i + 0.5) / n - 0.5, py = y + (j + 0.5) / n - 0.5;
          double qx = px - mid_x, qy = py - mid_y;  // angle 0: exactly the reference
          if (angle_rad != 0) {
            const double dx = px - cx, dy = py - cy;
            qx = cx + c * dx + s * dy - mid_x;
            qy = cy - s * dx + c * dy - mid_y;
          }
          sum += texture.sample(origin_m + qx * metres_per_px, origin_m + qy * metres_per_px);
        }
      }
      img.at(x, y) = static_cast<uint8_t>(std::clamp(std::lround(sum / (n * n)), 0L, 255L));
    }
  }
  return img;
}

}  // namespace

PlaneViewPair render_rotated_plane(const PlaneViewOptions& options, double centre_x,
                                   double centre_y, double angle_deg) {
  check_image_size(options.width, options.height);
  if (!(options.focal_px > 0) || !(options.distance_m > 0) || options.supersampling < 1 ||
      options.supersampling > 8)
    throw std::runtime_error(
        "synth plane view: focal length and distance must be > 0 and supersampling 1..8");
  // A rotation about a point inside the image shows reference points at most
  // one image diagonal from the image centre. The patch does not depend on the
  // centre or angle, so every call shows the same reference view.
  const double reach_px = std::hypot(options.width, options.height) + 4;
  const double origin_m = reach_px * options.distance_m / options.focal_px;
  TextureStyle style;
  style.texel_m = 0.003;  // shapes of 6-50 px at the default 1.2 m
  style.shapes_per_m2 = 150;
  style.min_size_m = 0.015;
  style.max_size_m = 0.12;
  const Texture texture(2 * origin_m, 2 * origin_m, options.seed, style);
  PlaneViewPair pair;
  pair.reference = render(texture, options, origin_m, centre_x, centre_y, 0);
  pair.rotated = render(texture, options, origin_m, centre_x, centre_y, angle_deg * kPi / 180);
  return pair;
}

}  // namespace eslam::synth
