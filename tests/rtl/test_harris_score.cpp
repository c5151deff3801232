// eslam_harris_score against harris_score (docs/spec.md, 3): every window of
// real frames and of saturated / noise images, streamed in raster order as the
// window buffer delivers them, under random input gaps and output stalls.
#include <gtest/gtest.h>

#include <vector>

#include "Veslam_harris_score.h"
#include "feature/harris.h"
#include "io/image_io.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace {

// Streams every 9x9 window of `img` (centres 4 <= x < W-4, 4 <= y < H-4).
void run(const eslam::GreyImage& img, uint32_t seed, double p_valid, double p_ready) {
  const std::vector<std::pair<int, int>> centres =
      eslam::test::window_centres(img.width, img.height, 4);
  size_t compared = 0;
  eslam::test::expect_one_output_per_input<Veslam_harris_score>(
      {p_valid, p_ready, seed}, centres.size(),
      [&](Veslam_harris_score& top, size_t i) {
        const auto [x, y] = centres[i];
        for (int w = 0; w < 21; ++w) top.win_i[w] = 0;
        for (int dy = -4; dy <= 4; ++dy)
          for (int dx = -4; dx <= 4; ++dx) {
            const int k = (dy + 4) * 9 + dx + 4;
            top.win_i[k / 4] |= uint32_t{img.at(x + dx, y + dy)} << (8 * (k % 4));
          }
        top.in_row_start_i = (x == 4);
      },
      [&](const Veslam_harris_score& top, size_t i) {
        const auto [x, y] = centres[i];
        const bool full = x - 4 >= 6;  // 7th window of the row or later
        EXPECT_EQ(top.full_o != 0, full) << "at (" << x << ", " << y << ")";
        if (!full) return ::testing::AssertionSuccess();
        ++compared;
        const int32_t got = static_cast<int32_t>(top.score_o);
        const int32_t want = eslam::harris_score(img, x, y);
        if (got == want) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "(" << x << ", " << y << "): rtl " << got
                                             << ", model " << want << ", seed " << seed;
      });
  if (::testing::Test::HasFatalFailure()) return;  // the run stopped
  EXPECT_GT(compared, centres.size() / 2);
}

TEST(HarrisScoreRtl, SaturatedCheckerboardsAndNoise) {
  eslam::GreyImage cb(40, 24);
  for (int y = 0; y < cb.height; ++y)
    for (int x = 0; x < cb.width; ++x) cb.at(x, y) = ((x / 2 + y / 3) % 2) ? 255 : 0;
  run(cb, 1, 1.0, 1.0);
  run(eslam::test::noise_image(64, 40, 7), 2, 0.6, 0.5);
  run(eslam::test::noise_image(48, 30, 8, 0, 1), 3, 0.8, 0.3);
}

TEST(HarrisScoreRtl, EveryWindowOfRealFrames) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  run(eslam::load_grey_image(frames[0]), 4, 1.0, 1.0);
  run(eslam::load_grey_image(frames[5]), 5, 0.9, 0.8);
}

}  // namespace
