// FAST Detection (paper Fig. 4): FAST-9 on the 16-pixel Bresenham circle of
// radius 3. A pixel p is a corner when 9 contiguous circle pixels c all satisfy
// c > p + t, or all satisfy c < p - t (strict), as cv::FAST(TYPE_9_16) does.
#pragma once

#include <cstdint>
#include <vector>

#include "common/image.h"

namespace eslam {

// Circle offsets {dx, dy} in order around the circle (index 0 straight below).
inline constexpr int kFastCircle[16][2] = {{0, 3},  {1, 3},   {2, 2},   {3, 1},
                                           {3, 0},  {3, -1},  {2, -2},  {1, -3},
                                           {0, -3}, {-1, -3}, {-2, -2}, {-3, -1},
                                           {-3, 0}, {-3, 1},  {-2, 2},  {-1, 3}};

struct Pixel {
  int x, y;
};

// Requires 3 <= x < width - 3 and 3 <= y < height - 3; threshold in 0..255.
bool is_fast9_corner(const GreyImage& img, int x, int y, int threshold);

// All corners p with margin <= x < width - margin (and likewise y), in raster
// order. margin >= 3.
std::vector<Pixel> detect_fast9(const GreyImage& img, int threshold, int margin);

// Two thresholds at once, as ORB-SLAM's iniThFAST / minThFAST: every corner at
// `low`, marked strong when it is also a corner at `high` (low <= high).
struct FastCorner {
  int x, y;
  bool strong;
};
std::vector<FastCorner> detect_fast9_two(const GreyImage& img, int low, int high, int margin);

}  // namespace eslam
