#include "feature/smooth.h"

#include <algorithm>
#include <vector>

#include "common/tables.h"
#include "feature/vector_clones.h"

namespace eslam {

uint8_t smooth_pixel(const GreyImage& img, int x, int y) {
  const auto& w = tables::kGaussWeights;
  int64_t sum = 0;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) sum += int64_t{w[j + 3]} * w[i + 3] * img.at(x + i, y + j);
  return static_cast<uint8_t>((sum + (1 << 15)) >> 16);
}

namespace {

// The taps are symmetric (w[i] = w[6 - i]), so each pass adds the two pixels
// of a pair before one multiply.
static_assert(tables::kGaussWeights[0] == tables::kGaussWeights[6] &&
              tables::kGaussWeights[1] == tables::kGaussWeights[5] &&
              tables::kGaussWeights[2] == tables::kGaussWeights[4]);
constexpr uint16_t kW0 = tables::kGaussWeights[0], kW1 = tables::kGaussWeights[1],
                   kW2 = tables::kGaussWeights[2], kW3 = tables::kGaussWeights[3];

// 7 taps over values of at most 255 (the weights sum to 256): at most 65280.
inline uint16_t taps(uint16_t a0, uint16_t a1, uint16_t a2, uint16_t a3, uint16_t a4, uint16_t a5,
                     uint16_t a6) {
  return static_cast<uint16_t>(kW0 * (a0 + a6) + kW1 * (a1 + a5) + kW2 * (a2 + a4) + kW3 * a3);
}

// Vertical pass of one output row, columns x0 .. x1 - 1: col = sum_j w[j] r_j
// (< 2^16), split into its high and low bytes for the horizontal pass.
ESLAM_VECTOR_CLONES void vertical_pass(const uint8_t* const* __restrict r, int x0, int x1,
                                       uint8_t* __restrict hi, uint8_t* __restrict lo) {
  const uint8_t *r0 = r[0], *r1 = r[1], *r2 = r[2], *r3 = r[3], *r4 = r[4], *r5 = r[5], *r6 = r[6];
  for (int x = x0; x < x1; ++x) {
    const uint16_t col = taps(r0[x], r1[x], r2[x], r3[x], r4[x], r5[x], r6[x]);
    hi[x] = static_cast<uint8_t>(col >> 8);
    lo[x] = static_cast<uint8_t>(col & 0xFF);
  }
}

// Horizontal pass at full precision in 16-bit lanes: with col = 256 hi + lo,
// the 2-D sum is s = 256 A + B for A = sum_i w[i] hi, B = sum_i w[i] lo (each
// < 2^16), and (s + 2^15) >> 16 = (A + (B >> 8) + 128) >> 8 (nested floor
// division; 2^15 = 128 * 256). Since s <= 255 * 2^16, A + (B >> 8) <= 65280,
// so the sum stays below 2^16. Columns x0 .. x1 - 1, reading 3 either side.
ESLAM_VECTOR_CLONES void horizontal_pass(const uint8_t* __restrict hi, const uint8_t* __restrict lo,
                                         int x0, int x1, uint8_t* __restrict d) {
  for (int x = x0; x < x1; ++x) {
    const uint16_t a =
        taps(hi[x - 3], hi[x - 2], hi[x - 1], hi[x], hi[x + 1], hi[x + 2], hi[x + 3]);
    const uint16_t b =
        taps(lo[x - 3], lo[x - 2], lo[x - 1], lo[x], lo[x + 1], lo[x + 2], lo[x + 3]);
    d[x] = static_cast<uint8_t>(static_cast<uint16_t>(a + (b >> 8) + 128) >> 8);
  }
}

// Row y of S over the columns x0 .. x1 - 1 (3 <= x0, x1 <= width - 3).
void smooth_row_span(const GreyImage& img, int y, int x0, int x1, uint8_t* hi, uint8_t* lo,
                     GreyImage& out) {
  const uint8_t* rows[7];
  for (int j = 0; j < 7; ++j) rows[j] = img.row(y + j - 3);
  vertical_pass(rows, x0 - 3, x1 + 3, hi, lo);
  horizontal_pass(hi, lo, x0, x1, &out.at(0, y));
}

}  // namespace

GreyImage smooth_image(const GreyImage& img) {
  GreyImage out(img.width, img.height, 0);
  if (img.width < 7 || img.height < 7) return out;
  std::vector<uint8_t> hi(img.width), lo(img.width);
  for (int y = 3; y < img.height - 3; ++y)
    smooth_row_span(img, y, 3, img.width - 3, hi.data(), lo.data(), out);
  return out;
}

GreyImage smooth_image_near(const GreyImage& img, const std::vector<Pixel>& points, int radius) {
  GreyImage out(img.width, img.height, 0);
  if (img.width < 7 || img.height < 7) return out;
  // Per row, the smallest span of columns that holds the squares of every
  // point within reach, clipped to where S is defined.
  std::vector<int> first(img.height, img.width), last(img.height, -1);
  for (const Pixel& p : points)
    for (int y = std::max(0, p.y - radius); y <= std::min(img.height - 1, p.y + radius); ++y) {
      first[y] = std::min(first[y], p.x - radius);
      last[y] = std::max(last[y], p.x + radius);
    }
  std::vector<uint8_t> hi(img.width), lo(img.width);
  for (int y = 3; y < img.height - 3; ++y) {
    const int x0 = std::max(3, first[y]), x1 = std::min(img.width - 3, last[y] + 1);
    if (x0 < x1) smooth_row_span(img, y, x0, x1, hi.data(), lo.data(), out);
  }
  return out;
}

}  // namespace eslam
