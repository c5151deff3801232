// eslam_orientation_moments against centroid_moments (docs/spec.md, 6): the
// windows of every column of every full row, as eslam_wide_window_buffer
// #(31, EmitPartial) delivers them (columns left of the row start hold
// garbage), of noise, saturated and real smoothed images, under stalls.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "Veslam_orientation_moments.h"
#include "feature/orientation.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "sim/sim_ctrl.h"
#include "stream.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace {

struct Expect {
  int x, y;
  bool full;
  eslam::Moments m;
};

void run(const eslam::GreyImage& s, uint32_t seed, double p_valid, double p_ready) {
  eslam::sim::SimCtrl<Veslam_orientation_moments> sim;
  auto& top = sim.top();
  std::deque<Expect> expected;
  size_t compared = 0;
  // Window i: newest column col of rows yrow-30..yrow.
  const size_t total = static_cast<size_t>(s.width) * (s.height - 30);
  const auto col = [&](size_t i) { return static_cast<int>(i % s.width); };
  const auto yrow = [&](size_t i) { return 30 + static_cast<int>(i / s.width); };
  int mismatches = 0;
  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  std::mt19937& rng = stream.rng();  // the garbage columns, drawn as a window goes out
  stream.feed(
      total,
      [&](size_t i) {
        for (int r = 0; r < 31; ++r)
          for (int c = 0; c < 31; ++c) {
            const int sx = col(i) - 30 + c, sy = yrow(i) - 30 + r;
            const uint8_t v = sx >= 0 ? s.at(sx, sy) : static_cast<uint8_t>(rng());  // garbage
            const int k = r * 31 + c;
            if (k % 4 == 0) top.win_i[k / 4] = 0;
            top.win_i[k / 4] |= uint32_t{v} << (8 * (k % 4));
          }
        top.row_start_i = col(i) == 0;
        top.full_i = col(i) >= 30;
        top.col_i = static_cast<uint16_t>(col(i));
        top.y_i = static_cast<uint16_t>(yrow(i) - 15);
      },
      [&](size_t i) {
        const int x = col(i) - 15, y = yrow(i) - 15;
        const bool full = col(i) >= 30;
        expected.push_back(
            {x, y, full, full ? eslam::centroid_moments(s, x, y) : eslam::Moments{}});
      });
  stream.take([&](size_t) {
    ASSERT_FALSE(expected.empty());
    const Expect e = expected.front();
    expected.pop_front();
    EXPECT_EQ(top.full_o != 0, e.full);
    if (e.full) {
      ++compared;
      const int64_t m10 = static_cast<int32_t>(top.m10_o << 10) >> 10;  // sign-extend 22 bits
      const int64_t m01 = static_cast<int32_t>(top.m01_o << 10) >> 10;
      const bool ok = m10 == e.m.m10 && m01 == e.m.m01 && top.x_o == e.x && top.y_o == e.y;
      if (!ok && ++mismatches <= 5)
        ADD_FAILURE() << "(" << e.x << ", " << e.y << "): rtl (" << m10 << ", " << m01 << ") at ("
                      << top.x_o << ", " << top.y_o << "), model (" << e.m.m10 << ", " << e.m.m01
                      << "), seed " << seed;
    }
  });
  sim.reset();
  ASSERT_TRUE(stream.run(total, 50 * total + 1000));
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(compared, 0u);
}

TEST(OrientationMomentsRtl, NoiseAndSaturated) {
  run(eslam::test::noise_image(70, 40, 1), 1, 1.0, 1.0);
  eslam::GreyImage sat(50, 36);
  for (int y = 0; y < sat.height; ++y)
    for (int x = 0; x < sat.width; ++x) sat.at(x, y) = ((x + 2 * y) % 5 < 2) ? 255 : 0;
  run(sat, 2, 0.7, 0.6);
  eslam::GreyImage white(40, 33, 255);
  run(white, 3, 0.5, 0.9);
}

TEST(OrientationMomentsRtl, RealSmoothedFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_rpy");
  const eslam::GreyImage s = eslam::smooth_image(eslam::load_grey_image(frames[100]));
  // A band of rows keeps the test short.
  eslam::GreyImage band(s.width, 60);
  for (int y = 0; y < band.height; ++y)
    for (int x = 0; x < s.width; ++x) band.at(x, y) = s.at(x, 200 + y);
  run(band, 4, 1.0, 0.9);
}

}  // namespace
