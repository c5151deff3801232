// eslam_image_resizer against downscale_level (docs/spec.md, 1): the output
// stream of images of many sizes, several frames in a row, under random
// stalls (the extent itself: test_level_sizes.cpp).
#include <gtest/gtest.h>

#include <vector>

#include "Veslam_image_resizer.h"
#include "feature/pyramid.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/images.h"
#define ESLAM_LANES_DEFAULT 1  // the resizer's default
#include "tests/rtl/lanes.h"

namespace {


void run_frame(eslam::sim::SimCtrl<Veslam_image_resizer>& sim, const eslam::GreyImage& img,
               uint32_t seed, double p_valid, double p_ready) {
  auto& top = sim.top();
  const eslam::GreyImage want = eslam::downscale_level(img);
  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  // The next level's extent comes from eslam_level_sizes (test_level_sizes).
  top.width_i = static_cast<uint16_t>(img.width);
  top.next_width_i = static_cast<uint16_t>(eslam::next_level_extent(img.width));
  top.next_height_i = static_cast<uint16_t>(eslam::next_level_extent(img.height));
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  // A row is ceil(W / kLanes) beats; the lanes past its end carry garbage.
  const size_t beats = eslam::test::row_beats(img.width) * static_cast<size_t>(img.height);
  stream.feed(beats, [&top, &img, seed](size_t i) {
    top.in_data_i = eslam::test::image_beat(img, i, [seed](size_t b, int k) { return seed * 37 + b * 11 + k; });
  });
  int mismatches = 0;
  size_t pixels = 0;  // output pixels so far
  stream.take([&](size_t) {
    const int count = kLanes == 1 ? 1 : int(top.out_count_o);
    ASSERT_GE(count, 1) << "an output of no pixel, seed " << seed;
    ASSERT_LE(count, kLanes);
    for (int i = 0; i < count; ++i, ++pixels) {
      ASSERT_LT(pixels, want.pixels.size()) << "extra output pixel, seed " << seed;
      const int got = int((uint32_t(top.out_data_o) >> (8 * i)) & 0xff);
      if (got != want.pixels[pixels] && ++mismatches <= 5)
        ADD_FAILURE() << img.width << "x" << img.height << ": output " << pixels << " is " << got
                      << ", want " << int(want.pixels[pixels]);
    }
  });
  ASSERT_TRUE(stream.run_until([&] { return stream.sent() == beats && !top.out_valid_o; },
                               sim.cycle() + 20 * img.pixels.size() + 100));
  EXPECT_EQ(pixels, want.pixels.size()) << img.width << "x" << img.height;
  EXPECT_EQ(mismatches, 0);
}

TEST(ImageResizerRtl, LevelsOfManySizesUnderStalls) {
  eslam::sim::SimCtrl<Veslam_image_resizer> sim;
  eslam::test::reset_idle(sim);
  uint32_t seed = 1;
  for (auto [w, h] : std::vector<std::pair<int, int>>{
           {64, 64}, {53, 53}, {37, 41}, {97, 65}, {640, 12}, {1280, 7}, {66, 36}, {71, 71},
           {533, 9}, {444, 8}, {370, 7}, {41, 13}, {43, 12}}) {
    run_frame(sim, eslam::test::noise_image(w, h, seed), seed, seed % 2 ? 1.0 : 0.7,
              seed % 3 ? 1.0 : 0.5);
    ++seed;
  }
}

}  // namespace
