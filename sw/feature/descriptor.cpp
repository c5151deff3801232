#include "feature/descriptor.h"

#include "common/tables.h"

namespace eslam {
namespace {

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

}  // namespace

Descriptor rsbrief_raw(const GreyImage& smoothed, int x, int y) {
  return apply_tests(smoothed, x, y, tables::kRsBriefTests, 0);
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
