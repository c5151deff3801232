#include "feature/smooth.h"

#include <vector>

#include "common/tables.h"

namespace eslam {

uint8_t smooth_pixel(const GreyImage& img, int x, int y) {
  const auto& w = tables::kGaussWeights;
  int64_t sum = 0;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) sum += int64_t{w[j + 3]} * w[i + 3] * img.at(x + i, y + j);
  return static_cast<uint8_t>((sum + (1 << 15)) >> 16);
}

GreyImage smooth_image(const GreyImage& img) {
  const auto& w = tables::kGaussWeights;
  GreyImage out(img.width, img.height, 0);
  if (img.width < 7 || img.height < 7) return out;
  std::vector<int32_t> col(img.width);  // vertical pass of one row, < 2^16
  for (int y = 3; y < img.height - 3; ++y) {
    for (int x = 0; x < img.width; ++x) {
      int32_t s = 0;
      for (int j = -3; j <= 3; ++j) s += w[j + 3] * img.at(x, y + j);
      col[x] = s;
    }
    uint8_t* d = &out.at(0, y);
    for (int x = 3; x < img.width - 3; ++x) {
      int32_t s = 0;
      for (int i = -3; i <= 3; ++i) s += w[i + 3] * col[x + i];
      d[x] = static_cast<uint8_t>((s + (1 << 15)) >> 16);
    }
  }
  return out;
}

}  // namespace eslam
