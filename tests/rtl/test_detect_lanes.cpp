// eslam_detect_lanes (Lanes centres a beat, latency 14; built at 4 lanes here,
// at 2 by the __lanes2 variant): each lane's FAST flags at both thresholds and
// smoothed pixel against is_fast9_corner and smooth_pixel (docs/spec.md 2 and
// 5), with the tag beside them, for every beat of a real frame's region and of
// noise near the thresholds, under random input gaps and output stalls.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "Veslam_detect_lanes.h"
#include "tests/rtl/lanes.h"
#include "feature/fast.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "pipeline.h"
#include "support/images.h"
#include "support/port_bits.h"
#include "support/tum_data.h"

namespace {

using Model = Veslam_detect_lanes;
constexpr int kCols = 8 + kLanes;

struct Beat {
  int x0, y;  // lane 0's centre
  int t_hi, t_lo;
};

void put_region(Model& top, const eslam::GreyImage& img, const Beat& b) {
  eslam::test::set_port_bytes(top.region_i, 9 * kCols, [&](int i) {
    return img.at(b.x0 - 4 + i % kCols, b.y - 4 + i / kCols);
  });
  top.thresh_hi_i = static_cast<uint8_t>(b.t_hi);
  top.thresh_lo_i = static_cast<uint8_t>(b.t_lo);
  top.tag_i = static_cast<uint32_t>(b.y) << 11 | static_cast<uint32_t>(b.x0);
}

::testing::AssertionResult check(const Model& top, const eslam::GreyImage& img, const Beat& b) {
  if (top.tag_o != (static_cast<uint32_t>(b.y) << 11 | static_cast<uint32_t>(b.x0)))
    return ::testing::AssertionFailure() << "tag of beat (" << b.x0 << ", " << b.y << ")";
  for (int k = 0; k < kLanes; ++k) {
    const int x = b.x0 + k;
    const bool corner = eslam::is_fast9_corner(img, x, b.y, b.t_lo);
    const bool strong = eslam::is_fast9_corner(img, x, b.y, b.t_hi);
    const uint8_t s = eslam::smooth_pixel(img, x, b.y);
    const bool got_corner = (top.corner_o >> k) & 1u, got_strong = (top.strong_o >> k) & 1u;
    const uint8_t got_s = static_cast<uint8_t>(top.smooth_o >> (8 * k));
    if (got_corner != corner || got_strong != strong || got_s != s)
      return ::testing::AssertionFailure()
             << "lane " << k << " at (" << x << ", " << b.y << "): corner " << got_corner << "/"
             << corner << ", strong " << got_strong << "/" << strong << ", smoothed "
             << int{got_s} << "/" << int{s};
  }
  return ::testing::AssertionSuccess();
}

void run(const eslam::GreyImage& img, const std::vector<Beat>& beats, uint32_t seed,
         double p_valid, double p_ready) {
  eslam::test::expect_one_output_per_input<Model>(
      {p_valid, p_ready, seed}, beats.size(),
      [&](Model& top, size_t i) { put_region(top, img, beats[i]); },
      [&](const Model& top, size_t i) { return check(top, img, beats[i]); });
}

// Every 4-centre beat of the image (lane 0 at 4 + 4j, as the wide Image Cache
// gives them), centres 4 .. w - 5 (the last beat of a row may reach past it:
// its lanes are compared where the 7x7 window fits).
std::vector<Beat> all_beats(const eslam::GreyImage& img, int t_hi, int t_lo) {
  std::vector<Beat> beats;
  for (int y = 4; y < img.height - 4; ++y)
    for (int x0 = 4; x0 + kLanes - 1 < img.width - 4; x0 += kLanes)
      beats.push_back({x0, y, t_hi, t_lo});
  return beats;
}

TEST(DetectLanesRtl, NoiseNearTheThresholdsUnderStalls) {
  // Low-contrast noise: many circle pixels sit near p +- t at these thresholds.
  const eslam::GreyImage img = eslam::test::noise_image(61, 30, 7, 100, 140);
  std::vector<Beat> beats = all_beats(img, 12, 5);
  for (Beat& b : beats) {  // thresholds changing beat by beat (they travel with it)
    b.t_hi = 5 + (b.x0 * 7 + b.y * 3) % 20;
    b.t_lo = b.t_hi / 2;
  }
  run(img, beats, 3, 0.7, 0.6);
}

TEST(DetectLanesRtl, EveryBeatOfARealFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  const eslam::GreyImage img = eslam::load_grey_image(frames[0]);
  run(img, all_beats(img, 20, 7), 4, 0.9, 0.9);
}

}  // namespace
