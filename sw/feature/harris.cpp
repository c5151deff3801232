#include "feature/harris.h"

#include <algorithm>

#include "common/tables.h"
#include "feature/nms.h"
#include "feature/vector_clones.h"

namespace eslam {
namespace {

// a, b, c are the sums shifted right arithmetically (floor for negative sums).
int32_t score_from_sums(int64_t sxx, int64_t syy, int64_t sxy) {
  constexpr int kShift = tables::kHarrisShift;
  const int64_t a = sxx >> kShift, b = syy >> kShift, c = sxy >> kShift;
  const int64_t tr = a + b;
  return static_cast<int32_t>(a * b - c * c - ((tables::kHarrisKQ10 * tr * tr) >> 10));
}

// One row of the running window sums: the Sobel gradients of row r (from the
// rows above and below; x = 1 .. w-2) in 16 bits (|Ix|, |Iy| <= 1020), their
// products (16 x 16 -> 32 bits) added to the column sums v*, and the products
// of the row 7 above, whose gradients gx, gy hold (zero in a run's first 7
// rows), taken out; gx, gy then hold this row's gradients. Recomputing the old
// products keeps the ring of 7 rows small (16 bits). Separate, non-aliasing
// arrays so that the loop vectorises.
ESLAM_VECTOR_CLONES void window_row(const uint8_t* __restrict up, const uint8_t* __restrict r,
                                    const uint8_t* __restrict dn, int w, int16_t* __restrict gx,
                                    int16_t* __restrict gy, int32_t* __restrict vxx,
                                    int32_t* __restrict vyy, int32_t* __restrict vxy) {
  for (int x = 1; x < w - 1; ++x) {
    const int16_t ix = static_cast<int16_t>((up[x + 1] - up[x - 1]) + 2 * (r[x + 1] - r[x - 1]) +
                                            (dn[x + 1] - dn[x - 1]));
    const int16_t iy = static_cast<int16_t>((dn[x - 1] - up[x - 1]) + 2 * (dn[x] - up[x]) +
                                            (dn[x + 1] - up[x + 1]));
    // ix^2 - ox^2 = (ix - ox)(ix + ox): one product, of 16-bit factors
    // (|ix +- ox| <= 2040).
    const int16_t ox = gx[x], oy = gy[x];
    const int16_t xm = static_cast<int16_t>(ix - ox), xp = static_cast<int16_t>(ix + ox);
    const int16_t ym = static_cast<int16_t>(iy - oy), yp = static_cast<int16_t>(iy + oy);
    vxx[x] += int32_t{xm} * xp;
    vyy[x] += int32_t{ym} * yp;
    vxy[x] += int32_t{ix} * iy - int32_t{ox} * oy;
    gx[x] = ix;
    gy[x] = iy;
  }
}

}  // namespace

int32_t harris_score(const GreyImage& img, int x, int y) {
  const int w = img.width;
  int64_t sxx = 0, syy = 0, sxy = 0;
  for (int dy = -3; dy <= 3; ++dy) {
    const uint8_t* r = img.row(y + dy) + x;
    const uint8_t* up = r - w;
    const uint8_t* dn = r + w;
    for (int dx = -3; dx <= 3; ++dx) {
      const int ix =
          (up[dx + 1] - up[dx - 1]) + 2 * (r[dx + 1] - r[dx - 1]) + (dn[dx + 1] - dn[dx - 1]);
      const int iy = (dn[dx - 1] - up[dx - 1]) + 2 * (dn[dx] - up[dx]) + (dn[dx + 1] - up[dx + 1]);
      sxx += ix * ix;
      syy += iy * iy;
      sxy += ix * iy;
    }
  }
  return score_from_sums(sxx, syy, sxy);
}

void harris_scores(const GreyImage& img, std::vector<Corner>& corners) {
  const int w = img.width;
  // Ring of the gradients of the last 7 rows (Ix then Iy), and the column sums
  // of their products.
  std::vector<int16_t> ring(static_cast<size_t>(7) * 2 * w, 0);
  std::vector<int32_t> vxx(w), vyy(w), vxy(w);
  size_t next = 0;
  while (next < corners.size()) {
    // A run of rows: from 3 above the next corner's row until no later corner
    // is within reach of the running sums (rows without corners are skipped).
    const int start = corners[next].y - 3;
    std::fill(vxx.begin(), vxx.end(), 0);
    std::fill(vyy.begin(), vyy.end(), 0);
    std::fill(vxy.begin(), vxy.end(), 0);
    std::fill(ring.begin(), ring.end(), 0);
    for (int g = start;; ++g) {
      int16_t* gx = &ring[static_cast<size_t>((g - start) % 7) * 2 * w];
      int16_t* gy = gx + w;
      window_row(img.row(g - 1), img.row(g), img.row(g + 1), w, gx, gy, vxx.data(), vyy.data(),
                 vxy.data());
      if (g - start < 6) continue;
      const int yc = g - 3;  // the column sums now cover rows yc - 3 .. yc + 3
      for (; next < corners.size() && corners[next].y == yc; ++next) {
        const int x = corners[next].x;
        int64_t sxx = 0, syy = 0, sxy = 0;
        for (int dx = -3; dx <= 3; ++dx) {
          sxx += vxx[x + dx];
          syy += vyy[x + dx];
          sxy += vxy[x + dx];
        }
        corners[next].score = score_from_sums(sxx, syy, sxy);
      }
      // Restart when the next corner is more than 7 rows further down.
      if (next == corners.size() || corners[next].y - 3 > g + 7) break;
    }
  }
}

}  // namespace eslam
