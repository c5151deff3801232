// Small synthetic images with known content for stage tests.
#pragma once

#include <cstdint>

#include "common/image.h"

namespace eslam::test {

// Uniform noise from a fixed seed (splitmix64), values in [lo, hi].
GreyImage noise_image(int w, int h, uint64_t seed, int lo = 0, int hi = 255);

// The image turned a quarter: the pixel at (x, y) moves to (H - 1 - y, x), so an
// offset (dx, dy) from a point becomes (-dy, dx).
GreyImage rotate_quarter(const GreyImage& in);

}  // namespace eslam::test
