// BRIEF Computing and BRIEF Rotator (paper section 3.1).
// RS-BRIEF: the raw descriptor applies the 256 tests of tables::kRsBriefTests
// (test 8k + j = seed pair j rotated by k * 11.25 degrees) at orientation 0:
//   raw bit i = S(p + s_i) > S(p + d_i)
// and the Rotator moves the first 8n bits to the end for orientation bin n:
//   descriptor bit i = raw bit (i + 8 n) mod 256, i.e. byte m = raw byte (m + n) mod 32
// which equals applying the tests rotated by n * 11.25 degrees.
// Steered BRIEF: bit i = S(p + s_i) > S(p + d_i) with the tests of
// tables::kOrbTests[bin], the table pre-rotated by bin * 12 degrees.
#pragma once

#include "common/image.h"
#include "feature/feature.h"

namespace eslam {

Descriptor rsbrief_raw(const GreyImage& smoothed, int x, int y);
Descriptor rotate_descriptor(const Descriptor& raw, int bin);

// The same descriptor computed the slow way, with the test table itself
// rotated by `bin` steps (test 8k + j taken from row 8((k + bin) mod 32) + j).
Descriptor rsbrief_rotated_pattern(const GreyImage& smoothed, int x, int y, int bin);

Descriptor steered_brief(const GreyImage& smoothed, int x, int y, int bin);

}  // namespace eslam
