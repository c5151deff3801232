#include "feature/fast.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "feature/vector_clones.h"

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

namespace {

// The FAST-9 score of n consecutive pixels p[0..n): the largest threshold at
// which each is a corner, plus one (0: no corner at any threshold), or 0 when
// that is not above t (not a corner at t).
// With B the largest, over the 16 arcs of 9, of the arc's darkest pixel and D
// the smallest, over the arcs, of the arc's brightest pixel, "all of some arc
// > v + t" is B > v + t and "all of some arc < v - t" is D < v - t, so p is a
// corner at t exactly when max(B - v, v - D) > t; the saturating differences
// keep that in 8 bits (t >= 0). The minima over arcs are built by doubling:
// runs of 2, 4, 8, then 9. One branch-free body per pixel, which GCC
// vectorises across pixels (16 a vector on SSE2 and NEON).
// Inlined into each clone of score_row, to be compiled for its target.
[[gnu::always_inline]] inline void fast_scores(const uint8_t* __restrict p,
                                               const int* __restrict ofs, int n, uint8_t t,
                                               uint8_t* __restrict score) {
  int o[16];
  for (int k = 0; k < 16; ++k) o[k] = ofs[k];
  for (int i = 0; i < n; ++i) {
    uint8_t c[16];
#pragma GCC unroll 16
    for (int k = 0; k < 16; ++k) c[k] = p[i + o[k]];
    uint8_t lo2[16], hi2[16], lo4[16], hi4[16], lo8[16], hi8[16];
#pragma GCC unroll 16
    for (int k = 0; k < 16; ++k) {
      lo2[k] = std::min(c[k], c[(k + 1) & 15]);
      hi2[k] = std::max(c[k], c[(k + 1) & 15]);
    }
#pragma GCC unroll 16
    for (int k = 0; k < 16; ++k) {
      lo4[k] = std::min(lo2[k], lo2[(k + 2) & 15]);
      hi4[k] = std::max(hi2[k], hi2[(k + 2) & 15]);
    }
#pragma GCC unroll 16
    for (int k = 0; k < 16; ++k) {
      lo8[k] = std::min(lo4[k], lo4[(k + 4) & 15]);
      hi8[k] = std::max(hi4[k], hi4[(k + 4) & 15]);
    }
    uint8_t b = 0, d = 255;
#pragma GCC unroll 16
    for (int k = 0; k < 16; ++k) {
      b = std::max(b, std::min(lo8[k], c[(k + 8) & 15]));
      d = std::min(d, std::max(hi8[k], c[(k + 8) & 15]));
    }
    const uint8_t v = p[i];
    const uint8_t brighter = static_cast<uint8_t>(std::max(b, v) - v);  // b - v, or 0
    const uint8_t darker = static_cast<uint8_t>(v - std::min(v, d));    // v - d, or 0
    const uint8_t s = std::max(brighter, darker);
    score[i] = s > t ? s : 0;
  }
}

// The necessary condition of a corner at t, from the compass pixels 0, 4, 8
// and 12 alone: any arc of 9 holds one of 0 and 8 and one of 4 and 12. In
// 8 bits, c > min(v + t, 255) and c < max(v - t, 0) are the exact strict
// tests, since no c exceeds 255 or falls below 0; min(v, 255 - t) + t and
// max(v, t) - t are those bounds without leaving 0..255.
[[gnu::always_inline]] inline void fast_prefilter(const uint8_t* __restrict p,
                                                  const uint8_t* __restrict c0,
                                                  const uint8_t* __restrict c4,
                                                  const uint8_t* __restrict c8,
                                                  const uint8_t* __restrict c12, int n, uint8_t t,
                                                  uint8_t* __restrict maybe) {
  const uint8_t top = static_cast<uint8_t>(255 - t);
  for (int i = 0; i < n; ++i) {
    const uint8_t v = p[i];
    const uint8_t hi = static_cast<uint8_t>(std::min(v, top) + t);
    const uint8_t lo = static_cast<uint8_t>(std::max(v, t) - t);
    const bool bright = ((c0[i] > hi) | (c8[i] > hi)) & ((c4[i] > hi) | (c12[i] > hi));
    const bool dark = ((c0[i] < lo) | (c8[i] < lo)) & ((c4[i] < lo) | (c12[i] < lo));
    maybe[i] = static_cast<uint8_t>(bright | dark);
  }
}

constexpr int kBlock = 16;

bool nonzero(const uint8_t* at) {
  uint64_t word;
  std::memcpy(&word, at, 8);
  return word != 0;
}

// One row of n pixels from p (row stride w): the prefilter over the whole row,
// then the score (fast_scores) only in the blocks of kBlock pixels where some
// pixel passed it. Returns the number of blocks scored, whose starts it lists
// in blocks; score is written there only. maybe and score hold n rounded up
// to kBlock bytes.
ESLAM_VECTOR_CLONES int score_row(const uint8_t* p, int w, const int* ofs, int n, int t,
                                  uint8_t* maybe, int* blocks, uint8_t* score) {
  fast_prefilter(p, p + 3 * w, p + 3, p - 3 * w, p - 3, n, static_cast<uint8_t>(t), maybe);
  int count = 0;  // listed without a branch
  for (int b = 0; b < n; b += kBlock) {
    blocks[count] = b;
    bool any = false;
    for (int k = 0; k < kBlock; k += 8) any |= nonzero(&maybe[b + k]);
    count += any;
  }
  for (int j = 0; j < count; ++j) {
    const int b = blocks[j];
    fast_scores(p + b, ofs, std::min(kBlock, n - b), static_cast<uint8_t>(t), &score[b]);
  }
  return count;
}

}  // namespace

std::vector<FastCorner> detect_fast9_two(const GreyImage& img, int low, int high, int margin) {
  if (margin < 3) throw std::runtime_error("detect_fast9: margin must be at least 3");
  if (low < 0 || high > 255 || low > high)
    throw std::runtime_error("FAST thresholds " + std::to_string(low) + " / " +
                             std::to_string(high) + " must satisfy 0 <= low <= high <= 255");
  std::vector<FastCorner> out;
  const int x0 = margin, x1 = img.width - margin;
  if (x1 <= x0) return out;
  const int n = x1 - x0;
  // Per row: the scores where the prefilter lets some pixel through
  // (score_row), then the corners among those, 8 pixels at a time (most
  // words hold none).
  const int padded = (n + kBlock - 1) / kBlock * kBlock;
  std::vector<uint8_t> maybe(padded, 0), score(padded, 0);
  std::vector<int> blocks(padded / kBlock);
  std::vector<FastCorner> row_corners(padded);
  int ofs[16];
  for (int k = 0; k < 16; ++k) ofs[k] = kFastCircle[k][1] * img.width + kFastCircle[k][0];
  for (int y = margin; y < img.height - margin; ++y) {
    const int count = score_row(img.row(y) + x0, img.width, ofs, n, low, maybe.data(),
                                blocks.data(), score.data());
    int corners = 0;  // this row's corners, also listed without a branch
    for (int j = 0; j < count; ++j) {
      const int b = blocks[j], e = std::min(b + kBlock, n);
      for (int w = b; w < e; w += 8) {
        if (!nonzero(&score[w])) continue;
        for (int i = w; i < w + 8; ++i) {  // score is 0 beyond e
          row_corners[corners] = {x0 + i, y, score[i] > high};
          corners += score[i] != 0;
        }
      }
    }
    out.insert(out.end(), row_corners.begin(), row_corners.begin() + corners);
  }
  return out;
}

}  // namespace eslam
