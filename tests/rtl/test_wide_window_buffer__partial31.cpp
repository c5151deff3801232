// verilator-params: -GSize=31 -GEmitPartial=1 -GLanes=1
// eslam_wide_window_buffer (Lanes 1) as the Smoothened Image Cache: 31x31 windows, emitting
// every column of every full row (EmitPartial), as the running sums of
// eslam_moments_lanes need; under random gaps and stalls.
#include <gtest/gtest.h>

#include <algorithm>

#include "Veslam_wide_window_buffer.h"
#include "sim/sim_ctrl.h"
#include "stream.h"
#include "support/images.h"

namespace {

constexpr int kSize = 31, kR = 15;

void run_frame(eslam::sim::SimCtrl<Veslam_wide_window_buffer>& sim, const eslam::GreyImage& img,
               uint32_t seed, double p_valid, double p_ready) {
  auto& top = sim.top();
  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  top.width_i = static_cast<uint16_t>(img.width);
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  // Expected windows: every pixel (col, y) with y >= 2R, in raster order.
  int mismatches = 0;
  const size_t total = static_cast<size_t>(img.width) * (img.height - 2 * kR);
  stream.feed(img.pixels.size(), [&](size_t i) { top.in_data_i = img.pixels[i]; });
  stream.take([&](size_t k) {
    const int ex = static_cast<int>(k % img.width), ey = 2 * kR + static_cast<int>(k / img.width);
    bool ok = top.col_o == ex && top.y_o == ey - kR && (top.full_o != 0) == (ex >= 2 * kR) &&
              (top.row_start_o != 0) == (ex == 0);
    // Columns of this row that already came in must be right; older ones
    // still hold the previous row and are not looked at.
    for (int c = std::max(0, ex - 2 * kR); c <= ex && ok; ++c)
      for (int r = 0; r < kSize && ok; ++r) {
        const int i = r * kSize + (c - ex + 2 * kR);
        const uint8_t got = static_cast<uint8_t>(top.win_o[i / 4] >> (8 * (i % 4)));
        ok = got == img.at(c, ey - 2 * kR + r);
      }
    if (!ok && ++mismatches <= 5)
      ADD_FAILURE() << "window at column " << ex << ", row " << ey << ": col_o " << top.col_o
                    << ", y_o " << top.y_o << ", seed " << seed;
  });
  ASSERT_TRUE(stream.run(total, sim.cycle() + 40 * img.pixels.size() + 100));
  EXPECT_EQ(mismatches, 0);
}

TEST(WindowBufferPartial31Rtl, EveryColumnOfFullRows) {
  eslam::sim::SimCtrl<Veslam_wide_window_buffer> sim;
  eslam::test::reset_idle(sim);
  run_frame(sim, eslam::test::noise_image(70, 40, 1), 1, 1.0, 1.0);
  run_frame(sim, eslam::test::noise_image(45, 35, 2), 2, 0.7, 0.6);
}

}  // namespace
