// eslam_image_smoother against smooth_pixel (docs/spec.md, 5) on flat,
// saturated, rounding-boundary and random windows and on every window of a
// real frame, under random input gaps and output stalls.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "Veslam_image_smoother.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/tum_data.h"

namespace {

using Window = std::array<uint8_t, 49>;  // (dy + 3) * 7 + dx + 3

int golden(const Window& w) {
  eslam::GreyImage img(7, 7);
  for (int i = 0; i < 49; ++i) img.pixels[i] = w[i];
  return eslam::smooth_pixel(img, 3, 3);
}

void run(const std::vector<Window>& windows, uint32_t seed, double p_valid, double p_ready) {
  eslam::test::expect_one_output_per_input<Veslam_image_smoother>(
      {p_valid, p_ready, seed}, windows.size(),
      [&](Veslam_image_smoother& top, size_t i) {
        for (int word = 0; word < 13; ++word) top.win_i[word] = 0;
        for (int k = 0; k < 49; ++k) top.win_i[k / 4] |= uint32_t{windows[i][k]} << (8 * (k % 4));
      },
      [&](const Veslam_image_smoother& top, size_t k) {
        const int want = golden(windows[k]);
        if (top.pixel_o == want) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "window " << k << ": rtl " << int(top.pixel_o)
                                             << ", model " << want << ", seed " << seed;
      });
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
  for (const auto& [x, y] : eslam::test::window_centres(img.width, img.height, 3))
    windows.push_back(eslam::test::window_7x7(img, x, y));
  run(windows, 3, 1.0, 0.9);
}

}  // namespace
