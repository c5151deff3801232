// eslam_row_packer: rows of any width packed into zero-padded little-endian
// 64-bit words, last on the final word, under random gaps and stalls.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "Veslam_row_packer.h"
#include "sim/sim_ctrl.h"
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
  std::mt19937 rng(seed);
  std::bernoulli_distribution valid_coin(p_valid), ready_coin(p_ready);
  top.width_i = static_cast<uint16_t>(img.width);
  top.height_i = static_cast<uint16_t>(img.height);
  top.in_valid_i = 0;
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  size_t next = 0, got = 0;
  int mismatches = 0;
  bool have = false;
  while (got < want.size()) {
    if (!have && next < img.pixels.size() && valid_coin(rng)) have = true;
    top.in_valid_i = have;
    if (have) top.in_data_i = img.pixels[next];
    top.out_ready_i = ready_coin(rng);
    top.eval();
    if (top.out_valid_o && top.out_ready_i) {
      const bool last = got + 1 == want.size();
      if ((top.out_data_o != want[got] || (top.out_last_o != 0) != last) && ++mismatches <= 5)
        ADD_FAILURE() << img.width << "x" << img.height << " word " << got << ": " << std::hex
                      << top.out_data_o << " want " << want[got] << ", seed " << std::dec << seed;
      ++got;
    }
    if (top.in_valid_i && top.in_ready_o) {
      have = false;
      ++next;
    }
    sim.tick();
    ASSERT_LT(sim.cycle(), 50 * img.pixels.size() + 1000) << "hang, seed " << seed;
  }
  EXPECT_EQ(next, img.pixels.size());
  EXPECT_EQ(mismatches, 0);
}

TEST(RowPackerRtl, WidthsAroundWordBoundaries) {
  eslam::sim::SimCtrl<Veslam_row_packer> sim;
  sim.reset();
  uint32_t seed = 1;
  for (int w : {1, 7, 8, 9, 15, 16, 17, 53, 533, 1280}) {
    run_frame(sim, eslam::test::noise_image(w, w > 100 ? 3 : 5, seed), seed, 0.8, 0.6);
    ++seed;
  }
  run_frame(sim, eslam::test::noise_image(444, 4, 99), 99, 1.0, 1.0);
}

}  // namespace
