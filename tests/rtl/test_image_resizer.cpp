// eslam_image_resizer against downscale_level / next_level_extent
// (docs/spec.md, 1): the extent for every size, and the output stream of
// images of many sizes, several frames in a row, under random stalls.
#include <gtest/gtest.h>

#include <vector>

#include "Veslam_image_resizer.h"
#include "feature/pyramid.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/images.h"

namespace {

TEST(ImageResizerRtl, NextExtentForEverySize) {
  eslam::sim::SimCtrl<Veslam_image_resizer> sim;
  auto& top = sim.top();
  for (int n = 1; n < 2048; ++n) {
    top.width_i = static_cast<uint16_t>(n);
    top.height_i = static_cast<uint16_t>(2047 - n + 1);
    top.eval();
    ASSERT_EQ(top.next_width_o, eslam::next_level_extent(n)) << n;
    ASSERT_EQ(top.next_height_o, eslam::next_level_extent(2048 - n)) << 2048 - n;
  }
}

void run_frame(eslam::sim::SimCtrl<Veslam_image_resizer>& sim, const eslam::GreyImage& img,
               uint32_t seed, double p_valid, double p_ready) {
  auto& top = sim.top();
  const eslam::GreyImage want = eslam::downscale_level(img);
  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  eslam::test::start_image_frame(sim, stream, img);
  int mismatches = 0;
  stream.take([&](size_t k) {
    ASSERT_LT(k, want.pixels.size()) << "extra output pixel, seed " << seed;
    if (top.out_data_o != want.pixels[k] && ++mismatches <= 5)
      ADD_FAILURE() << img.width << "x" << img.height << ": output " << k << " is "
                    << int(top.out_data_o) << ", want " << int(want.pixels[k]);
  });
  ASSERT_TRUE(
      stream.run_until([&] { return stream.sent() == img.pixels.size() && !top.out_valid_o; },
                       sim.cycle() + 20 * img.pixels.size() + 100));
  EXPECT_EQ(stream.taken(), want.pixels.size()) << img.width << "x" << img.height;
  EXPECT_EQ(mismatches, 0);
}

TEST(ImageResizerRtl, LevelsOfManySizesUnderStalls) {
  eslam::sim::SimCtrl<Veslam_image_resizer> sim;
  eslam::test::reset_idle(sim);
  uint32_t seed = 1;
  for (auto [w, h] : std::vector<std::pair<int, int>>{
           {64, 64}, {53, 53}, {37, 41}, {97, 65}, {640, 12}, {1280, 7}, {66, 36}, {71, 71}}) {
    run_frame(sim, eslam::test::noise_image(w, h, seed), seed, seed % 2 ? 1.0 : 0.7,
              seed % 3 ? 1.0 : 0.5);
    ++seed;
  }
}

}  // namespace
