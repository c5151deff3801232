// Procedural grey textures for the synthetic scene, defined in surface
// coordinates (metres), so a surface looks the same from every view:
//   1. a smooth random field: value noise (random greys on square lattices of
//      9, 3.5 and 1.3 cm, smoothly interpolated) around a seeded base grey;
//   2. seeded random shapes painted over each other: axis-aligned and rotated
//      rectangles and ellipses of other greys, each with its own small
//      gradient and half the field's relief (corners, T-junctions and edges
//      for FAST; nothing periodic, and no two corners alike for BRIEF);
//   3. a fine per-texel noise.
// Rasterised once at `texel_m` into bytes; sampled bilinearly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace eslam::synth {

struct TextureStyle {
  double texel_m = 0.005;     // raster step
  double shapes_per_m2 = 60;  // shapes per square metre
  double min_size_m = 0.025;  // shape side / diameter, log-uniform in [min, max]
  double max_size_m = 0.30;
  int field_amplitude = 45;  // +- grey levels of the smooth field (all octaves)
  int noise_amplitude = 5;   // per-texel uniform noise, +- grey levels
};

class Texture {
 public:
  Texture() = default;
  // A width_m x height_m patch. Throws std::runtime_error for a non-positive
  // size or texel.
  Texture(double width_m, double height_m, uint64_t seed, const TextureStyle& style = {});

  // Grey level 0..255 at surface coordinates (u, v) in metres, bilinear;
  // coordinates outside the patch are clamped to its border.
  float sample(double u, double v) const {
    double x = u * inverse_texel_, y = v * inverse_texel_;
    x = x < 0 ? 0 : (x > max_x_ ? max_x_ : x);
    y = y < 0 ? 0 : (y > max_y_ ? max_y_ : y);
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const auto fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
    const uint8_t* p = texels_.data() + static_cast<size_t>(y0) * columns_ + x0;
    const float top = p[0] + fx * (p[1] - p[0]);
    const float bottom = p[columns_] + fx * (p[columns_ + 1] - p[columns_]);
    return top + fy * (bottom - top);
  }

  int columns() const { return columns_; }
  int rows() const { return rows_; }

 private:
  int columns_ = 0, rows_ = 0;
  double inverse_texel_ = 1;
  double max_x_ = 0, max_y_ = 0;  // largest sample coordinate keeping x0 + 1, y0 + 1 inside
  std::vector<uint8_t> texels_;   // rows_ x columns_, row-major
};

}  // namespace eslam::synth
