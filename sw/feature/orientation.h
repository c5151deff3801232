// Orientation Computing (paper section 3.1): the intensity centroid of the
// circular patch dx^2 + dy^2 <= 15^2 of the smoothed image,
//   m10 = sum dx S(p + d),  m01 = sum dy S(p + d)     (|m| < 2^21)
// turned into a bin by integer comparisons only (no atan):
//   RS-BRIEF, 32 bins of 11.25 degrees: bin n covers the angles
//   [(n - 0.5) 11.25, (n + 0.5) 11.25) of atan2(m01, m10) in image axes.
//   1. (0, 0) is bin 0. Otherwise the quadrant q and the first-quadrant
//      vector (a, b), a > 0, b >= 0, are
//        m10 > 0, m01 >= 0: q 0, (m10, m01)    m10 <= 0, m01 > 0: q 1, (m01, -m10)
//        m10 < 0, m01 <= 0: q 2, (-m10, -m01)  m10 >= 0, m01 < 0: q 3, (-m01, m10)
//   2. r = number of i in 0..7 with b * 4096 >= a * kOrientTanQ12[i].
//   3. bin = (8 q + r) mod 32.
//   A quarter turn of the image maps (m10, m01) to (-m01, m10): q steps by one
//   and (a, b) is unchanged, so the bin moves by exactly 8.
//   Steered BRIEF, 30 bins of 12 degrees: with B_i = kOrbBoundaryQ14[i], the
//   direction at (i + 0.5) 12 degrees, the bin is (i + 1) mod 30 for the i with
//   cross(B_i, m) >= 0 and cross(B_{i+1 mod 30}, m) < 0; (0, 0) is bin 0.
// Needs FEATURE_BORDER (19) pixels of margin in the original level.
#pragma once

#include <cstdint>

#include "common/image.h"

namespace eslam {

struct Moments {
  int64_t m10 = 0;
  int64_t m01 = 0;
};

Moments centroid_moments(const GreyImage& smoothed, int x, int y);

int rsbrief_orientation_bin(const Moments& m);  // 0..31
int steered_orientation_bin(const Moments& m);  // 0..29

// Half-width of the circular patch at row offset dy (|dy| <= 15).
int orientation_patch_half_width(int dy);

}  // namespace eslam
