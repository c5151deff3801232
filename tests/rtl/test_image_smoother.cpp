// eslam_image_smoother against smooth_pixel (docs/spec.md, 5) on flat,
// saturated, rounding-boundary and random windows and on every window of a
// real frame, under random input gaps and output stalls.
#include <gtest/gtest.h>

#include <array>
#include <deque>
#include <random>
#include <vector>

#include "Veslam_image_smoother.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "sim/sim_ctrl.h"
#include "stream.h"
#include "support/tum_data.h"

namespace {

using Window = std::array<uint8_t, 49>;  // (dy + 3) * 7 + dx + 3

int golden(const Window& w) {
  eslam::GreyImage img(7, 7);
  for (int i = 0; i < 49; ++i) img.pixels[i] = w[i];
  return eslam::smooth_pixel(img, 3, 3);
}

void run(const std::vector<Window>& windows, uint32_t seed, double p_valid, double p_ready) {
  eslam::sim::SimCtrl<Veslam_image_smoother> sim;
  auto& top = sim.top();
  std::deque<int> expected;
  int mismatches = 0;
  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  stream.feed(
      windows.size(),
      [&](size_t i) {
        for (int word = 0; word < 13; ++word) top.win_i[word] = 0;
        for (int k = 0; k < 49; ++k) top.win_i[k / 4] |= uint32_t{windows[i][k]} << (8 * (k % 4));
      },
      [&](size_t i) { expected.push_back(golden(windows[i])); });
  stream.take([&](size_t k) {
    ASSERT_FALSE(expected.empty());
    if (top.pixel_o != expected.front() && ++mismatches <= 5)
      ADD_FAILURE() << "window " << k << ": rtl " << int(top.pixel_o) << ", model "
                    << expected.front() << ", seed " << seed;
    expected.pop_front();
  });
  sim.reset();
  ASSERT_TRUE(stream.run(windows.size(), 50 * windows.size() + 1000));
  EXPECT_EQ(mismatches, 0);
}

TEST(ImageSmootherRtl, FlatSaturatedAndRandomWindows) {
  std::vector<Window> w;
  for (int v = 0; v < 256; ++v) {
    Window f;
    f.fill(static_cast<uint8_t>(v));
    w.push_back(f);
  }
  std::mt19937 rng(1);
  for (int k = 0; k < 20000; ++k) {
    Window r;
    for (auto& p : r) p = static_cast<uint8_t>((k % 4 == 0) ? ((rng() & 1) ? 255 : 0) : rng());
    w.push_back(r);
  }
  // One pixel off a flat field moves the sum by w_i w_j: sums near the rounding
  // boundary k * 65536 + 32768.
  for (int v = 0; v < 255; ++v)
    for (int idx : {0, 3, 24, 48}) {
      Window f;
      f.fill(static_cast<uint8_t>(v));
      f[idx] = static_cast<uint8_t>(v + 1);
      w.push_back(f);
    }
  run(w, 1, 1.0, 1.0);
  run(w, 2, 0.6, 0.5);
}

TEST(ImageSmootherRtl, EveryWindowOfARealFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg3_long_office_household");
  const eslam::GreyImage img = eslam::load_grey_image(frames[0]);
  std::vector<Window> windows;
  for (int y = 3; y < img.height - 3; ++y)
    for (int x = 3; x < img.width - 3; ++x) {
      Window w;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) w[(dy + 3) * 7 + dx + 3] = img.at(x + dx, y + dy);
      windows.push_back(w);
    }
  run(windows, 3, 1.0, 0.9);
}

}  // namespace
