#include "feature/descriptor.h"

#include "common/tables.h"

namespace eslam {
namespace {

// Test i of the descriptor is row (first_row + i) mod 256 of the table.
template <typename Tests>
Descriptor apply_tests(const GreyImage& s, int x, int y, const Tests& tests, int first_row) {
  const uint8_t* p = s.row(y) + x;
  const int w = s.width;
  Descriptor d{};
  for (int m = 0; m < 32; ++m) {
    unsigned byte = 0;
    for (int j = 0; j < 8; ++j) {
      const auto& t = tests[(first_row + 8 * m + j) % 256];
      byte |= static_cast<unsigned>(p[t[1] * w + t[0]] > p[t[3] * w + t[2]]) << j;
    }
    d[m] = static_cast<uint8_t>(byte);
  }
  return d;
}

}  // namespace

TestOffsets test_offsets(const int8_t (&tests)[256][4], int width) {
  TestOffsets o;
  for (int i = 0; i < 256; ++i) {
    o.first[i] = tests[i][1] * width + tests[i][0];
    o.second[i] = tests[i][3] * width + tests[i][2];
  }
  return o;
}

Descriptor apply_test_offsets(const uint8_t* centre, const TestOffsets& offsets) {
  Descriptor d{};
  for (int m = 0; m < 32; ++m) {
    unsigned byte = 0;
    for (int j = 0; j < 8; ++j) {
      const int i = 8 * m + j;
      byte |= static_cast<unsigned>(centre[offsets.first[i]] > centre[offsets.second[i]]) << j;
    }
    d[m] = static_cast<uint8_t>(byte);
  }
  return d;
}

Descriptor rsbrief_raw(const GreyImage& smoothed, int x, int y) {
  return rsbrief_raw(smoothed, x, y, test_offsets(tables::kRsBriefTests, smoothed.width));
}

Descriptor rsbrief_raw(const GreyImage& smoothed, int x, int y, const TestOffsets& offsets) {
  return apply_test_offsets(smoothed.row(y) + x, offsets);
}

Descriptor rotate_descriptor(const Descriptor& raw, int bin) {
  Descriptor d{};
  for (int m = 0; m < 32; ++m) d[m] = raw[(m + bin) % 32];
  return d;
}

Descriptor rsbrief_rotated_pattern(const GreyImage& smoothed, int x, int y, int bin) {
  return apply_tests(smoothed, x, y, tables::kRsBriefTests, 8 * bin);
}

Descriptor steered_brief(const GreyImage& smoothed, int x, int y, int bin) {
  return apply_tests(smoothed, x, y, tables::kOrbTests[bin], 0);
}

}  // namespace eslam
