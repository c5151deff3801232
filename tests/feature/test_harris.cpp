// Harris score (feature/harris.h) against a naive reference written from the
// header's formula, plus hand-worked values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/harris.h"
#include "feature/naive_orb.h"
#include "feature/nms.h"
#include "support/images.h"

namespace {

using eslam::GreyImage;

// The naive reference (naive_orb.h): the Sobel sums over the 7x7 window,
// a = floor(sxx / 2048) etc., score = a b - c^2 - floor(41 (a + b)^2 / 1024),
// with every intermediate.
using eslam::naive::Harris;
Harris ref_harris(const GreyImage& img, int x, int y) { return eslam::naive::harris(img, x, y); }

// The bounds harris.h promises for every intermediate.
void expect_bounds(const Harris& h) {
  EXPECT_GE(h.a, 0);
  EXPECT_GE(h.b, 0);
  EXPECT_LT(h.a, int64_t{1} << 15);
  EXPECT_LT(h.b, int64_t{1} << 15);
  EXPECT_LT(std::abs(h.c), int64_t{1} << 15);
  EXPECT_LT(h.k_term, int64_t{1} << 37);
  EXPECT_GE(h.score, std::numeric_limits<int32_t>::min());
  EXPECT_LE(h.score, std::numeric_limits<int32_t>::max());
}

// All points with the 4-pixel margin the score needs; returns the number compared.
int compare_all_points(const GreyImage& img, Harris* most_negative = nullptr) {
  int n = 0;
  for (int y = 4; y < img.height - 4; ++y)
    for (int x = 4; x < img.width - 4; ++x) {
      const Harris h = ref_harris(img, x, y);
      expect_bounds(h);
      const int32_t got = eslam::harris_score(img, x, y);
      if (got != h.score) {
        ADD_FAILURE() << "harris_score(" << x << ", " << y << ") = " << got << ", reference " << h.score
                      << " (a " << h.a << " b " << h.b << " c " << h.c << ")";
        return n;
      }
      if (most_negative && h.score < most_negative->score) *most_negative = h;
      ++n;
    }
  return n;
}

TEST(Harris, ConstantsAreTheHeaders) {
  EXPECT_EQ(eslam::tables::kHarrisShift, 11);
  EXPECT_EQ(eslam::tables::kHarrisKQ10, 41);
}

TEST(Harris, FlatImageScoresZero) {
  for (int v : {0, 77, 255}) {
    const GreyImage img(16, 16, static_cast<uint8_t>(v));
    for (int y = 4; y < 12; ++y)
      for (int x = 4; x < 12; ++x) EXPECT_EQ(eslam::harris_score(img, x, y), 0) << v;
  }
}

TEST(Harris, VerticalStepEdge) {
  // Columns x < 16 are 0, x >= 16 are 255. Iy = 0 everywhere. Ix at column u is
  // (1 + 2 + 1) (I(u + 1) - I(u - 1)) = 4 * 255 = 1020 for u = 15, 16, else 0.
  GreyImage img(32, 32, 0);
  for (int y = 0; y < 32; ++y)
    for (int x = 16; x < 32; ++x) img.at(x, y) = 255;
  // At p = (16, 16) the window columns 13..19 hold both edge columns: 14 pixels
  // with Ix^2 = 1040400, sum 14565600; a = 14565600 >> 11 = 7112 (7112.1), b = c = 0.
  // a b - c^2 = 0, score = -((41 * 7112^2) >> 10) = -(2073802304 >> 10) = -2025197.
  const Harris h = ref_harris(img, 16, 16);
  EXPECT_EQ(h.sxx, 14565600);
  EXPECT_EQ(h.a, 7112);
  EXPECT_EQ(h.b, 0);
  EXPECT_EQ(h.c, 0);
  EXPECT_EQ(eslam::harris_score(img, 16, 16), -2025197);
  EXPECT_EQ(eslam::harris_score(img, 15, 16), -2025197);  // window 12..18, same two columns
  // At p = (19, 16) only column 16 is in the window 16..22: 7 * 1040400 = 7282800,
  // a = 3556 (3556.05), score = -((41 * 3556^2) >> 10) = -(518450576 >> 10) = -506299.
  EXPECT_EQ(eslam::harris_score(img, 19, 16), -506299);
  EXPECT_EQ(eslam::harris_score(img, 20, 16), 0);  // window 17..23: no edge

  // The horizontal edge (the transpose) swaps a and b: the same scores.
  GreyImage hor(32, 32, 0);
  for (int y = 16; y < 32; ++y)
    for (int x = 0; x < 32; ++x) hor.at(x, y) = 255;
  EXPECT_EQ(eslam::harris_score(hor, 16, 16), -2025197);
  EXPECT_EQ(eslam::harris_score(hor, 16, 19), -506299);
}

// 32x32 image: 255 on the quadrant x >= 16 (or x <= 16 when mirrored), y >= 16.
GreyImage quadrant(bool mirrored) {
  GreyImage img(32, 32, 0);
  for (int y = 16; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      if (mirrored ? x <= 16 : x >= 16) img.at(x, y) = 255;
  return img;
}

TEST(Harris, SymmetricCorner) {
  // Bright quadrant x >= 16, y >= 16, p = (16, 16). With W(d) = sum of the Sobel
  // weights 1, 2, 1 over rows v + j >= 16 (d = v - 16): W = 0, 0, 1, 3, 4, 4, 4 for
  // d = -3..3. Ix = 255 W(v - 16) in columns 15 and 16, 0 elsewhere:
  //   sum Ix^2 = 2 * 255^2 * (1 + 9 + 16 + 16 + 16) = 2 * 65025 * 58 = 7542900,
  //   a = 7542900 >> 11 = 3683 (3683.06); b = a by the diagonal symmetry.
  // Ix Iy != 0 only on (15..16) x (15..16), Iy = 255 W(u - 16):
  //   255^2 (1*1 + 1*3 + 3*1 + 3*3) = 65025 * 16 = 1040400, c = 1040400 >> 11 = 508.
  // score = 3683^2 - 508^2 - ((41 * 7366^2) >> 10)
  //       = 13564489 - 258064 - (2224576196 >> 10 = 2172437) = 11133988.
  const GreyImage img = quadrant(false);
  const Harris h = ref_harris(img, 16, 16);
  EXPECT_EQ(h.sxx, 7542900);
  EXPECT_EQ(h.syy, 7542900);
  EXPECT_EQ(h.sxy, 1040400);
  EXPECT_EQ(h.a, 3683);
  EXPECT_EQ(h.b, 3683);
  EXPECT_EQ(h.c, 508);
  EXPECT_EQ(eslam::harris_score(img, 16, 16), 11133988);
  EXPECT_GT(eslam::harris_score(img, 16, 16), 0);  // a corner scores positive
}

TEST(Harris, NegativeSumIsFloorShifted) {
  // The quadrant mirrored about column 16 (bright x <= 16, y >= 16): Ix changes sign,
  // so sum Ix Iy = -1040400 = -508.008 * 2048, not a multiple of 2048. The
  // arithmetic shift floors: c = -509 (truncation would give -508).
  // score = 3683^2 - 509^2 - 2172437 = 13564489 - 259081 - 2172437 = 11132971
  // (11133988 with truncation).
  const GreyImage img = quadrant(true);
  const Harris h = ref_harris(img, 16, 16);
  ASSERT_EQ(h.sxy, -1040400);
  ASSERT_NE(h.sxy % 2048, 0);
  EXPECT_EQ(h.a, 3683);
  EXPECT_EQ(h.b, 3683);
  EXPECT_EQ(h.c, -509);
  EXPECT_EQ(eslam::harris_score(img, 16, 16), 11132971);
}

TEST(Harris, StripesReachTheLargestA) {
  // Columns 0, 0, 255, 255 repeating: I(u + 1) - I(u - 1) = +-255 at every u, so
  // |Ix| = 1020 = 4 * 255, the largest possible, at all 49 window pixels:
  // sum = 49 * 1040400 = 50979600, a = 50979600 >> 11 = 24892 (24892.38) < 2^15.
  // b = c = 0, score = -((41 * 24892^2) >> 10) = -(25404078224 >> 10) = -24808670.
  GreyImage img(32, 32, 0);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) img.at(x, y) = (x % 4) >= 2 ? 255 : 0;
  for (int x = 4; x < 28; ++x) {
    const Harris h = ref_harris(img, x, 16);
    EXPECT_EQ(h.a, 24892);
    EXPECT_EQ(h.b, 0);
    EXPECT_EQ(h.c, 0);
    EXPECT_EQ(eslam::harris_score(img, x, 16), -24808670) << x;
  }
}

TEST(Harris, DiagonalStripesHaveEqualABC) {
  // I = f(x + y) with f = 0, 0, 255, 255 repeating. Then Ix = Iy everywhere, so
  // a = b = c and a b - c^2 = 0. With g(s) = f(s + 1) - f(s - 1) = -255, 255, 255, -255
  // (s mod 4 = 0..3), Ix = g(s - 1) + 2 g(s) + g(s + 1) = -510, 510, 510, -510: |Ix| = 510.
  // sum = 49 * 510^2 = 12744900, a = b = c = 12744900 >> 11 = 6223 (6223.1),
  // score = -((41 * 12446^2) >> 10) = -(6351019556 >> 10) = -6202167.
  GreyImage img(32, 32, 0);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) img.at(x, y) = ((x + y) % 4) >= 2 ? 255 : 0;
  for (int x = 4; x < 28; ++x) {
    const Harris h = ref_harris(img, x, 13);
    EXPECT_EQ(h.sxy, 12744900);
    EXPECT_EQ(h.a, 6223);
    EXPECT_EQ(h.b, 6223);
    EXPECT_EQ(h.c, 6223);
    EXPECT_EQ(eslam::harris_score(img, x, 13), -6202167) << x;
  }
}

TEST(Harris, MatchesReferenceOnNoise) {
  int n = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    n += compare_all_points(eslam::test::noise_image(64, 64, seed));
    n += compare_all_points(eslam::test::noise_image(48, 40, 100 + seed, 100, 140));  // low contrast
    n += compare_all_points(eslam::test::noise_image(40, 48, 200 + seed, 0, 3));      // tiny values
  }
  EXPECT_EQ(n, 6 * (56 * 56 + 40 * 32 + 32 * 40));
}

TEST(Harris, MatchesReferenceOnNoiseWithNegativeCrossSums) {
  // Noise points where sum Ix Iy is negative and not a multiple of 2048 are many;
  // check they were exercised (so floor vs truncation is tested on noise too).
  const GreyImage img = eslam::test::noise_image(64, 64, 42);
  int negative_inexact = 0;
  for (int y = 4; y < 60; ++y)
    for (int x = 4; x < 60; ++x) {
      const Harris h = ref_harris(img, x, y);
      if (h.sxy < 0 && h.sxy % 2048 != 0) ++negative_inexact;
      ASSERT_EQ(eslam::harris_score(img, x, y), h.score) << x << "," << y;
    }
  EXPECT_GT(negative_inexact, 100);
}

TEST(Harris, SaturatedPatternsStayInRange) {
  // 0/255 checkerboards of several block sizes and phases, stripes and binary
  // noise: the largest gradients an 8-bit image can have.
  std::vector<GreyImage> images;
  for (int bw = 1; bw <= 4; ++bw)
    for (int bh = 1; bh <= 4; ++bh)
      for (int phase = 0; phase < 2; ++phase) {
        GreyImage img(40, 40);
        for (int y = 0; y < 40; ++y)
          for (int x = 0; x < 40; ++x) img.at(x, y) = ((x / bw + y / bh + phase) & 1) ? 255 : 0;
        images.push_back(img);
      }
  for (int period = 2; period <= 6; ++period) {
    GreyImage v(40, 40), d(40, 40);
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        v.at(x, y) = (x % period) * 2 >= period ? 255 : 0;
        d.at(x, y) = ((x + y) % period) * 2 >= period ? 255 : 0;
      }
    images.push_back(v);
    images.push_back(d);
  }
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    GreyImage img = eslam::test::noise_image(48, 48, seed, 0, 1);
    for (auto& p : img.pixels) p = p ? 255 : 0;
    images.push_back(img);
  }
  Harris most_negative;
  int64_t max_a = 0, max_abs_c = 0, max_k = 0;
  for (size_t i = 0; i < images.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "pattern " << i);
    compare_all_points(images[i], &most_negative);
    for (int y = 4; y < images[i].height - 4; ++y)
      for (int x = 4; x < images[i].width - 4; ++x) {
        const Harris h = ref_harris(images[i], x, y);
        max_a = std::max({max_a, h.a, h.b});
        max_abs_c = std::max(max_abs_c, std::abs(h.c));
        max_k = std::max(max_k, h.k_term);
      }
  }
  // The stripes of period 4 reach the bound a = 24892 (see StripesReachTheLargestA);
  // the patterns really push |c| (beyond 2^13) and the score far from 0.
  EXPECT_EQ(max_a, 24892);
  EXPECT_GT(max_abs_c, 8192);
  EXPECT_LT(max_k, int64_t{1} << 37);
  EXPECT_LT(most_negative.score, -10000000);
}

TEST(Harris, InvertingOrTransposingKeepsTheScore) {
  // 255 - I negates Ix and Iy: Ix^2, Iy^2, Ix Iy and so the score are unchanged.
  // The transpose swaps Ix and Iy: a and b swap, Ix Iy is unchanged.
  const GreyImage img = eslam::test::noise_image(40, 40, 7);
  GreyImage inv(40, 40), tr(40, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      inv.at(x, y) = static_cast<uint8_t>(255 - img.at(x, y));
      tr.at(y, x) = img.at(x, y);
    }
  for (int y = 4; y < 36; ++y)
    for (int x = 4; x < 36; ++x) {
      const int32_t s = eslam::harris_score(img, x, y);
      ASSERT_EQ(eslam::harris_score(inv, x, y), s) << x << "," << y;
      ASSERT_EQ(eslam::harris_score(tr, y, x), s) << x << "," << y;
    }
}

}  // namespace

// harris_scores (the streaming form the extractor uses) equals harris_score
// point by point, for dense, sparse and single-row corner sets.
TEST(HarrisScores, StreamingEqualsPointwise) {
  for (uint64_t seed : {11u, 12u}) {
    const eslam::GreyImage img = eslam::test::noise_image(53, 41, seed, seed == 11 ? 0 : 100, 255);
    for (int step : {1, 3, 17}) {
      std::vector<eslam::Corner> corners;
      for (int y = 4; y < img.height - 4; ++y)
        for (int x = 4; x < img.width - 4; ++x)
          if ((x * 7 + y * 3) % step == 0) corners.push_back({x, y, 0, true});
      eslam::harris_scores(img, corners);
      for (const auto& c : corners)
        ASSERT_EQ(c.score, eslam::harris_score(img, c.x, c.y)) << "(" << c.x << ", " << c.y << ")";
    }
    std::vector<eslam::Corner> one{{20, 30, 0, false}};
    eslam::harris_scores(img, one);
    EXPECT_EQ(one[0].score, eslam::harris_score(img, 20, 30));
    std::vector<eslam::Corner> none;
    eslam::harris_scores(img, none);
    EXPECT_TRUE(none.empty());
  }
}
