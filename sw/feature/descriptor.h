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

#include <cstdint>

#include "common/image.h"
#include "feature/feature.h"

namespace eslam {

// The 256 tests of a pattern as pixel offsets dy * width + dx into images of
// one width: bit i = p[first[i]] > p[second[i]] around the centre pixel p.
// Computed once per pyramid level instead of once per feature.
struct TestOffsets {
  int32_t first[256];
  int32_t second[256];
};
TestOffsets test_offsets(const int8_t (&tests)[256][4], int width);
Descriptor apply_test_offsets(const uint8_t* centre, const TestOffsets& offsets);

Descriptor rsbrief_raw(const GreyImage& smoothed, int x, int y);
// The same with the offsets of tables::kRsBriefTests for smoothed.width.
Descriptor rsbrief_raw(const GreyImage& smoothed, int x, int y, const TestOffsets& offsets);
Descriptor rotate_descriptor(const Descriptor& raw, int bin);

// The same descriptor computed the slow way, with the test table itself
// rotated by `bin` steps (test 8k + j taken from row 8((k + bin) mod 32) + j).
Descriptor rsbrief_rotated_pattern(const GreyImage& smoothed, int x, int y, int bin);

Descriptor steered_brief(const GreyImage& smoothed, int x, int y, int bin);

}  // namespace eslam
