#include "feature/fast.h"

#include <stdexcept>

namespace eslam {
namespace {

// True when the 16-bit circular mask holds a run of 9 ones.
inline bool has_arc9(uint32_t m) {
  uint32_t r = m | (m << 16);  // unroll the circle
  for (int i = 0; i < 8; ++i) r &= r >> 1;
  return (r & 0xFFFFu) != 0;
}

}  // namespace

bool is_fast9_corner(const GreyImage& img, int x, int y, int threshold) {
  const int p = img.at(x, y);
  const int hi = p + threshold;
  const int lo = p - threshold;
  uint32_t bright = 0, dark = 0;
  for (int i = 0; i < 16; ++i) {
    const int c = img.at(x + kFastCircle[i][0], y + kFastCircle[i][1]);
    bright |= static_cast<uint32_t>(c > hi) << i;
    dark |= static_cast<uint32_t>(c < lo) << i;
  }
  return has_arc9(bright) || has_arc9(dark);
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
  const int w = img.width;
  int ofs[16];
  for (int i = 0; i < 16; ++i) ofs[i] = kFastCircle[i][1] * w + kFastCircle[i][0];
  for (int y = margin; y < img.height - margin; ++y) {
    const uint8_t* row = img.row(y);
    for (int x = margin; x < w - margin; ++x) {
      const uint8_t* c = row + x;
      const int hi = c[0] + low;
      const int lo = c[0] - low;
      // A run of 9 covers at least two of the compass pixels 0, 4, 8, 12.
      const int n_bright = (c[ofs[0]] > hi) + (c[ofs[4]] > hi) + (c[ofs[8]] > hi) + (c[ofs[12]] > hi);
      const int n_dark = (c[ofs[0]] < lo) + (c[ofs[4]] < lo) + (c[ofs[8]] < lo) + (c[ofs[12]] < lo);
      if (n_bright < 2 && n_dark < 2) continue;
      uint32_t bright = 0, dark = 0;
      for (int i = 0; i < 16; ++i) {
        bright |= static_cast<uint32_t>(c[ofs[i]] > hi) << i;
        dark |= static_cast<uint32_t>(c[ofs[i]] < lo) << i;
      }
      if (!((n_bright >= 2 && has_arc9(bright)) || (n_dark >= 2 && has_arc9(dark)))) continue;
      bool strong = true;
      if (high != low) {
        const int hi2 = c[0] + high, lo2 = c[0] - high;
        uint32_t b2 = 0, d2 = 0;
        for (int i = 0; i < 16; ++i) {
          b2 |= static_cast<uint32_t>(c[ofs[i]] > hi2) << i;
          d2 |= static_cast<uint32_t>(c[ofs[i]] < lo2) << i;
        }
        strong = has_arc9(b2) || has_arc9(d2);
      }
      out.push_back({x, y, strong});
    }
  }
  return out;
}

}  // namespace eslam
