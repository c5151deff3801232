// eslam_harris_lanes (Lanes centres a beat, latency 14; built at 4 lanes here,
// at 1 and 2 by the __lanes1 / __lanes2 variants): each lane's score and full
// flag against harris_score (docs/spec.md 3) on every beat of an image's rows,
// as eslam_wide_window_buffer gives them (lane 0 at 4, 4 + Lanes, ...; the
// last beat of a row reaching past the image with garbage in its padding
// columns), on a real frame, on saturated extremes (the largest |Ix|, |Iy|,
// |Ix + Iy| and sums), on every width remainder mod 4, under input gaps and
// output stalls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "Veslam_harris_lanes.h"
#include "tests/rtl/lanes.h"
#include "feature/harris.h"
#include "io/image_io.h"
#include "pipeline.h"
#include "support/images.h"
#include "support/port_bits.h"
#include "support/tum_data.h"

namespace {

using Model = Veslam_harris_lanes;
using eslam::test::port_bits;
constexpr int kCols = 8 + kLanes;

struct Beat {
  int x0, y;  // lane 0's centre
};

// Every beat of the rows 4 .. h - 5: lane 0 at 4, 8, .. while it lies inside
// (x0 <= w - 5); lanes past w - 5 in a row's last beat are padding.
std::vector<Beat> all_beats(const eslam::GreyImage& img) {
  std::vector<Beat> beats;
  for (int y = 4; y < img.height - 4; ++y)
    for (int x0 = 4; x0 <= img.width - 5; x0 += kLanes) beats.push_back({x0, y});
  return beats;
}

// A byte for a region column past the image: any value, the same each call.
uint8_t garbage(size_t beat, int r, int c) {
  uint32_t h = static_cast<uint32_t>(beat) * 2654435761u ^ static_cast<uint32_t>(r * 131 + c);
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  return static_cast<uint8_t>(h >> 24);
}

void put_region(Model& top, const eslam::GreyImage& img, const Beat& b, size_t i) {
  eslam::test::set_port_bytes(top.region_i, 9 * kCols, [&](int e) {
    const int r = e / kCols, c = e % kCols, x = b.x0 - 4 + c;
    return x < img.width ? img.at(x, b.y - 4 + r) : garbage(i, r, c);
  });
  top.in_row_start_i = b.x0 == 4;
}

// Runs the beats of `img`; returns how many lane scores were compared.
size_t run(const eslam::GreyImage& img, uint32_t seed, double p_valid, double p_ready) {
  const std::vector<Beat> beats = all_beats(img);
  size_t compared = 0;
  eslam::test::expect_one_output_per_input<Model>(
      {p_valid, p_ready, seed}, beats.size(),
      [&](Model& top, size_t i) { put_region(top, img, beats[i], i); },
      [&](const Model& top, size_t i) -> ::testing::AssertionResult {
        const Beat& b = beats[i];
        for (int k = 0; k < kLanes; ++k) {
          const int x = b.x0 + k;
          const bool full = x >= 10;  // its 7 columns seen since the row's first beat (x0 = 4)
          const bool got_full = port_bits(top.full_o, k, 1) != 0;
          if (got_full != full)
            return ::testing::AssertionFailure() << "lane " << k << " at (" << x << ", " << b.y
                                                 << "): full " << got_full << ", want " << full
                                                 << ", seed " << seed;
          if (!full || x > img.width - 5) continue;  // not meaningful, or a padding lane
          ++compared;
          const int32_t got = static_cast<int32_t>(port_bits(top.score_o, 32 * k, 32));
          const int32_t want = eslam::harris_score(img, x, b.y);
          if (got != want)
            return ::testing::AssertionFailure() << "lane " << k << " at (" << x << ", " << b.y
                                                 << "): rtl " << got << ", model " << want
                                                 << ", seed " << seed;
        }
        return ::testing::AssertionSuccess();
      });
  return compared;
}

// The number of centres with a meaningful score: x in 10 .. w - 5, y in 4 .. h - 5.
size_t scored_centres(const eslam::GreyImage& img) {
  return static_cast<size_t>(std::max(0, img.width - 14)) *
         static_cast<size_t>(std::max(0, img.height - 8));
}

void expect_every_centre(const eslam::GreyImage& img, uint32_t seed, double p_valid,
                         double p_ready) {
  const size_t compared = run(img, seed, p_valid, p_ready);
  if (::testing::Test::HasFatalFailure()) return;  // the run stopped
  EXPECT_EQ(compared, scored_centres(img)) << img.width << "x" << img.height;
}

// The largest |Ix|, |Iy|, |Ix + Iy| of `img`, the largest window sums and the
// score's range over its scored centres: to show the test images reach the
// extremes.
struct Extremes {
  int ix = 0, iy = 0, sum = 0;
  int64_t sxx = 0, syy = 0, sxy = 0;  // sxy: the largest |sum Ix Iy|
  int32_t score_lo = 0, score_hi = 0;
};

void add_extremes(const eslam::GreyImage& img, Extremes& e) {
  auto grad = [&](int x, int y, int& ix, int& iy) {
    auto p = [&](int dx, int dy) { return int{img.at(x + dx, y + dy)}; };
    ix = (p(1, -1) - p(-1, -1)) + 2 * (p(1, 0) - p(-1, 0)) + (p(1, 1) - p(-1, 1));
    iy = (p(-1, 1) - p(-1, -1)) + 2 * (p(0, 1) - p(0, -1)) + (p(1, 1) - p(1, -1));
  };
  for (int y = 1; y < img.height - 1; ++y)
    for (int x = 1; x < img.width - 1; ++x) {
      int ix = 0, iy = 0;
      grad(x, y, ix, iy);
      e.ix = std::max(e.ix, std::abs(ix));
      e.iy = std::max(e.iy, std::abs(iy));
      e.sum = std::max(e.sum, std::abs(ix + iy));
    }
  for (int y = 4; y < img.height - 4; ++y)
    for (int x = 10; x < img.width - 4; ++x) {
      int64_t sxx = 0, syy = 0, sxy = 0;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
          int ix = 0, iy = 0;
          grad(x + dx, y + dy, ix, iy);
          sxx += ix * ix;
          syy += iy * iy;
          sxy += ix * iy;
        }
      e.sxx = std::max(e.sxx, sxx);
      e.syy = std::max(e.syy, syy);
      e.sxy = std::max(e.sxy, sxy < 0 ? -sxy : sxy);
      const int32_t score = eslam::harris_score(img, x, y);
      e.score_lo = std::min(e.score_lo, score);
      e.score_hi = std::max(e.score_hi, score);
    }
}

TEST(HarrisLanesRtl, SaturatedExtremes) {
  using eslam::test::image_of;
  const std::vector<eslam::GreyImage> images = {
      // 0/255 checkerboards of 2x3, 1x1 and 3x3 blocks.
      image_of(41, 24, [](int x, int y) { return ((x / 2 + y / 3) % 2) ? 255 : 0; }),
      image_of(38, 20, [](int x, int y) { return ((x + y) % 2) ? 255 : 0; }),
      image_of(44, 22, [](int x, int y) { return ((x / 3 + y / 3) % 2) ? 0 : 255; }),
      // Edges: vertical and horizontal stripes (|Ix| or |Iy| = 1020 on whole
      // columns or rows), diagonal (|Ix + Iy| = 1530), and their crossings.
      image_of(39, 20, [](int x, int) { return (x / 2) % 2 ? 255 : 0; }),
      image_of(40, 21, [](int, int y) { return (y / 2) % 2 ? 255 : 0; }),
      image_of(43, 23, [](int x, int y) { return ((x + y) / 3) % 2 ? 255 : 0; }),
      image_of(42, 25, [](int x, int y) { return ((x - y + 64) / 2) % 2 ? 0 : 255; }),
      image_of(37, 20, [](int x, int y) { return (x % 4 < 2) != (y % 4 < 2) ? 255 : 0; }),
  };
  Extremes e;
  for (size_t i = 0; i < images.size(); ++i) {
    add_extremes(images[i], e);
    expect_every_centre(images[i], static_cast<uint32_t>(10 + i), i % 2 ? 0.7 : 1.0,
                        i % 2 ? 0.6 : 1.0);
  }
  // The bounds of docs/spec.md 3 reached: |Ix|, |Iy| <= 1020, |Ix + Iy| = 2 |D|
  // <= 1530, the box sums of squares at 49 * 1020^2 (the stripes).
  EXPECT_EQ(e.ix, 1020);
  EXPECT_EQ(e.iy, 1020);
  EXPECT_EQ(e.sum, 1530);
  EXPECT_EQ(e.sxx, 49 * 1020 * 1020);
  EXPECT_EQ(e.syy, 49 * 1020 * 1020);
  EXPECT_GT(e.sxy, int64_t{1} << 24);
  EXPECT_GT(e.score_hi, int32_t{1} << 25);
  EXPECT_LT(e.score_lo, -(int32_t{1} << 24));
}

TEST(HarrisLanesRtl, EveryWidthRemainderUnderGapsAndStalls) {
  for (int w = 37; w <= 44; ++w) {  // w mod 4 = 1, 2, 3, 0, twice
    expect_every_centre(eslam::test::noise_image(w, 15, static_cast<uint64_t>(w)),
                        static_cast<uint32_t>(w), 0.6, 0.5);
    expect_every_centre(eslam::test::noise_image(w, 13, static_cast<uint64_t>(w + 100), 0, 1),
                        static_cast<uint32_t>(w + 100), 0.9, 0.3);
  }
  // Narrow rows (3 or 4 beats) and a long one.
  expect_every_centre(eslam::test::noise_image(14, 12, 1), 1, 0.5, 0.5);
  expect_every_centre(eslam::test::noise_image(15, 12, 2), 2, 1.0, 0.4);
  expect_every_centre(eslam::test::noise_image(533, 10, 3), 3, 0.8, 0.7);
}

TEST(HarrisLanesRtl, EveryBeatOfARealFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  expect_every_centre(eslam::load_grey_image(frames[0]), 4, 0.9, 0.9);
}

}  // namespace
