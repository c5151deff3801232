// Small synthetic images with known content for stage tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/image.h"

namespace eslam::test {

// n bytes from SplitMix64 seeded with `seed` (the same sequence every run).
std::vector<uint8_t> random_bytes(size_t n, uint64_t seed);

// Uniform noise from a fixed seed (splitmix64), values in [lo, hi].
GreyImage noise_image(int w, int h, uint64_t seed, int lo = 0, int hi = 255);

// A w x h frame of 4x4-pixel blocks, each one value of noise_image(w / 4 + 1,
// h / 4 + 1, seed): a small frame with enough corners for a whole extraction.
GreyImage block_noise_image(int w, int h, uint64_t seed);

// A w x h image whose pixel (x, y) is value(x, y) (converted to 8 bits).
template <typename F>
GreyImage image_of(int w, int h, F value) {
  GreyImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y) = static_cast<uint8_t>(value(x, y));
  return img;
}

// The image turned a quarter: the pixel at (x, y) moves to (H - 1 - y, x), so an
// offset (dx, dy) from a point becomes (-dy, dx).
GreyImage rotate_quarter(const GreyImage& in);

}  // namespace eslam::test
