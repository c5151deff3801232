// eslam_row_packer: rows of any width packed into zero-padded little-endian
// 64-bit words, last on the final word, under random gaps and stalls; at
// Lanes 2, inputs of 1 or 2 bytes in a random mix (words completed by the
// first byte and continued by the second, rows ending on either).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "Veslam_row_packer.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/images.h"
#define ESLAM_LANES_DEFAULT 1  // the packer's default: bytes an input at most
#include "tests/rtl/lanes.h"

namespace {


// The inputs of a frame: {bytes, count}, a row split into pieces of 1 ..
// kLanes bytes (random; all of kLanes where `full`), never across a row end.
std::vector<std::pair<uint32_t, int>> pieces(const eslam::GreyImage& img, uint32_t seed,
                                             bool full) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> count(1, kLanes);
  std::vector<std::pair<uint32_t, int>> out;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width;) {
      const int n = std::min(full ? kLanes : count(rng), img.width - x);
      uint32_t data = 0;
      for (int i = 0; i < n; ++i) data |= uint32_t{img.at(x + i, y)} << (8 * i);
      out.emplace_back(data, n);
      x += n;
    }
  return out;
}

void run_frame(eslam::sim::SimCtrl<Veslam_row_packer>& sim, const eslam::GreyImage& img,
               uint32_t seed, double p_valid, double p_ready, bool full = false) {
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
  const auto in = pieces(img, seed, full);
  top.width_i = static_cast<uint16_t>(img.width);
  top.height_i = static_cast<uint16_t>(img.height);
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  stream.feed(in.size(), [&top, &in](size_t i) {
    top.in_data_i = in[i].first;
    top.in_count_i = static_cast<uint8_t>(in[i].second);
  });
  int mismatches = 0;
  stream.take([&](size_t k) {
    const bool last = k + 1 == want.size();
    if ((top.out_data_o != want[k] || (top.out_last_o != 0) != last) && ++mismatches <= 5)
      ADD_FAILURE() << img.width << "x" << img.height << " word " << k << ": " << std::hex
                    << top.out_data_o << " want " << want[k] << ", seed " << std::dec << seed;
  });
  ASSERT_TRUE(stream.run(want.size(), sim.cycle() + 50 * in.size() + 1000));
  EXPECT_EQ(stream.sent(), in.size());
  EXPECT_EQ(mismatches, 0);
}

TEST(RowPackerRtl, WidthsAroundWordBoundaries) {
  eslam::sim::SimCtrl<Veslam_row_packer> sim;
  eslam::test::reset_idle(sim);
  uint32_t seed = 1;
  for (int w : {1, 2, 3, 5, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 25, 53, 533, 1280}) {
    for (const bool full : {false, true}) {
      run_frame(sim, eslam::test::noise_image(w, w > 100 ? 3 : 5, seed), seed, 0.8, 0.6, full);
      ++seed;
    }
  }
  run_frame(sim, eslam::test::noise_image(444, 4, 99), 99, 1.0, 1.0);
  run_frame(sim, eslam::test::noise_image(17, 9, 98), 98, 1.0, 1.0, true);  // 2 + ... + 2, 1: rows 8 m + 1
}

}  // namespace
