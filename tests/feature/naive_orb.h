// Naive references of every stage of the ORB Extractor, written from
// docs/spec.md alone, and a whole extractor built from them. Nothing here
// calls sw/feature: only the data types (GreyImage, Feature, Descriptor,
// DescriptorKind) and the spec's generated tables (sw/common/tables.h: the
// BRIEF patterns, the Gaussian taps, the orientation thresholds, the steered
// boundaries) are shared. Deliberately slow and direct: a per-pixel 7x7
// smoothing sum, a square scan for the orientation disc, a bit-by-bit
// rotator, a full sort for the selection.
//
// Used by test_extractor.cpp (the whole pipeline), test_fast.cpp (FAST-9) and
// test_harris.cpp (the Harris score with its intermediates).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <tuple>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/feature.h"

namespace eslam::naive {

// ---------------------------------------------------------------- 1. pyramid

// W / 1.2 = 5 W / 6 rounded half up: the quotient, plus one when the
// remainder is at least half the divisor.
inline int level_extent(int n) {
  const int q = (5 * n) / 6, r = (5 * n) % 6;
  return q + (2 * r >= 6 ? 1 : 0);
}

// The streaming resizer of spec section 1: walk the source, drop every
// column (row) whose counter mod 6 is 5, stop after the extent.
inline std::vector<int> kept_source_indices(int n) {
  const int extent = level_extent(n);
  std::vector<int> kept;
  for (int c = 0; c < n && static_cast<int>(kept.size()) < extent; ++c)
    if (c % 6 != 5) kept.push_back(c);
  return kept;
}

inline GreyImage downscale(const GreyImage& src) {
  const std::vector<int> cols = kept_source_indices(src.width);
  const std::vector<int> rows = kept_source_indices(src.height);
  GreyImage dst(static_cast<int>(cols.size()), static_cast<int>(rows.size()));
  for (size_t y = 0; y < rows.size(); ++y)
    for (size_t x = 0; x < cols.size(); ++x)
      dst.at(static_cast<int>(x), static_cast<int>(y)) = src.at(cols[x], rows[y]);
  return dst;
}

inline std::vector<GreyImage> pyramid(const GreyImage& level0) {
  std::vector<GreyImage> pyr{level0};
  for (int l = 1; l < tables::kPyramidLevels; ++l) pyr.push_back(downscale(pyr.back()));
  return pyr;
}

// ---------------------------------------------------------------- 2. FAST-9

// The circle as spec section 2 lists it (OpenCV's offsets16: index 0 straight
// below, then counter-clockwise in image coordinates), written out here
// independently of eslam::kFastCircle so the two can be compared.
inline constexpr int kCircle[16][2] = {{0, 3},  {1, 3},  {2, 2},  {3, 1},  {3, 0},   {3, -1},
                                       {2, -2}, {1, -3}, {0, -3}, {-1, -3}, {-2, -2}, {-3, -1},
                                       {-3, 0}, {-3, 1}, {-2, 2}, {-1, 3}};

// Some start s has circle pixels s .. s+8 (mod 16) all brighter than p + t,
// or all darker than p - t (strict, in integers).
inline bool fast9_corner(const GreyImage& img, int x, int y, int t) {
  const int p = img.at(x, y);
  int c[16];
  for (int i = 0; i < 16; ++i) c[i] = img.at(x + kCircle[i][0], y + kCircle[i][1]);
  for (int s = 0; s < 16; ++s) {
    bool all_bright = true, all_dark = true;
    for (int k = 0; k < 9; ++k) {
      const int v = c[(s + k) % 16];
      all_bright = all_bright && v > p + t;
      all_dark = all_dark && v < p - t;
    }
    if (all_bright || all_dark) return true;
  }
  return false;
}

// ---------------------------------------------------------------- 3. Harris

// floor(s / d) for d > 0, spelled out rather than with >>.
inline int64_t floor_div(int64_t s, int64_t d) {
  int64_t q = s / d;  // truncates toward zero
  if (s % d != 0 && s < 0) --q;
  return q;
}

// Sobel kernels indexed [row dy + 1][column dx + 1].
inline constexpr int kSobelX[3][3] = {{-1, 0, 1}, {-2, 0, 2}, {-1, 0, 1}};
inline constexpr int kSobelY[3][3] = {{-1, -2, -1}, {0, 0, 0}, {1, 2, 1}};  // transpose of kSobelX

struct Harris {
  int64_t sxx = 0, syy = 0, sxy = 0;  // window sums
  int64_t a = 0, b = 0, c = 0;        // sums / 2^11, floored
  int64_t k_term = 0;                 // 41 (a + b)^2, before the shift
  int64_t score = 0;
};

// a = floor(sxx / 2048) etc.; score = a b - c^2 - floor(41 (a + b)^2 / 1024).
inline Harris harris(const GreyImage& img, int x, int y) {
  Harris h;
  for (int v = y - 3; v <= y + 3; ++v)
    for (int u = x - 3; u <= x + 3; ++u) {
      int64_t ix = 0, iy = 0;
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          const int64_t pix = img.at(u + i - 1, v + j - 1);
          ix += kSobelX[j][i] * pix;
          iy += kSobelY[j][i] * pix;
        }
      h.sxx += ix * ix;
      h.syy += iy * iy;
      h.sxy += ix * iy;
    }
  const int64_t d = int64_t{1} << 11;
  h.a = floor_div(h.sxx, d);
  h.b = floor_div(h.syy, d);
  h.c = floor_div(h.sxy, d);
  h.k_term = 41 * (h.a + h.b) * (h.a + h.b);
  h.score = h.a * h.b - h.c * h.c - floor_div(h.k_term, 1024);
  return h;
}

// ---------------------------------------------------------------- 5. smoothing

// S(x, y) = (sum w[i+3] w[j+3] I(x+i, y+j) + 2^15) >> 16, the sum taken in
// one go (no separable pass); the sum is non-negative, so / is the floor.
inline int smooth_at(const GreyImage& img, int x, int y) {
  const auto& w = tables::kGaussWeights;
  int64_t sum = 0;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) sum += int64_t{w[i + 3]} * w[j + 3] * img.at(x + i, y + j);
  return static_cast<int>((sum + 32768) / 65536);
}

// The smoothed image where S is defined (3 <= x < W - 3, 3 <= y < H - 3);
// 0 elsewhere (features never read there).
inline GreyImage smooth(const GreyImage& img) {
  GreyImage out(img.width, img.height, 0);
  for (int y = 3; y < img.height - 3; ++y)
    for (int x = 3; x < img.width - 3; ++x) out.at(x, y) = static_cast<uint8_t>(smooth_at(img, x, y));
  return out;
}

// ---------------------------------------------------------------- 6. orientation

struct Moments {
  int64_t m10 = 0, m01 = 0;
};

// Every offset of the square [-15, 15]^2 inside the disc dx^2 + dy^2 <= 225.
inline Moments moments(const GreyImage& s, int x, int y) {
  constexpr int r = tables::kOrientRadius;
  Moments m;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      if (dx * dx + dy * dy > r * r) continue;
      m.m10 += int64_t{dx} * s.at(x + dx, y + dy);
      m.m01 += int64_t{dy} * s.at(x + dx, y + dy);
    }
  return m;
}

// RS-BRIEF bin, spec section 6, steps 1-4.
inline int rsbrief_bin(const Moments& m) {
  if (m.m10 == 0 && m.m01 == 0) return 0;
  int q = 0;
  int64_t a = 0, b = 0;
  if (m.m10 > 0 && m.m01 >= 0) {
    q = 0, a = m.m10, b = m.m01;
  } else if (m.m10 <= 0 && m.m01 > 0) {
    q = 1, a = m.m01, b = -m.m10;
  } else if (m.m10 < 0 && m.m01 <= 0) {
    q = 2, a = -m.m10, b = -m.m01;
  } else {  // m10 >= 0, m01 < 0
    q = 3, a = -m.m01, b = m.m10;
  }
  int r = 0;
  for (int i = 0; i < 8; ++i)
    if (b * 4096 >= a * tables::kOrientTanQ12[i]) ++r;
  return (8 * q + r) % 32;
}

// Steered-BRIEF bin: (i + 1) mod 30 for the one i with cross(B_i, m) >= 0 and
// cross(B_{i+1}, m) < 0.
inline int steered_bin(const Moments& m) {
  if (m.m10 == 0 && m.m01 == 0) return 0;
  auto cross = [&](int i) {
    const int64_t bx = tables::kOrbBoundaryQ14[i % 30][0], by = tables::kOrbBoundaryQ14[i % 30][1];
    return bx * m.m01 - by * m.m10;
  };
  std::optional<int> bin;
  for (int i = 0; i < 30; ++i)
    if (cross(i) >= 0 && cross(i + 1) < 0) {
      if (bin) return -1;  // two boundaries: the spec's "the one i" is violated
      bin = (i + 1) % 30;
    }
  return bin ? *bin : -1;
}

// ---------------------------------------------------------------- 7. descriptors

inline bool get_bit(const Descriptor& d, int i) { return (d[i / 8] >> (i % 8)) & 1; }
inline void set_bit(Descriptor& d, int i, bool v) {
  if (v) d[i / 8] = static_cast<uint8_t>(d[i / 8] | (1u << (i % 8)));
}

// Bit i = S(p + s_i) > S(p + d_i) with test i = {sx, sy, dx, dy} of `tests`.
template <typename Tests>
Descriptor brief(const GreyImage& s, int x, int y, const Tests& tests) {
  Descriptor d{};
  for (int i = 0; i < 256; ++i) {
    const auto& t = tests[i];
    set_bit(d, i, s.at(x + t[0], y + t[1]) > s.at(x + t[2], y + t[3]));
  }
  return d;
}

// The BRIEF Rotator, bit by bit: bit i = raw bit (i + 8 n) mod 256.
inline Descriptor rotate(const Descriptor& raw, int bin) {
  Descriptor d{};
  for (int i = 0; i < 256; ++i) set_bit(d, i, get_bit(raw, (i + 8 * bin) % 256));
  return d;
}

// ---------------------------------------------------------------- 4, 8. NMS and selection

struct Survivor {
  int level = 0, x = 0, y = 0;
  int32_t score = 0;
  bool strong = false;
};

// key(p) > key(q) for the key (strong, score), lexicographic.
inline bool key_greater(bool sp, int64_t p, bool sq, int64_t q) {
  return std::make_tuple(sp, p) > std::make_tuple(sq, q);
}

// Spec section 8's total order.
inline bool ranks_before(const Survivor& a, const Survivor& b) {
  if (a.strong != b.strong) return a.strong;
  if (a.score != b.score) return a.score > b.score;
  return std::make_tuple(a.level, a.y, a.x) < std::make_tuple(b.level, b.y, b.x);
}

// NMS survivors of one level image: candidates (corners at t_lo) over the
// area one pixel wider than the feature area, strong at t_hi, Harris scores,
// then the 8-neighbour rule with the raster tie-break, kept inside the border.
inline void level_survivors(const GreyImage& p, int level, int t_lo, int t_hi,
                            std::vector<Survivor>& out) {
  constexpr int border = tables::kFeatureBorder;
  const int m = border - 1;
  struct Cand {
    bool is = false, strong = false;
    int64_t score = 0;
  };
  std::vector<Cand> c(static_cast<size_t>(p.width) * p.height);
  auto at = [&](int x, int y) -> Cand& { return c[static_cast<size_t>(y) * p.width + x]; };
  for (int y = m; y < p.height - m; ++y)
    for (int x = m; x < p.width - m; ++x) {
      if (!fast9_corner(p, x, y, t_lo)) continue;
      at(x, y) = Cand{true, fast9_corner(p, x, y, t_hi), harris(p, x, y).score};
    }
  for (int y = border; y < p.height - border; ++y)
    for (int x = border; x < p.width - border; ++x) {
      const Cand& k = at(x, y);
      if (!k.is) continue;
      bool keep = true;
      for (int dy = -1; dy <= 1 && keep; ++dy)
        for (int dx = -1; dx <= 1 && keep; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const Cand& q = at(x + dx, y + dy);
          if (!q.is) continue;
          const bool before = dy < 0 || (dy == 0 && dx < 0);
          const bool greater = key_greater(k.strong, k.score, q.strong, q.score);
          const bool equal = k.strong == q.strong && k.score == q.score;
          keep = before ? greater : (greater || equal);
        }
      if (keep) out.push_back({level, x, y, static_cast<int32_t>(k.score), k.strong});
    }
}

struct Config {
  int t_hi = 20, t_lo = 7, n = 1024;
  DescriptorKind kind = DescriptorKind::kRsBrief;
};

// The whole extractor: both thresholds in one pass on every level, the first
// N of the total order, then orientation and descriptor from the smoothed
// level.
inline std::vector<Feature> extract(const GreyImage& img, const Config& cfg) {
  const std::vector<GreyImage> pyr = pyramid(img);
  std::vector<Survivor> all;
  for (int l = 0; l < tables::kPyramidLevels; ++l) level_survivors(pyr[l], l, cfg.t_lo, cfg.t_hi, all);
  std::sort(all.begin(), all.end(), ranks_before);
  if (all.size() > static_cast<size_t>(cfg.n)) all.resize(cfg.n);
  std::vector<std::optional<GreyImage>> smoothed(tables::kPyramidLevels);
  std::vector<Feature> out;
  for (const Survivor& c : all) {
    if (!smoothed[c.level]) smoothed[c.level] = smooth(pyr[c.level]);
    const GreyImage& s = *smoothed[c.level];
    Feature f;
    f.level = c.level;
    f.x = c.x;
    f.y = c.y;
    f.score = c.score;
    f.strong = c.strong;
    const Moments mo = moments(s, c.x, c.y);
    if (cfg.kind == DescriptorKind::kRsBrief) {
      f.orientation = rsbrief_bin(mo);
      f.descriptor = rotate(brief(s, c.x, c.y, tables::kRsBriefTests), f.orientation);
    } else {
      f.orientation = steered_bin(mo);  // -1 (no descriptor) would show as a difference
      if (f.orientation >= 0) f.descriptor = brief(s, c.x, c.y, tables::kOrbTests[f.orientation]);
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace eslam::naive
