#include "synth/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "synth/random.h"

namespace eslam::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Random values on a square lattice of `spacing` metres, interpolated with a
// smoothstep: continuous, band-limited around the spacing, not periodic.
class ValueNoise {
 public:
  ValueNoise(double width_m, double height_m, double spacing_m, SplitMix64* rng)
      : inverse_spacing_(1.0 / spacing_m),
        columns_(static_cast<int>(std::ceil(width_m / spacing_m)) + 2),
        rows_(static_cast<int>(std::ceil(height_m / spacing_m)) + 2),
        values_(static_cast<size_t>(columns_) * rows_) {
    for (float& v : values_) v = static_cast<float>(rng->uniform(-1, 1));
  }
  float operator()(double u, double v) const {
    const double x = std::max(0.0, u * inverse_spacing_), y = std::max(0.0, v * inverse_spacing_);
    const int x0 = std::min(static_cast<int>(x), columns_ - 2);
    const int y0 = std::min(static_cast<int>(y), rows_ - 2);
    const double fx = smooth(x - x0), fy = smooth(y - y0);
    const float* p = values_.data() + static_cast<size_t>(y0) * columns_ + x0;
    const double top = p[0] + fx * (p[1] - p[0]);
    const double bottom = p[columns_] + fx * (p[columns_ + 1] - p[columns_]);
    return static_cast<float>(top + fy * (bottom - top));
  }

 private:
  static double smooth(double t) { return t * t * (3 - 2 * t); }
  double inverse_spacing_;
  int columns_, rows_;
  std::vector<float> values_;
};

}  // namespace

Texture::Texture(double width_m, double height_m, uint64_t seed, const TextureStyle& style) {
  if (!(width_m > 0) || !(height_m > 0) || !(style.texel_m > 0))
    throw std::runtime_error("synth texture: size " + std::to_string(width_m) + " x " +
                             std::to_string(height_m) + " m and texel " +
                             std::to_string(style.texel_m) + " m must be > 0");
  const double texel = style.texel_m;
  inverse_texel_ = 1.0 / texel;
  columns_ = static_cast<int>(std::ceil(width_m * inverse_texel_)) + 2;
  rows_ = static_cast<int>(std::ceil(height_m * inverse_texel_)) + 2;
  max_x_ = std::nextafter(columns_ - 1.0, 0.0);
  max_y_ = std::nextafter(rows_ - 1.0, 0.0);
  SplitMix64 rng(seed);

  // 1. The smooth field around a base grey.
  const double base = rng.uniform(90, 165);
  const ValueNoise coarse(width_m, height_m, 0.09, &rng), middle(width_m, height_m, 0.035, &rng),
      fine(width_m, height_m, 0.013, &rng);
  const double a = style.field_amplitude;
  std::vector<float> field(static_cast<size_t>(columns_) * rows_), grey(field.size());
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < columns_; ++c) {
      const double u = c * texel, v = r * texel;
      const size_t i = static_cast<size_t>(r) * columns_ + c;
      field[i] =
          static_cast<float>(a * (0.5 * coarse(u, v) + 0.3 * middle(u, v) + 0.2 * fine(u, v)));
      grey[i] = static_cast<float>(base) + field[i];
    }

  // 2. Shapes: kind 0 axis-aligned rectangle, 1 rotated rectangle, 2 ellipse.
  const int shapes =
      std::max(1, static_cast<int>(std::lround(width_m * height_m * style.shapes_per_m2)));
  const double log_min = std::log(style.min_size_m), log_max = std::log(style.max_size_m);
  for (int s = 0; s < shapes; ++s) {
    const int kind = rng.integer(0, 2);
    const double cu = rng.uniform(-0.05, width_m + 0.05), cv = rng.uniform(-0.05, height_m + 0.05);
    const double hw = 0.5 * std::exp(rng.uniform(log_min, log_max));
    const double hh = 0.5 * std::exp(rng.uniform(log_min, log_max));
    const double angle = kind == 0 ? 0 : rng.uniform(0, kPi);
    const double level = rng.uniform(15, 240);
    const double gu = rng.uniform(-40, 40) / (2 * hw), gv = rng.uniform(-40, 40) / (2 * hh);
    const double ca = std::cos(angle), sa = std::sin(angle);
    const double reach = std::hypot(hw, hh);
    const int c0 = std::max(0, static_cast<int>(std::floor((cu - reach) * inverse_texel_)));
    const int c1 =
        std::min(columns_ - 1, static_cast<int>(std::ceil((cu + reach) * inverse_texel_)));
    const int r0 = std::max(0, static_cast<int>(std::floor((cv - reach) * inverse_texel_)));
    const int r1 = std::min(rows_ - 1, static_cast<int>(std::ceil((cv + reach) * inverse_texel_)));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const double du = c * texel - cu, dv = r * texel - cv;
        const double x = ca * du + sa * dv, y = -sa * du + ca * dv;  // in the shape's axes
        const bool inside = kind == 2 ? (x * x) / (hw * hw) + (y * y) / (hh * hh) <= 1
                                      : std::abs(x) <= hw && std::abs(y) <= hh;
        const size_t i = static_cast<size_t>(r) * columns_ + c;
        if (inside) grey[i] = static_cast<float>(level + gu * x + gv * y + 0.5 * field[i]);
      }
    }
  }

  // 3. Fine noise, then bytes.
  texels_.resize(grey.size());
  for (size_t i = 0; i < grey.size(); ++i) {
    const int noise = rng.integer(-style.noise_amplitude, style.noise_amplitude);
    texels_[i] =
        static_cast<uint8_t>(std::clamp(static_cast<int>(std::lround(grey[i])) + noise, 0, 255));
  }
}

}  // namespace eslam::synth
