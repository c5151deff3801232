// eslam_image_smoother (Lanes windows a beat, built at 4 lanes: the lanes
// share the column sums) against smooth_pixel (docs/spec.md, 5), lane by lane,
// on flat, saturated, rounding-boundary and random regions and on every beat
// of a real frame, under random input gaps and output stalls.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "Veslam_image_smoother.h"
#include "tests/rtl/lanes.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "pipeline.h"
#include "support/port_bits.h"
#include "support/tum_data.h"

namespace {

constexpr int kCols = 6 + kLanes;            // region columns: lane k's window is k .. k + 6
using Region = std::vector<uint8_t>;         // (r, c) at r * kCols + c, 7 rows

int golden(const Region& region, int lane) {
  eslam::GreyImage img(7, 7);
  for (int r = 0; r < 7; ++r)
    for (int c = 0; c < 7; ++c) img.pixels[r * 7 + c] = region[r * kCols + lane + c];
  return eslam::smooth_pixel(img, 3, 3);
}

void run(const std::vector<Region>& regions, uint32_t seed, double p_valid, double p_ready) {
  eslam::test::expect_one_output_per_input<Veslam_image_smoother>(
      {p_valid, p_ready, seed}, regions.size(),
      [&](Veslam_image_smoother& top, size_t i) {
        eslam::test::set_port_bytes(top.win_i, 7 * kCols, [&](int b) { return regions[i][b]; });
      },
      [&](const Veslam_image_smoother& top, size_t i) {
        for (int k = 0; k < kLanes; ++k) {
          const int want = golden(regions[i], k);
          const int got = static_cast<int>(eslam::test::port_bits(top.pixel_o, 8 * k, 8));
          if (got != want)
            return ::testing::AssertionFailure() << "region " << i << ", lane " << k << ": rtl "
                                                 << got << ", model " << want << ", seed " << seed;
        }
        return ::testing::AssertionSuccess();
      });
}

TEST(ImageSmootherRtl, FlatSaturatedAndRandomRegions) {
  std::vector<Region> w;
  for (int v = 0; v < 256; ++v) w.emplace_back(7 * kCols, static_cast<uint8_t>(v));
  std::mt19937 rng(1);
  for (int k = 0; k < 20000; ++k) {
    Region r(7 * kCols);
    for (auto& p : r) p = static_cast<uint8_t>((k % 4 == 0) ? ((rng() & 1) ? 255 : 0) : rng());
    w.push_back(r);
  }
  // One pixel off a flat field moves each lane's sum by w_i w_j: sums near the
  // rounding boundary k * 65536 + 32768, at every place of the region.
  for (int v = 0; v < 255; v += 2)
    for (int idx = 0; idx < 7 * kCols; ++idx) {
      Region f(7 * kCols, static_cast<uint8_t>(v));
      f[idx] = static_cast<uint8_t>(v + 1);
      w.push_back(f);
    }
  run(w, 1, 1.0, 1.0);
  run(w, 2, 0.6, 0.5);
}

TEST(ImageSmootherRtl, EveryBeatOfARealFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg3_long_office_household");
  const eslam::GreyImage img = eslam::load_grey_image(frames[0]);
  std::vector<Region> regions;
  for (int y = 3; y < img.height - 3; ++y)
    for (int x0 = 3; x0 + kLanes + 3 <= img.width; x0 += kLanes) {
      Region r(7 * kCols);
      for (int i = 0; i < 7 * kCols; ++i) r[i] = img.at(x0 - 3 + i % kCols, y - 3 + i / kCols);
      regions.push_back(r);
    }
  run(regions, 3, 1.0, 0.9);
}

}  // namespace
