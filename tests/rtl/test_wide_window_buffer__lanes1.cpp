// verilator-params: -GLanes=1
// eslam_wide_window_buffer at one pixel a clock (Size 9, Lanes 1: the
// 1-pixel pipeline's Image Cache): every full 9x9 window of an image, in raster
// order, with the right centre, for several widths and frames in a row, under
// random input gaps and output stalls.
#include <gtest/gtest.h>

#include <deque>

#include "Veslam_wide_window_buffer.h"
#include "sim/sim_ctrl.h"
#include "stream.h"
#include "support/images.h"

namespace {

constexpr int kSize = 9, kR = 4;

struct Centre {
  int x, y;
};

void run_frames(eslam::sim::SimCtrl<Veslam_wide_window_buffer>& sim, const eslam::GreyImage& img,
                uint32_t seed, double p_valid, double p_ready) {
  auto& top = sim.top();
  std::deque<Centre> expected;
  for (int y = kR; y < img.height - kR; ++y)
    for (int x = kR; x < img.width - kR; ++x) expected.push_back({x, y});
  const size_t total = expected.size();
  int mismatches = 0;

  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  stream.feed(img.pixels.size(), [&](size_t i) { top.in_data_i = img.pixels[i]; });
  stream.take([&](size_t) {
    ASSERT_FALSE(expected.empty()) << "extra window";
    const Centre c = expected.front();
    expected.pop_front();
    bool ok = top.x_o == c.x && top.y_o == c.y && (top.row_start_o != 0) == (c.x == kR) &&
              top.col_o == c.x + kR && top.full_o;
    for (int dy = -kR; dy <= kR && ok; ++dy)
      for (int dx = -kR; dx <= kR && ok; ++dx) {
        const int i = (dy + kR) * kSize + dx + kR;
        const uint8_t got = static_cast<uint8_t>(top.win_o[i / 4] >> (8 * (i % 4)));
        ok = got == img.at(c.x + dx, c.y + dy);
      }
    if (!ok && ++mismatches <= 5)
      ADD_FAILURE() << "window for (" << c.x << ", " << c.y << ") wrong: got centre (" << top.x_o
                    << ", " << top.y_o << "), seed " << seed;
  });
  eslam::test::run_raster_frame(sim, stream, img.width, img.pixels.size(), total);
  EXPECT_EQ(mismatches, 0);
}

TEST(WindowBufferRtl, FullRate) {
  eslam::sim::SimCtrl<Veslam_wide_window_buffer> sim;
  eslam::test::reset_idle(sim);
  run_frames(sim, eslam::test::noise_image(64, 20, 1), 1, 1.0, 1.0);
}

TEST(WindowBufferRtl, StallsAndSeveralFramesOfDifferentWidths) {
  eslam::sim::SimCtrl<Veslam_wide_window_buffer> sim;
  eslam::test::reset_idle(sim);
  uint32_t seed = 2;
  for (int w : {37, 64, 101, 1280}) {
    run_frames(sim, eslam::test::noise_image(w, w == 1280 ? 12 : 23, seed), seed, 0.7, 0.6);
    ++seed;
  }
}

}  // namespace
