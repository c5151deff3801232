#include "feature/harris.h"

#include "common/tables.h"

namespace eslam {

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
  constexpr int kShift = tables::kHarrisShift;
  const int64_t a = sxx >> kShift;
  const int64_t b = syy >> kShift;
  const int64_t c = sxy >> kShift;  // arithmetic shift: floor for negative sums
  const int64_t tr = a + b;
  const int64_t score = a * b - c * c - ((tables::kHarrisKQ10 * tr * tr) >> 10);
  return static_cast<int32_t>(score);
}

}  // namespace eslam
