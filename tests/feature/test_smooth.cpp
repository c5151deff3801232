// Image Smoother (feature/smooth.h): 7x7 separable Gaussian in integers,
//   S(x, y) = (sum_{i,j} w[j+3] w[i+3] I(x+i, y+j) + 2^15) >> 16, 0 within 3 of an edge.
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <utility>

#include "common/image.h"
#include "common/tables.h"
#include "feature/smooth.h"
#include "support/images.h"

namespace eslam {
namespace {

using test::noise_image;
using test::rotate_quarter;

bool interior(const GreyImage& img, int x, int y) {
  return x >= 3 && x < img.width - 3 && y >= 3 && y < img.height - 3;
}

// The 2-D sum of the spec, written out independently of the model.
int64_t weighted_sum(const GreyImage& img, int x, int y) {
  const auto& w = tables::kGaussWeights;
  int64_t s = 0;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) s += int64_t{w[j + 3]} * w[i + 3] * img.at(x + i, y + j);
  return s;
}

TEST(SmoothWeights, SumTo256AndSymmetric) {
  const auto& w = tables::kGaussWeights;
  EXPECT_EQ(std::accumulate(std::begin(w), std::end(w), 0), 256);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(w[i], w[6 - i]) << "tap " << i;
  // Gaussian shape: increasing towards the centre.
  for (int i = 0; i < 3; ++i) EXPECT_LT(w[i], w[i + 1]) << "tap " << i;
  EXPECT_EQ(tables::kSmoothShift, 16);  // 256 * 256 = 2^16
}

TEST(Smooth, FlatImageSmoothsToItsValue) {
  // sum = v * 256 * 256 = v * 2^16, so S = (v 2^16 + 2^15) >> 16 = v.
  for (int v = 0; v <= 255; ++v) {
    const GreyImage img(16, 12, static_cast<uint8_t>(v));
    const GreyImage s = smooth_image(img);
    ASSERT_EQ(s.width, img.width);
    ASSERT_EQ(s.height, img.height);
    for (int y = 3; y < img.height - 3; ++y)
      for (int x = 3; x < img.width - 3; ++x) {
        ASSERT_EQ(s.at(x, y), v) << "v " << v << " at " << x << "," << y;
        ASSERT_EQ(smooth_pixel(img, x, y), v) << "v " << v << " at " << x << "," << y;
      }
  }
}

TEST(Smooth, SaturatedStaysSaturated) {
  // 255 * 2^16 + 2^15 < 256 * 2^16: no overflow past 255, no wrap to 0.
  const GreyImage img(64, 64, 255);
  const GreyImage s = smooth_image(img);
  for (int y = 3; y < 61; ++y)
    for (int x = 3; x < 61; ++x) ASSERT_EQ(s.at(x, y), 255) << x << "," << y;
  // Noise at the top of the range never leaves 0..255 either.
  const GreyImage hot = noise_image(40, 40, 99, 250, 255);
  const GreyImage hs = smooth_image(hot);
  for (int y = 3; y < 37; ++y)
    for (int x = 3; x < 37; ++x) {
      ASSERT_GE(hs.at(x, y), 250);
      ASSERT_EQ(hs.at(x, y), smooth_pixel(hot, x, y));
    }
}

TEST(Smooth, SeparableEqualsTwoDimensionalSum) {
  struct Case {
    int w, h;
    uint64_t seed;
    int lo, hi;
  };
  const Case cases[] = {{64, 64, 1, 0, 255},   {97, 71, 2, 0, 255}, {7, 7, 3, 0, 255},
                        {8, 30, 4, 0, 255},    {30, 8, 5, 0, 255},  {128, 96, 6, 0, 1},
                        {80, 80, 7, 200, 255}, {64, 64, 8, 0, 15}};
  for (const Case& c : cases) {
    const GreyImage img = noise_image(c.w, c.h, c.seed, c.lo, c.hi);
    const GreyImage s = smooth_image(img);
    for (int y = 3; y < c.h - 3; ++y)
      for (int x = 3; x < c.w - 3; ++x) {
        const uint8_t naive = smooth_pixel(img, x, y);
        ASSERT_EQ(s.at(x, y), naive) << c.w << "x" << c.h << " seed " << c.seed << " at " << x
                                     << "," << y;
        // And both equal the formula of the header, computed here.
        ASSERT_EQ(naive, (weighted_sum(img, x, y) + 32768) >> 16) << x << "," << y;
      }
  }
}

TEST(Smooth, ExactHalfRoundsUp) {
  // Flat k = 100, the centre column +3 and column x - 2 -1. Every row of the
  // window then has the column sum 256 k + 3 * 54 - 34 = 256 k + 128 (weights
  // 54 at the centre, 34 at offset -2), and the seven rows weigh 256 in all:
  //   sum = 256 (256 k + 128) = 100 * 65536 + 32768, i.e. exactly 100.5.
  // Round half up gives 101 (half-to-even would give 100, truncation 100).
  for (int k : {100, 101}) {
    GreyImage img(20, 20, static_cast<uint8_t>(k));
    const int cx = 10, cy = 10;
    for (int y = 0; y < 20; ++y) {
      img.at(cx, y) = static_cast<uint8_t>(k + 3);
      img.at(cx - 2, y) = static_cast<uint8_t>(k - 1);
    }
    ASSERT_EQ(weighted_sum(img, cx, cy), int64_t{k} * 65536 + 32768);
    EXPECT_EQ(smooth_pixel(img, cx, cy), k + 1) << "k " << k;
    EXPECT_EQ(smooth_image(img).at(cx, cy), k + 1) << "k " << k;
  }
}

TEST(Smooth, JustBelowHalfRoundsDown) {
  // Flat k = 100 with +10 at the centre (weight 54 * 54 = 2916), +1 at
  // (-1, -1) (49 * 49 = 2401), +1 at (-3, -1) (18 * 49 = 882) and +1 at
  // (-3, -3) (18 * 18 = 324): 29160 + 2401 + 882 + 324 = 32767, one below half.
  // With ExactHalfRoundsUp this pins the rounding constant to exactly 2^15.
  GreyImage img(20, 20, 100);
  const int cx = 10, cy = 10;
  img.at(cx, cy) = 110;
  img.at(cx - 1, cy - 1) = 101;
  img.at(cx - 3, cy - 1) = 101;
  img.at(cx - 3, cy - 3) = 101;
  ASSERT_EQ(weighted_sum(img, cx, cy), 100 * 65536 + 32767);
  EXPECT_EQ(smooth_pixel(img, cx, cy), 100);
  EXPECT_EQ(smooth_image(img).at(cx, cy), 100);
  // One more at (3, 3) (+324) crosses half: 100 * 65536 + 33091 -> 101.
  img.at(cx + 3, cy + 3) = 101;
  EXPECT_EQ(smooth_pixel(img, cx, cy), 101);
  EXPECT_EQ(smooth_image(img).at(cx, cy), 101);
}

TEST(Smooth, BorderOfThreeIsZero) {
  // Noise in 1..255 smooths to at least 1 inside, so a 0 can only be border.
  for (const auto& [w, h] : {std::pair{64, 64}, std::pair{71, 66}, std::pair{7, 7},
                             std::pair{10, 13}}) {
    const GreyImage img = noise_image(w, h, 17 + w, 1, 255);
    const GreyImage s = smooth_image(img);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (interior(img, x, y)) {
          ASSERT_GE(s.at(x, y), 1) << w << "x" << h << " at " << x << "," << y;
        } else {
          ASSERT_EQ(s.at(x, y), 0) << w << "x" << h << " at " << x << "," << y;
        }
      }
  }
  // A flat 255 image: the ring of width 3 is 0, the rest 255.
  const GreyImage s = smooth_image(GreyImage(12, 9, 255));
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 12; ++x)
      ASSERT_EQ(s.at(x, y), (x >= 3 && x < 9 && y >= 3 && y < 6) ? 255 : 0) << x << "," << y;
}

TEST(Smooth, TooSmallForAnyInteriorIsAllZero) {
  const GreyImage img = noise_image(6, 20, 5, 1, 255);
  const GreyImage s = smooth_image(img);
  ASSERT_EQ(s.width, 6);
  ASSERT_EQ(s.height, 20);
  for (uint8_t p : s.pixels) ASSERT_EQ(p, 0);
}

TEST(Smooth, CommutesWithQuarterTurn) {
  // The kernel w_i w_j is symmetric under (i, j) -> (-j, i), and the zero
  // border maps onto the zero border, so smoothing the turned image equals
  // turning the smoothed image, pixel for pixel.
  for (uint64_t seed : {11u, 12u}) {
    const GreyImage img = noise_image(70, 53, seed);
    EXPECT_EQ(smooth_image(rotate_quarter(img)).pixels, rotate_quarter(smooth_image(img)).pixels)
        << "seed " << seed;
  }
}

}  // namespace
}  // namespace eslam
