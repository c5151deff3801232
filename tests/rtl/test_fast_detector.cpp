// eslam_fast_detector against is_fast9_corner (docs/spec.md, 2) at both
// thresholds, on windows built to sit on the comparison boundaries and on every
// window of a real frame, under random input gaps and output stalls.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "Veslam_fast_detector.h"
#include "feature/fast.h"
#include "io/image_io.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/tum_data.h"

namespace {

struct Window {
  std::array<uint8_t, 49> px;  // (dy + 3) * 7 + dx + 3
  int t_hi, t_lo;
};

struct Flags {
  bool corner, strong;
  bool operator==(const Flags& o) const { return corner == o.corner && strong == o.strong; }
};

Flags golden(const Window& w) {
  eslam::GreyImage img(7, 7);
  for (int i = 0; i < 49; ++i) img.pixels[i] = w.px[i];
  return {eslam::is_fast9_corner(img, 3, 3, w.t_lo), eslam::is_fast9_corner(img, 3, 3, w.t_hi)};
}

// Streams the windows through the RTL and compares every output in order.
void run(const std::vector<Window>& windows, uint32_t seed, double p_valid, double p_ready) {
  eslam::test::expect_one_output_per_input<Veslam_fast_detector>(
      {p_valid, p_ready, seed}, windows.size(),
      [&](Veslam_fast_detector& top, size_t i) {
        const Window& w = windows[i];
        for (int word = 0; word < 13; ++word) top.win_i[word] = 0;
        for (int k = 0; k < 49; ++k) top.win_i[k / 4] |= uint32_t{w.px[k]} << (8 * (k % 4));
        top.thresh_hi_i = static_cast<uint8_t>(w.t_hi);
        top.thresh_lo_i = static_cast<uint8_t>(w.t_lo);
      },
      [&](const Veslam_fast_detector& top, size_t k) {
        const Flags got{top.corner_o != 0, top.strong_o != 0};
        const Flags want = golden(windows[k]);
        if (got == want) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure()
               << "window " << k << " (seed " << seed << "): corner " << got.corner << "/"
               << want.corner << ", strong " << got.strong << "/" << want.strong;
      });
}

// Circle pixels drawn from the values around v +- t, so that every strict
// comparison is exercised at its boundary, including arcs across index 15 -> 0.
std::vector<Window> boundary_windows(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Window> out;
  for (int k = 0; k < n; ++k) {
    Window w{};
    for (auto& p : w.px) p = static_cast<uint8_t>(rng());
    const int v = static_cast<int>(rng() % 256);
    w.t_hi = static_cast<int>(rng() % 64);
    w.t_lo = static_cast<int>(rng() % (w.t_hi + 1));
    if (k % 50 == 0) w.t_hi = w.t_lo = (k % 100 == 0) ? 0 : 255;
    w.px[24] = static_cast<uint8_t>(v);
    const int t = (rng() % 2) ? w.t_hi : w.t_lo;
    const int cand[6] = {v + t + 1, v + t, v - t, v - t - 1, v + t + 5, v - t - 5};
    for (int idx : {45, 46, 40, 34, 27, 20, 12, 4, 3, 2, 8, 14, 21, 28, 36, 44}) {
      const int c = cand[rng() % 6];
      w.px[idx] = static_cast<uint8_t>(std::clamp(c, 0, 255));
    }
    out.push_back(w);
  }
  return out;
}

TEST(FastDetectorRtl, BoundaryWindowsFullRate) { run(boundary_windows(20000, 1), 1, 1.0, 1.0); }

TEST(FastDetectorRtl, BoundaryWindowsUnderStalls) {
  for (uint32_t seed : {2u, 3u, 4u}) run(boundary_windows(5000, seed), seed, 0.7, 0.6);
}

TEST(FastDetectorRtl, EveryWindowOfARealFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  const eslam::GreyImage img = eslam::load_grey_image(frames[0]);
  std::vector<Window> windows;
  for (const auto& [x, y] : eslam::test::window_centres(img.width, img.height, 3))
    windows.push_back({eslam::test::window_7x7(img, x, y), 20, 7});
  run(windows, 7, 1.0, 0.9);
}

}  // namespace
