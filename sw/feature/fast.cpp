#include "feature/fast.h"

#include <stdexcept>

namespace eslam {
namespace {

// True when the 16-bit circular mask holds a run of 9 ones: unroll the circle
// to 32 bits, then bit j of r says bits j .. j+1, j .. j+3, j .. j+7 and
// finally j .. j+8 are all set.
inline bool has_arc9(uint32_t m) {
  const uint32_t u = m | (m << 16);
  uint32_t r = u & (u >> 1);
  r &= r >> 2;
  r &= r >> 4;
  r &= u >> 8;
  return (r & 0xFFFFu) != 0;
}

// The FAST-9 test at threshold t for the pixel at c (circle offsets ofs).
inline bool arc_at(const uint8_t* c, const int* ofs, int t) {
  const int v = c[0];
  uint32_t bright = 0, dark = 0;
  for (int k = 0; k < 16; ++k) {
    const int q = c[ofs[k]];
    bright |= static_cast<uint32_t>(q > v + t) << k;
    dark |= static_cast<uint32_t>(q < v - t) << k;
  }
  return has_arc9(bright) || has_arc9(dark);
}

}  // namespace

bool is_fast9_corner(const GreyImage& img, int x, int y, int threshold) {
  int ofs[16];
  for (int k = 0; k < 16; ++k) ofs[k] = kFastCircle[k][1] * img.width + kFastCircle[k][0];
  return arc_at(img.row(y) + x, ofs, threshold);
}

std::vector<Pixel> detect_fast9(const GreyImage& img, int threshold, int margin) {
  std::vector<Pixel> out;
  for (const FastCorner& c : detect_fast9_two(img, threshold, threshold, margin))
    out.push_back({c.x, c.y});
  return out;
}

std::vector<FastCorner> detect_fast9_two(const GreyImage& img, int low, int high, int margin) {
  if (margin < 3) throw std::runtime_error("detect_fast9: margin must be at least 3");
  if (low < 0 || high > 255 || low > high)
    throw std::runtime_error("FAST thresholds " + std::to_string(low) + " / " +
                             std::to_string(high) + " must satisfy 0 <= low <= high <= 255");
  std::vector<FastCorner> out;
  const int x0 = margin, x1 = img.width - margin;
  if (x1 <= x0) return out;
  const int n = x1 - x0;
  // Per row, a vectorisable pass over the compass pixels 0, 4, 8, 12 (any run
  // of 9 covers two of them) in saturating 8-bit arithmetic: c > min(p + t, 255)
  // and c < max(p - t, 0) are the exact strict tests, since no c exceeds 255 or
  // falls below 0. Only pixels that pass get the full scalar test.
  std::vector<uint8_t> maybe(n);
  int ofs[16];
  for (int k = 0; k < 16; ++k) ofs[k] = kFastCircle[k][1] * img.width + kFastCircle[k][0];
  for (int y = margin; y < img.height - margin; ++y) {
    const uint8_t* p = img.row(y) + x0;
    const uint8_t* c0 = img.row(y + 3) + x0;
    const uint8_t* c4 = img.row(y) + x0 + 3;
    const uint8_t* c8 = img.row(y - 3) + x0;
    const uint8_t* c12 = img.row(y) + x0 - 3;
    for (int i = 0; i < n; ++i) {
      const int v = p[i];
      const uint8_t hi = static_cast<uint8_t>(v + low > 255 ? 255 : v + low);
      const uint8_t lo = static_cast<uint8_t>(v - low < 0 ? 0 : v - low);
      const int nb = (c0[i] > hi) + (c4[i] > hi) + (c8[i] > hi) + (c12[i] > hi);
      const int nd = (c0[i] < lo) + (c4[i] < lo) + (c8[i] < lo) + (c12[i] < lo);
      maybe[i] = static_cast<uint8_t>((nb >= 2) | (nd >= 2));
    }
    for (int i = 0; i < n; ++i) {
      if (!maybe[i]) continue;
      const uint8_t* c = p + i;
      if (!arc_at(c, ofs, low)) continue;
      out.push_back({x0 + i, y, high == low || arc_at(c, ofs, high)});
    }
  }
  return out;
}

}  // namespace eslam
