// eslam_wide_window_buffer (Size 9, Lanes 4; test_wide_window_buffer__*.cpp
// other parameters): for every beat it emits, the centre and the full mask of
// each lane, the beat's column and row start, and every pixel of each full
// lane's window, against the image;
// the emitted beats exactly the raster beats with a window reaching column 0
// or right of it, so every full window of the image is shown once. Widths
// that are and are not multiples of the lane count, several frames in a row,
// random input gaps and output stalls, padding lanes of a distinct value.
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <vector>

#include "Veslam_wide_window_buffer.h"
#include "sim/sim_ctrl.h"
#include "stream.h"
#include "support/images.h"

// The verilated parameters (test_wide_window_buffer__*.cpp override them).
#ifndef ESLAM_WWB_SIZE
#define ESLAM_WWB_SIZE 9
#endif
#ifndef ESLAM_WWB_LANES
#define ESLAM_WWB_LANES 4
#endif

namespace {

using Model = Veslam_wide_window_buffer;
constexpr int kSize = ESLAM_WWB_SIZE, kR = (kSize - 1) / 2;
constexpr int kLanes = ESLAM_WWB_LANES;
constexpr int kCols = kSize - 1 + kLanes;
constexpr uint32_t kCoordMask = (1u << 11) - 1;

struct ExpectedBeat {
  int b, y;        // beat and input row
  bool row_start;  // the row's first emitted beat
};

// Element (r, c) of the window region (8-bit elements).
uint8_t region(const Model& top, int r, int c) {
  const int i = r * kCols + c;
  return static_cast<uint8_t>(top.win_o[i / 4] >> (8 * (i % 4)));
}

uint32_t in_word(const eslam::GreyImage& img, int b, int y) {
  uint32_t word = 0;
  for (int k = 0; k < kLanes; ++k) {
    const int x = b * kLanes + k;
    const uint8_t v = x < img.width ? img.at(x, y) : static_cast<uint8_t>(0xA5 ^ (17 * k));
    word |= static_cast<uint32_t>(v) << (8 * k);
  }
  return word;
}

void run_frame(eslam::sim::SimCtrl<Model>& sim, const eslam::GreyImage& img, uint32_t seed,
               double p_valid, double p_ready) {
  auto& top = sim.top();
  const int beats = (img.width + kLanes - 1) / kLanes;
  std::deque<ExpectedBeat> expected;
  size_t windows = 0;
  for (int y = 2 * kR; y < img.height; ++y) {
    bool first = true;
    for (int b = 0; b < beats; ++b)
      if (b * kLanes + kLanes - 1 >= 2 * kR) {
        expected.push_back({b, y, first});
        first = false;
      }
  }
  const size_t total = expected.size();
  int mismatches = 0;

  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  stream.feed(static_cast<size_t>(beats) * img.height, [&](size_t i) {
    top.in_data_i = in_word(img, static_cast<int>(i % beats), static_cast<int>(i / beats));
  });
  stream.take([&](size_t) {
    ASSERT_FALSE(expected.empty()) << "extra beat";
    const ExpectedBeat e = expected.front();
    expected.pop_front();
    const int x0 = e.b * kLanes - kR, cy = e.y - kR;
    bool ok = top.x_o == (static_cast<uint32_t>(x0) & kCoordMask) && top.y_o == cy &&
              top.col_o == e.b * kLanes && (top.row_start_o != 0) == e.row_start;
    for (int k = 0; k < kLanes && ok; ++k) {
      const int right = e.b * kLanes + k;  // the window's right column
      const bool full = right >= 2 * kR && right < img.width;
      ok = ((top.full_o >> k) & 1u) == (full ? 1u : 0u);
      if (full) ++windows;
      for (int dy = -kR; dy <= kR && ok && full; ++dy)
        for (int dx = -kR; dx <= kR && ok; ++dx)
          ok = region(top, dy + kR, k + dx + kR) == img.at(x0 + k + dx, cy + dy);
    }
    if (!ok && ++mismatches <= 5)
      ADD_FAILURE() << "beat " << e.b << " of row " << e.y << " wrong: got x " << top.x_o
                    << ", y " << top.y_o << ", full 0x" << std::hex << int{top.full_o} << std::dec
                    << ", width " << img.width << ", seed " << seed;
  });
  eslam::test::run_raster_frame(sim, stream, img.width, static_cast<size_t>(beats) * img.height,
                                total);
  EXPECT_EQ(mismatches, 0);
  // Every full window of the image, once.
  EXPECT_EQ(windows, static_cast<size_t>(img.width - 2 * kR) * (img.height - 2 * kR));
}

TEST(WideWindowBufferRtl, FullRate) {
  eslam::sim::SimCtrl<Model> sim;
  eslam::test::reset_idle(sim);
  run_frame(sim, eslam::test::noise_image(64, 20, 1), 1, 1.0, 1.0);
}

TEST(WideWindowBufferRtl, StallsAndSeveralFramesOfDifferentWidths) {
  eslam::sim::SimCtrl<Model> sim;
  eslam::test::reset_idle(sim);
  uint32_t seed = 2;
  // 37 .. 40: every remainder modulo the lanes; 533, 444, 370: pyramid levels.
  for (int w : {37, 38, 39, 40, 101, 533, 444, 370, 1280}) {
    const int h = w >= 370 ? 2 * kR + 3 : 2 * kR + 7;
    run_frame(sim, eslam::test::noise_image(w, h, seed), seed, 0.7, 0.6);
    ++seed;
  }
}

}  // namespace
