#include "support/images.h"

namespace eslam::test {

GreyImage noise_image(int w, int h, uint64_t seed, int lo, int hi) {
  GreyImage img(w, h);
  uint64_t s = seed;
  for (auto& p : img.pixels) {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    p = static_cast<uint8_t>(lo + static_cast<int>(z % static_cast<uint64_t>(hi - lo + 1)));
  }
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
