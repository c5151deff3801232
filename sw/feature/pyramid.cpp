#include "feature/pyramid.h"

#include <stdexcept>

namespace eslam {

GreyImage downscale_level(const GreyImage& src) {
  GreyImage dst(next_level_extent(src.width), next_level_extent(src.height));
  for (int y = 0; y < dst.height; ++y) {
    const uint8_t* s = src.row(level_source_index(y));
    uint8_t* d = &dst.at(0, y);
    for (int x = 0; x < dst.width; ++x) d[x] = s[level_source_index(x)];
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
