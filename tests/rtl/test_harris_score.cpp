// eslam_harris_score against harris_score (docs/spec.md, 3): every window of
// real frames and of saturated / noise images, streamed in raster order as the
// window buffer delivers them, under random input gaps and output stalls.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "Veslam_harris_score.h"
#include "feature/harris.h"
#include "io/image_io.h"
#include "sim/sim_ctrl.h"
#include "stream.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace {

struct Expect {
  int x, y;
  bool full;
  int32_t score;
};

// Streams every 9x9 window of `img` (centres 4 <= x < W-4, 4 <= y < H-4).
void run(const eslam::GreyImage& img, uint32_t seed, double p_valid, double p_ready) {
  eslam::sim::SimCtrl<Veslam_harris_score> sim;
  auto& top = sim.top();
  std::vector<std::pair<int, int>> centres;
  for (int y = 4; y < img.height - 4; ++y)
    for (int x = 4; x < img.width - 4; ++x) centres.push_back({x, y});
  std::deque<Expect> expected;
  size_t compared = 0;
  int mismatches = 0;
  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  stream.feed(
      centres.size(),
      [&](size_t i) {
        const auto [x, y] = centres[i];
        for (int w = 0; w < 21; ++w) top.win_i[w] = 0;
        for (int dy = -4; dy <= 4; ++dy)
          for (int dx = -4; dx <= 4; ++dx) {
            const int k = (dy + 4) * 9 + dx + 4;
            top.win_i[k / 4] |= uint32_t{img.at(x + dx, y + dy)} << (8 * (k % 4));
          }
        top.in_row_start_i = (x == 4);
      },
      [&](size_t i) {
        const auto [x, y] = centres[i];
        const bool full = x - 4 >= 6;  // 7th window of the row or later
        expected.push_back({x, y, full, full ? eslam::harris_score(img, x, y) : 0});
      });
  stream.take([&](size_t) {
    ASSERT_FALSE(expected.empty());
    const Expect e = expected.front();
    expected.pop_front();
    EXPECT_EQ(top.full_o != 0, e.full) << "at (" << e.x << ", " << e.y << ")";
    if (e.full) {
      ++compared;
      const int32_t got = static_cast<int32_t>(top.score_o);
      if (got != e.score && ++mismatches <= 5)
        ADD_FAILURE() << "(" << e.x << ", " << e.y << "): rtl " << got << ", model " << e.score
                      << ", seed " << seed;
    }
  });
  sim.reset();
  ASSERT_TRUE(stream.run(centres.size(), 50 * centres.size() + 1000));
  EXPECT_EQ(mismatches, 0);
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
