// eslam_row_packer: rows of any width packed into zero-padded little-endian
// 64-bit words, last on the final word, under random gaps and stalls.
#include <gtest/gtest.h>

#include <vector>

#include "Veslam_row_packer.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/images.h"

namespace {

void run_frame(eslam::sim::SimCtrl<Veslam_row_packer>& sim, const eslam::GreyImage& img,
               uint32_t seed, double p_valid, double p_ready) {
  auto& top = sim.top();
  const int stride = (img.width + 7) / 8 * 8;
  std::vector<uint64_t> want;
  for (int y = 0; y < img.height; ++y)
    for (int x0 = 0; x0 < stride; x0 += 8) {
      uint64_t w = 0;
      for (int k = 0; k < 8 && x0 + k < img.width; ++k) w |= uint64_t{img.at(x0 + k, y)} << (8 * k);
      want.push_back(w);
    }
  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  eslam::test::start_image_frame(sim, stream, img);
  int mismatches = 0;
  stream.take([&](size_t k) {
    const bool last = k + 1 == want.size();
    if ((top.out_data_o != want[k] || (top.out_last_o != 0) != last) && ++mismatches <= 5)
      ADD_FAILURE() << img.width << "x" << img.height << " word " << k << ": " << std::hex
                    << top.out_data_o << " want " << want[k] << ", seed " << std::dec << seed;
  });
  ASSERT_TRUE(stream.run(want.size(), 50 * img.pixels.size() + 1000));
  EXPECT_EQ(stream.sent(), img.pixels.size());
  EXPECT_EQ(mismatches, 0);
}

TEST(RowPackerRtl, WidthsAroundWordBoundaries) {
  eslam::sim::SimCtrl<Veslam_row_packer> sim;
  eslam::test::reset_idle(sim);
  uint32_t seed = 1;
  for (int w : {1, 7, 8, 9, 15, 16, 17, 53, 533, 1280}) {
    run_frame(sim, eslam::test::noise_image(w, w > 100 ? 3 : 5, seed), seed, 0.8, 0.6);
    ++seed;
  }
  run_frame(sim, eslam::test::noise_image(444, 4, 99), 99, 1.0, 1.0);
}

}  // namespace
