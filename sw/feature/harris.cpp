#include "feature/harris.h"

#include <algorithm>

#include "common/tables.h"
#include "feature/nms.h"

namespace eslam {
namespace {

// a, b, c are the sums shifted right arithmetically (floor for negative sums).
int32_t score_from_sums(int64_t sxx, int64_t syy, int64_t sxy) {
  constexpr int kShift = tables::kHarrisShift;
  const int64_t a = sxx >> kShift, b = syy >> kShift, c = sxy >> kShift;
  const int64_t tr = a + b;
  return static_cast<int32_t>(a * b - c * c - ((tables::kHarrisKQ10 * tr * tr) >> 10));
}

// Gradient products of one row (x = 1 .. w-2) into p*, added to the column
// sums v*. Separate, non-aliasing arrays so the loop vectorises.
void product_row(const uint8_t* __restrict up, const uint8_t* __restrict r,
                 const uint8_t* __restrict dn, int w, int32_t* __restrict pxx,
                 int32_t* __restrict pyy, int32_t* __restrict pxy, int32_t* __restrict vxx,
                 int32_t* __restrict vyy, int32_t* __restrict vxy) {
  for (int x = 1; x < w - 1; ++x) {
    const int32_t ix = (up[x + 1] - up[x - 1]) + 2 * (r[x + 1] - r[x - 1]) + (dn[x + 1] - dn[x - 1]);
    const int32_t iy = (dn[x - 1] - up[x - 1]) + 2 * (dn[x] - up[x]) + (dn[x + 1] - up[x + 1]);
    pxx[x] = ix * ix;
    pyy[x] = iy * iy;
    pxy[x] = ix * iy;
    vxx[x] += ix * ix;
    vyy[x] += iy * iy;
    vxy[x] += ix * iy;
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
      const int ix = (up[dx + 1] - up[dx - 1]) + 2 * (r[dx + 1] - r[dx - 1]) + (dn[dx + 1] - dn[dx - 1]);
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
  // Ring of the last 7 rows of gradient products, and their column sums.
  std::vector<int32_t> ring(static_cast<size_t>(7) * 3 * w, 0);
  std::vector<int32_t> vxx(w), vyy(w), vxy(w);
  size_t next = 0;
  while (next < corners.size()) {
    // A run of rows: from 3 above the next corner's row until no later corner
    // is within reach of the running sums (rows without corners are skipped).
    const int start = corners[next].y - 3;
    std::fill(vxx.begin(), vxx.end(), 0);
    std::fill(vyy.begin(), vyy.end(), 0);
    std::fill(vxy.begin(), vxy.end(), 0);
    for (int g = start;; ++g) {
      int32_t* pxx = &ring[static_cast<size_t>((g - start) % 7) * 3 * w];
      int32_t* pyy = pxx + w;
      int32_t* pxy = pyy + w;
      if (g - start >= 7) {  // the row leaving the window
        for (int x = 0; x < w; ++x) {
          vxx[x] -= pxx[x];
          vyy[x] -= pyy[x];
          vxy[x] -= pxy[x];
        }
      }
      product_row(img.row(g - 1), img.row(g), img.row(g + 1), w, pxx, pyy, pxy, vxx.data(),
                  vyy.data(), vxy.data());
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
