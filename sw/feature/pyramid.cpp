#include "feature/pyramid.h"

#include <cstring>
#include <stdexcept>

namespace eslam {

GreyImage downscale_level(const GreyImage& src) {
  GreyImage dst(next_level_extent(src.width), next_level_extent(src.height));
  // Destination columns 5 b .. 5 b + 4 are source columns 6 b .. 6 b + 4.
  const int blocks = dst.width / 5;
  for (int y = 0; y < dst.height; ++y) {
    const uint8_t* s = src.row(level_source_index(y));
    uint8_t* d = &dst.at(0, y);
    for (int b = 0; b < blocks; ++b) std::memcpy(d + 5 * b, s + 6 * b, 5);
    for (int x = 5 * blocks; x < dst.width; ++x) d[x] = s[level_source_index(x)];
  }
  return dst;
}

std::vector<GreyImage> build_pyramid(const GreyImage& level0, int levels) {
  if (levels < 1) throw std::runtime_error("build_pyramid: levels must be at least 1");
  std::vector<GreyImage> pyr;
  pyr.reserve(levels);
  pyr.push_back(level0);
  for (int l = 1; l < levels; ++l) pyr.push_back(downscale_level(pyr.back()));
  return pyr;
}

}  // namespace eslam
