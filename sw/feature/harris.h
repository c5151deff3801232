// Harris corner score (paper Fig. 4, computed with FAST Detection), on the
// 7x7 window ORB-SLAM uses, in integers:
//   Ix = Sobel x (kernel [-1 0 1; -2 0 2; -1 0 1]), Iy = Sobel y (its transpose)
//   a = (sum Ix^2) >> 11, b = (sum Iy^2) >> 11, c = (sum Ix Iy) >> 11 (arithmetic)
//       over the 7x7 window centred on p
//   score = a b - c^2 - ((41 (a + b)^2) >> 10)           (k = 41/1024 = 0.04)
// Every intermediate fits: a, b < 2^15, |c| < 2^15, 41 (a + b)^2 < 2^37, and the
// score lies in int32. Needs 4 pixels of margin around p.
#pragma once

#include <cstdint>
#include <vector>

#include "common/image.h"

namespace eslam {

int32_t harris_score(const GreyImage& img, int x, int y);

struct Corner;  // nms.h

// The same score for many points at once: sets corner.score for every corner,
// which must be in raster order with 4 pixels of margin. Streams the rows once
// (gradient products, 7-row running sums), so its cost is per row, not per
// corner; the result equals harris_score at each point.
void harris_scores(const GreyImage& img, std::vector<Corner>& corners);

}  // namespace eslam
