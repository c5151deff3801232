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
  const auto& wt = tables::kGaussWeights;
  auto w_taps = [&](int j) { return wt[j + 3]; };
  GreyImage out(img.width, img.height, 0);
  if (img.width < 7 || img.height < 7) return out;
  const int w = img.width;
  std::vector<uint16_t> col(w);  // vertical pass of one row: at most 256 * 255 < 2^16
  for (int y = 3; y < img.height - 3; ++y) {
    for (int x = 0; x < w; ++x) col[x] = 0;
    for (int j = -3; j <= 3; ++j) {
      const uint8_t* r = img.row(y + j);
      const uint16_t wj = static_cast<uint16_t>(w_taps(j));
      for (int x = 0; x < w; ++x) col[x] = static_cast<uint16_t>(col[x] + wj * r[x]);
    }
    uint8_t* d = &out.at(0, y);
    const uint16_t* c = col.data();
    for (int x = 3; x < w - 3; ++x) {
      const uint32_t s = wt[0] * c[x - 3] + wt[1] * c[x - 2] + wt[2] * c[x - 1] + wt[3] * c[x] +
                        wt[4] * c[x + 1] + wt[5] * c[x + 2] + wt[6] * c[x + 3];
      d[x] = static_cast<uint8_t>((s + (1 << 15)) >> 16);
    }
  }
  return out;
}

}  // namespace eslam
