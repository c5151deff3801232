// eslam_moments_lanes (Lanes 4; test_moments_lanes__lanes1.cpp at 1) against
// centroid_moments (docs/spec.md, 6): every beat of every full row of a
// smoothed image, as eslam_wide_window_buffer #(31, Lanes, EmitPartial) gives
// them (the region's columns left of column 0 and right of the row hold
// garbage), each lane's m10 and m01 where its window is inside, the full
// mask and the centre; noise, saturated patterns, a flat white image and a
// band of a real smoothed frame, widths of every remainder modulo the lanes,
// under random input gaps and output stalls.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "Veslam_moments_lanes.h"
#include "tests/rtl/lanes.h"
#include "feature/orientation.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "pipeline.h"
#include "support/images.h"
#include "support/port_bits.h"
#include "support/tum_data.h"

namespace {

using Model = Veslam_moments_lanes;
constexpr int kCols = 30 + kLanes;

struct Beat {
  int col, yrow;  // lane 0's newest column (its centre + 15) and the newest row
};

using eslam::test::port_bits;

int64_t signed22(uint32_t v) { return static_cast<int32_t>(v << 10) >> 10; }

// Garbage for the region's pixels outside the image, fixed per beat and place.
uint8_t garbage(const Beat& b, int r, int c) {
  uint32_t h = static_cast<uint32_t>(b.col * 7919 + b.yrow * 104729 + r * 131 + c) * 2654435761u;
  return static_cast<uint8_t>(h >> 24);
}

void put_region(Model& top, const eslam::GreyImage& s, const Beat& b) {
  eslam::test::set_port_bytes(top.win_i, 31 * kCols, [&](int i) {
    const int r = i / kCols, c = i % kCols, x = b.col - 30 + c, y = b.yrow - 30 + r;
    return x >= 0 && x < s.width ? s.at(x, y) : garbage(b, r, c);
  });
  top.row_start_i = b.col == 0;
  uint32_t full = 0;
  for (int k = 0; k < kLanes; ++k)
    if (b.col + k >= 30 && b.col + k < s.width) full |= 1u << k;
  top.full_i = full;
  top.col_i = static_cast<uint16_t>(b.col);
  top.y_i = static_cast<uint16_t>(b.yrow - 15);
}

::testing::AssertionResult check(const Model& top, const eslam::GreyImage& s, const Beat& b) {
  const int x0 = b.col - 15, y = b.yrow - 15;
  if (top.x_o != (static_cast<uint32_t>(x0) & 0x7FFu) || top.y_o != static_cast<uint32_t>(y))
    return ::testing::AssertionFailure() << "centre (" << top.x_o << ", " << top.y_o
                                         << "), want (" << x0 << ", " << y << ")";
  for (int k = 0; k < kLanes; ++k) {
    const bool full = b.col + k >= 30 && b.col + k < s.width;
    if (port_bits(top.full_o, k, 1) != (full ? 1u : 0u))
      return ::testing::AssertionFailure() << "full flag of lane " << k << " at (" << x0 + k
                                           << ", " << y << ")";
    if (!full) continue;
    const eslam::Moments m = eslam::centroid_moments(s, x0 + k, y);
    const int64_t m10 = signed22(port_bits(top.m10_o, 22 * k, 22));
    const int64_t m01 = signed22(port_bits(top.m01_o, 22 * k, 22));
    if (m10 != m.m10 || m01 != m.m01)
      return ::testing::AssertionFailure()
             << "lane " << k << " at (" << x0 + k << ", " << y << "): rtl (" << m10 << ", " << m01
             << "), model (" << m.m10 << ", " << m.m01 << "), width " << s.width;
  }
  return ::testing::AssertionSuccess();
}

// Every beat of every full row: lane 0 at columns 0, Lanes, 2 Lanes, ...
std::vector<Beat> all_beats(const eslam::GreyImage& s) {
  std::vector<Beat> beats;
  for (int yrow = 30; yrow < s.height; ++yrow)
    for (int col = 0; col < s.width; col += kLanes) beats.push_back({col, yrow});
  return beats;
}

void run(const eslam::GreyImage& s, uint32_t seed, double p_valid, double p_ready) {
  const std::vector<Beat> beats = all_beats(s);
  eslam::test::expect_one_output_per_input<Model>(
      {p_valid, p_ready, seed}, beats.size(),
      [&](Model& top, size_t i) { put_region(top, s, beats[i]); },
      [&](const Model& top, size_t i) { return check(top, s, beats[i]); });
}

TEST(MomentsLanesRtl, NoiseOfEveryWidthModuloTheLanes) {
  uint32_t seed = 1;
  for (int w : {61, 62, 63, 64, 97}) {
    run(eslam::test::noise_image(w, 34, seed), seed, 0.7, 0.6);
    ++seed;
  }
}

TEST(MomentsLanesRtl, SaturatedAndFlat) {
  // The largest sums: 255 on one side of the centre, 0 on the other, and a
  // pattern whose columns change every pixel; a white image (m10 = m01 = 0).
  run(eslam::test::image_of(70, 36, [](int x, int) { return x % 40 < 20 ? 255 : 0; }), 2, 1.0,
      1.0);
  run(eslam::test::image_of(50, 36, [](int, int y) { return y % 40 < 18 ? 0 : 255; }), 3, 0.8,
      0.7);
  run(eslam::test::image_of(53, 35, [](int x, int y) { return (x + 2 * y) % 5 < 2 ? 255 : 0; }),
      4, 0.5, 0.9);
  run(eslam::GreyImage(41, 33, 255), 5, 1.0, 0.5);
}

TEST(MomentsLanesRtl, RealSmoothedFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_rpy");
  const eslam::GreyImage s = eslam::smooth_image(eslam::load_grey_image(frames[100]));
  eslam::GreyImage band(s.width, 40);  // a band of rows keeps the test short
  for (int y = 0; y < band.height; ++y)
    for (int x = 0; x < s.width; ++x) band.at(x, y) = s.at(x, 200 + y);
  run(band, 6, 1.0, 0.9);
}

}  // namespace
