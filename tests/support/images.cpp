#include "support/images.h"

namespace eslam::test {
namespace {

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<uint8_t> random_bytes(size_t n, uint64_t seed) {
  std::vector<uint8_t> v(n);
  uint64_t s = seed * 0x9E3779B97F4A7C15ull + 1;
  for (auto& b : v) b = static_cast<uint8_t>(splitmix64(s));
  return v;
}

GreyImage noise_image(int w, int h, uint64_t seed, int lo, int hi) {
  GreyImage img(w, h);
  uint64_t s = seed;
  for (auto& p : img.pixels)
    p = static_cast<uint8_t>(lo + static_cast<int>(splitmix64(s) % static_cast<uint64_t>(hi - lo + 1)));
  return img;
}

GreyImage block_noise_image(int w, int h, uint64_t seed) {
  const GreyImage noise = noise_image(w / 4 + 1, h / 4 + 1, seed);
  GreyImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y) = noise.at(x / 4, y / 4);
  return img;
}

// A pixel at (x, y) of `in` lands at (H - 1 - y, x) of the W' = H, H' = W
// output: offsets (dx, dy) become (-dy, dx), the quarter turn of the spec.
GreyImage rotate_quarter(const GreyImage& in) {
  GreyImage out(in.height, in.width);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) out.at(in.height - 1 - y, x) = in.at(x, y);
  return out;
}

}  // namespace eslam::test
