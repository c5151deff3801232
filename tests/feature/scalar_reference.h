// The golden model's stages in the plain scalar form they had before issue 20
// made them fast: one pixel, one window or one test at a time (FAST: the full
// arc test at every pixel, no prefilter, and Harris: the 7x7 window at each
// corner, both from naive_orb.h; NMS: a dense grid of keys; smoothing: the 7x7
// sum per pixel). Kept
// so that test_fast_paths.cpp can hold every output value of the fast code in
// sw/feature against them on real frames; each function is the reference of
// the sw/feature function of the same name. (naive_orb.h is the other,
// independent reference, written from docs/spec.md alone.)
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/fast.h"
#include "feature/feature.h"
#include "feature/nms.h"
#include "feature/orientation.h"
#include "feature/pyramid.h"
#include "feature/naive_orb.h"

namespace eslam::scalar_ref {

// ------------------------------------------------- pyramid.h: downscale_level

inline GreyImage downscale_level(const GreyImage& src) {
  GreyImage dst(next_level_extent(src.width), next_level_extent(src.height));
  for (int y = 0; y < dst.height; ++y) {
    const uint8_t* s = src.row(level_source_index(y));
    uint8_t* d = &dst.at(0, y);
    for (int x = 0; x < dst.width; ++x) d[x] = s[level_source_index(x)];
  }
  return dst;
}

// ------------------------------------------------- fast.h: detect_fast9_two

// Every pixel tested in full, in raster order.
inline std::vector<FastCorner> detect_fast9_two(const GreyImage& img, int low, int high,
                                                int margin) {
  std::vector<FastCorner> out;
  for (int y = margin; y < img.height - margin; ++y)
    for (int x = margin; x < img.width - margin; ++x) {
      if (!naive::fast9_corner(img, x, y, low)) continue;
      out.push_back({x, y, high == low || naive::fast9_corner(img, x, y, high)});
    }
  return out;
}

// ------------------------------------------------- harris.h: harris_scores

inline void harris_scores(const GreyImage& img, std::vector<Corner>& corners) {
  for (Corner& c : corners) c.score = static_cast<int32_t>(naive::harris(img, c.x, c.y).score);
}

// ------------------------------------------------- nms.h: suppress_non_maxima

// A dense grid of keys; every corner looks at its 8 neighbours.
inline std::vector<Corner> suppress_non_maxima(const std::vector<Corner>& corners, int width,
                                               int height, int margin) {
  auto key = [](const Corner& c) { return (c.strong ? (int64_t{1} << 32) : 0) + c.score; };
  constexpr int64_t kNone = INT64_MIN;
  std::vector<int64_t> grid(static_cast<size_t>(width) * height, kNone);
  for (const Corner& c : corners) grid[static_cast<size_t>(c.y) * width + c.x] = key(c);
  std::vector<Corner> out;
  for (const Corner& c : corners) {
    if (c.x < margin || c.x >= width - margin || c.y < margin || c.y >= height - margin) continue;
    const int64_t s = key(c);
    bool keep = true;
    for (int dy = -1; dy <= 1 && keep; ++dy)
      for (int dx = -1; dx <= 1 && keep; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int64_t q = grid[static_cast<size_t>(c.y + dy) * width + c.x + dx];
        if (q == kNone) continue;
        const bool before = dy < 0 || (dy == 0 && dx < 0);
        keep = before ? s > q : s >= q;
      }
    if (keep) out.push_back(c);
  }
  return out;
}

// ------------------------------------------------- smooth.h: smooth_image

inline GreyImage smooth_image(const GreyImage& img) {
  const auto& wt = tables::kGaussWeights;
  GreyImage out(img.width, img.height, 0);
  if (img.width < 7 || img.height < 7) return out;
  for (int y = 3; y < img.height - 3; ++y)
    for (int x = 3; x < img.width - 3; ++x) {
      uint32_t s = 0;
      for (int j = -3; j <= 3; ++j) {
        uint32_t col = 0;
        for (int i = -3; i <= 3; ++i)
          col += static_cast<uint32_t>(wt[i + 3]) * img.at(x + i, y + j);
        s += static_cast<uint32_t>(wt[j + 3]) * col;
      }
      out.at(x, y) = static_cast<uint8_t>((s + (1u << 15)) >> 16);
    }
  return out;
}

// ------------------------------------------------- orientation.h: centroid_moments

inline Moments centroid_moments(const GreyImage& smoothed, int x, int y) {
  constexpr int r = tables::kOrientRadius;
  Moments m;
  for (int dy = -r; dy <= r; ++dy) {
    const int u = tables::kOrientHalfWidth[std::abs(dy)];
    for (int dx = -u; dx <= u; ++dx) {
      const int s = smoothed.at(x + dx, y + dy);
      m.m10 += int64_t{dx} * s;
      m.m01 += int64_t{dy} * s;
    }
  }
  return m;
}

// ------------------------------------------------- descriptor.h

template <typename Tests>
Descriptor apply_tests(const GreyImage& s, int x, int y, const Tests& tests, int first_row) {
  Descriptor d{};
  for (int i = 0; i < 256; ++i) {
    const auto& t = tests[(first_row + i) % 256];
    const bool bit = s.at(x + t[0], y + t[1]) > s.at(x + t[2], y + t[3]);
    d[i / 8] |= static_cast<uint8_t>(bit << (i % 8));
  }
  return d;
}

inline Descriptor rsbrief_raw(const GreyImage& smoothed, int x, int y) {
  return apply_tests(smoothed, x, y, tables::kRsBriefTests, 0);
}

inline Descriptor steered_brief(const GreyImage& smoothed, int x, int y, int bin) {
  return apply_tests(smoothed, x, y, tables::kOrbTests[bin], 0);
}

}  // namespace eslam::scalar_ref
