// FAST Detection (feature/fast.h): FAST-9 on the radius-3 Bresenham circle,
// strict comparisons, as cv::FAST(TYPE_9_16) without non-maximum suppression.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/fast.h"
#include "feature/naive_orb.h"
#include "feature/pyramid.h"
#include "io/image_io.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace {

using eslam::GreyImage;

// The circle as OpenCV's FAST lists it, written out in naive_orb.h
// independently of eslam::kFastCircle so the two can be compared, and the
// naive FAST-9 rule (some 9 contiguous circle pixels all brighter than p + t,
// or all darker than p - t).
using eslam::naive::kCircle;
bool ref_corner(const GreyImage& img, int x, int y, int t) {
  return eslam::naive::fast9_corner(img, x, y, t);
}

std::vector<std::pair<int, int>> ref_detect(const GreyImage& img, int t, int margin) {
  std::vector<std::pair<int, int>> out;
  for (int y = margin; y < img.height - margin; ++y)
    for (int x = margin; x < img.width - margin; ++x)
      if (ref_corner(img, x, y, t)) out.emplace_back(x, y);
  return out;
}

std::vector<std::pair<int, int>> as_pairs(const std::vector<eslam::Pixel>& px) {
  std::vector<std::pair<int, int>> out;
  for (const eslam::Pixel& p : px) out.emplace_back(p.x, p.y);
  return out;
}

bool contains(const std::vector<eslam::Pixel>& px, int x, int y) {
  return std::any_of(px.begin(), px.end(), [&](const eslam::Pixel& p) { return p.x == x && p.y == y; });
}

// A 15x15 image of value `bg` with centre (7, 7) = p and the circle pixels
// start .. start + len - 1 (mod 16) set to `arc`; the other circle pixels `rest`.
constexpr int kC = 7;
GreyImage arc_image(int bg, int p, int rest, int arc, int start, int len) {
  GreyImage img(15, 15, static_cast<uint8_t>(bg));
  img.at(kC, kC) = static_cast<uint8_t>(p);
  for (int i = 0; i < 16; ++i) {
    const bool on = ((i - start + 16) % 16) < len;
    img.at(kC + kCircle[i][0], kC + kCircle[i][1]) = static_cast<uint8_t>(on ? arc : rest);
  }
  return img;
}

TEST(Fast, CircleIsOpenCvBresenhamCircle) {
  std::set<std::pair<int, int>> seen;
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(eslam::kFastCircle[i][0], kCircle[i][0]) << i;
    EXPECT_EQ(eslam::kFastCircle[i][1], kCircle[i][1]) << i;
    const int dx = eslam::kFastCircle[i][0], dy = eslam::kFastCircle[i][1];
    const int r2 = dx * dx + dy * dy;  // 9 on the axes, 10 at (3, 1), 8 at (2, 2)
    EXPECT_TRUE(r2 == 8 || r2 == 9 || r2 == 10) << i;
    seen.insert({dx, dy});
    // Consecutive circle pixels (15 -> 0 included) are 8-neighbours.
    const int nx = eslam::kFastCircle[(i + 1) % 16][0], ny = eslam::kFastCircle[(i + 1) % 16][1];
    EXPECT_LE(std::max(std::abs(nx - dx), std::abs(ny - dy)), 1) << i;
  }
  EXPECT_EQ(seen.size(), 16u);
}

TEST(Fast, FlatImageHasNoCorners) {
  for (int v : {0, 128, 255}) {
    const GreyImage img(64, 64, static_cast<uint8_t>(v));
    for (int t : {0, 1, 7, 20, 255}) {
      // No circle pixel differs from p at all, so neither c > p + t nor c < p - t.
      EXPECT_TRUE(eslam::detect_fast9(img, t, 3).empty()) << "value " << v << ", t " << t;
      EXPECT_FALSE(eslam::is_fast9_corner(img, 32, 32, t));
    }
  }
}

TEST(Fast, SingleBrightPixel) {
  // A 255 pixel at (16, 16) on 0. At t = 20:
  //  - (16, 16) itself: all 16 circle pixels are 0 < 255 - 20, a dark arc of 16: corner.
  //  - a pixel with (16, 16) on its circle: p = 0, one circle pixel 255 > 0 + 20 and 15
  //    equal to p: longest bright run 1, no dark pixel: not a corner.
  //  - every other pixel sees a flat circle: not a corner.
  GreyImage img(32, 32, 0);
  img.at(16, 16) = 255;
  for (int t : {0, 20, 254}) {  // 0 < 255 - t for t <= 254
    const std::vector<eslam::Pixel> c = eslam::detect_fast9(img, t, 3);
    ASSERT_EQ(c.size(), 1u) << "t " << t;
    EXPECT_EQ(c[0].x, 16);
    EXPECT_EQ(c[0].y, 16);
  }
  // t = 255: 0 < 255 - 255 = 0 is false (strict), so no corner at all.
  EXPECT_TRUE(eslam::detect_fast9(img, 255, 3).empty());

  // Same with a 100 pixel: the dark arc needs 0 < 100 - t, i.e. t <= 99.
  img.at(16, 16) = 100;
  EXPECT_EQ(eslam::detect_fast9(img, 99, 3).size(), 1u);
  EXPECT_TRUE(eslam::detect_fast9(img, 100, 3).empty());
}

TEST(Fast, SingleDarkPixel) {
  // The mirror case: a 0 pixel on 255 has a bright arc of 16 (255 > 0 + t for t <= 254).
  GreyImage img(32, 32, 255);
  img.at(10, 20) = 0;
  const std::vector<eslam::Pixel> c = eslam::detect_fast9(img, 20, 3);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].x, 10);
  EXPECT_EQ(c[0].y, 20);
  EXPECT_EQ(eslam::detect_fast9(img, 254, 3).size(), 1u);
  EXPECT_TRUE(eslam::detect_fast9(img, 255, 3).empty());
}

TEST(Fast, BrightArcOfNineIsCornerEightIsNot) {
  const int t = 20, p = 100;
  for (int start = 0; start < 16; ++start) {  // starts 8..15 wrap around 15 -> 0
    SCOPED_TRACE(::testing::Message() << "start " << start);
    // Arc pixels p + t + 1 = 121 > 120; the rest equal p.
    const GreyImage nine = arc_image(p, p, p, p + t + 1, start, 9);
    EXPECT_TRUE(eslam::is_fast9_corner(nine, kC, kC, t));
    EXPECT_TRUE(contains(eslam::detect_fast9(nine, t, 3), kC, kC));
    const GreyImage eight = arc_image(p, p, p, p + t + 1, start, 8);
    EXPECT_FALSE(eslam::is_fast9_corner(eight, kC, kC, t));
    EXPECT_FALSE(contains(eslam::detect_fast9(eight, t, 3), kC, kC));
    // The rest of the circle darker than p - t does not make up for the 9th pixel:
    // a bright run of 8 and a dark run of 8, neither is 9.
    const GreyImage eight_eight = arc_image(p, p, p - t - 1, p + t + 1, start, 8);
    EXPECT_FALSE(eslam::is_fast9_corner(eight_eight, kC, kC, t));
    // ... but 9 bright with 7 dark is a corner.
    EXPECT_TRUE(eslam::is_fast9_corner(arc_image(p, p, p - t - 1, p + t + 1, start, 9), kC, kC, t));
    // Longer arcs are corners too.
    for (int len = 10; len <= 16; ++len)
      EXPECT_TRUE(eslam::is_fast9_corner(arc_image(p, p, p, p + t + 1, start, len), kC, kC, t))
          << "len " << len;
  }
}

TEST(Fast, DarkArcOfNineIsCornerEightIsNot) {
  const int t = 20, p = 100;
  for (int start = 0; start < 16; ++start) {
    SCOPED_TRACE(::testing::Message() << "start " << start);
    // Arc pixels p - t - 1 = 79 < 80.
    const GreyImage nine = arc_image(p, p, p, p - t - 1, start, 9);
    EXPECT_TRUE(eslam::is_fast9_corner(nine, kC, kC, t));
    EXPECT_TRUE(contains(eslam::detect_fast9(nine, t, 3), kC, kC));
    const GreyImage eight = arc_image(p, p, p, p - t - 1, start, 8);
    EXPECT_FALSE(eslam::is_fast9_corner(eight, kC, kC, t));
    EXPECT_FALSE(contains(eslam::detect_fast9(eight, t, 3), kC, kC));
  }
}

TEST(Fast, ArcWrappingAroundIndexZero) {
  const int t = 20, p = 100;
  // Circle indices 12, 13, 14, 15, 0, 1, 2, 3, 4: nine contiguous across 15 -> 0.
  EXPECT_TRUE(eslam::is_fast9_corner(arc_image(p, p, p, p + t + 1, 12, 9), kC, kC, t));
  EXPECT_TRUE(eslam::is_fast9_corner(arc_image(p, p, p, p - t - 1, 12, 9), kC, kC, t));
  // 12 .. 15, 0 .. 3: eight, not a corner.
  EXPECT_FALSE(eslam::is_fast9_corner(arc_image(p, p, p, p + t + 1, 12, 8), kC, kC, t));
  // Move the arc's pixel 15 to 5: bright 12..14 and 0..5, runs of 3 and 6 (15 breaks
  // them): no corner, although nine pixels are bright.
  GreyImage split = arc_image(p, p, p, p + t + 1, 12, 9);
  split.at(kC + kCircle[15][0], kC + kCircle[15][1]) = static_cast<uint8_t>(p);
  split.at(kC + kCircle[5][0], kC + kCircle[5][1]) = static_cast<uint8_t>(p + t + 1);
  EXPECT_FALSE(eslam::is_fast9_corner(split, kC, kC, t));
}

TEST(Fast, TwelveBrightPixelsWithoutNineInARowIsNoCorner) {
  // Bright at 0..7 and 9..12, 8 and 13..15 equal to p: 12 bright, longest run 8.
  const int t = 20, p = 100;
  GreyImage img = arc_image(p, p, p, p + t + 1, 0, 8);
  for (int i = 9; i <= 12; ++i) img.at(kC + kCircle[i][0], kC + kCircle[i][1]) = p + t + 1;
  EXPECT_FALSE(eslam::is_fast9_corner(img, kC, kC, t));
  // Filling index 8 joins the runs into 0..12: 13 in a row.
  img.at(kC + kCircle[8][0], kC + kCircle[8][1]) = p + t + 1;
  EXPECT_TRUE(eslam::is_fast9_corner(img, kC, kC, t));
}

TEST(Fast, ComparisonsAreStrict) {
  const int p = 100;
  for (int t : {0, 1, 20, 100}) {
    SCOPED_TRACE(::testing::Message() << "t " << t);
    // The whole circle at exactly p + t (resp. p - t): c > p + t is false.
    EXPECT_FALSE(eslam::is_fast9_corner(arc_image(p, p, p, p + t, 0, 16), kC, kC, t));
    EXPECT_FALSE(eslam::is_fast9_corner(arc_image(p, p, p, p - t, 0, 16), kC, kC, t));
    // One more step counts.
    EXPECT_TRUE(eslam::is_fast9_corner(arc_image(p, p, p, p + t + 1, 0, 16), kC, kC, t));
    if (p - t - 1 >= 0) {
      EXPECT_TRUE(eslam::is_fast9_corner(arc_image(p, p, p, p - t - 1, 0, 16), kC, kC, t));
    }
    // A 9-arc with a single pixel exactly at p + t in it is broken into 4 + 4.
    GreyImage broken = arc_image(p, p, p, p + t + 1, 3, 9);
    broken.at(kC + kCircle[7][0], kC + kCircle[7][1]) = static_cast<uint8_t>(p + t);
    EXPECT_FALSE(eslam::is_fast9_corner(broken, kC, kC, t));
    EXPECT_FALSE(contains(eslam::detect_fast9(broken, t, 3), kC, kC));
  }
  // The extremes of the byte range: p = 0, circle 255, t = 254 -> 255 > 254: corner;
  // t = 255 -> 255 > 255 false.
  EXPECT_TRUE(eslam::is_fast9_corner(arc_image(0, 0, 0, 255, 5, 9), kC, kC, 254));
  EXPECT_FALSE(eslam::is_fast9_corner(arc_image(0, 0, 0, 255, 5, 9), kC, kC, 255));
}

TEST(Fast, PixelsOffTheCircleDoNotMatter) {
  // Noise everywhere except the centre and the circle: the verdict is unchanged.
  const int t = 20, p = 100;
  for (int len : {8, 9}) {
    GreyImage img = eslam::test::noise_image(15, 15, 77 + len);
    const GreyImage arc = arc_image(p, p, p, p + t + 1, 6, len);
    img.at(kC, kC) = static_cast<uint8_t>(p);
    for (int i = 0; i < 16; ++i) {
      const int x = kC + kCircle[i][0], y = kC + kCircle[i][1];
      img.at(x, y) = arc.at(x, y);
    }
    EXPECT_EQ(eslam::is_fast9_corner(img, kC, kC, t), len == 9);
  }
}

TEST(Fast, MarginBoundsAreInclusiveExclusive) {
  // Single bright pixels near each edge of a 32x32 image: found when
  // margin <= x < 32 - margin, and likewise y.
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{3, 10}, {28, 10}, {10, 3}, {10, 28}}) {
    GreyImage img(32, 32, 0);
    img.at(x, y) = 255;
    SCOPED_TRACE(::testing::Message() << x << "," << y);
    EXPECT_TRUE(contains(eslam::detect_fast9(img, 20, 3), x, y));   // 3 <= 3, 28 < 29
    EXPECT_FALSE(contains(eslam::detect_fast9(img, 20, 4), x, y));  // 3 < 4, 28 >= 28
    EXPECT_TRUE(eslam::is_fast9_corner(img, x, y, 20));
  }
  GreyImage img(32, 32, 0);
  img.at(4, 27) = 255;
  EXPECT_TRUE(contains(eslam::detect_fast9(img, 20, 4), 4, 27));
  EXPECT_FALSE(contains(eslam::detect_fast9(img, 20, 5), 4, 27));
  // A margin leaving no interior gives nothing, without reading out of range.
  EXPECT_TRUE(eslam::detect_fast9(img, 20, 16).empty());
  EXPECT_TRUE(eslam::detect_fast9(img, 20, 40).empty());
}

TEST(Fast, DetectEqualsNaiveReferenceOnNoise) {
  // Noise of several contrasts; detect_fast9 is the naive per-pixel rule, in raster order.
  struct Case {
    int w, h, lo, hi;
    uint64_t seed;
  };
  const Case cases[] = {{64, 64, 0, 255, 1}, {97, 65, 0, 255, 2}, {80, 70, 90, 130, 3},
                        {70, 80, 0, 1, 4},  {64, 64, 120, 123, 5}};
  for (const Case& k : cases) {
    GreyImage img = eslam::test::noise_image(k.w, k.h, k.seed, k.lo, k.hi);
    if (k.hi == 1)
      for (auto& v : img.pixels) v = v ? 255 : 0;  // saturated binary noise
    for (int t : {0, 1, 2, 7, 20, 50, 120, 254, 255}) {
      for (int margin : {3, 4, 7}) {
        SCOPED_TRACE(::testing::Message() << "seed " << k.seed << " t " << t << " margin " << margin);
        const auto got = as_pairs(eslam::detect_fast9(img, t, margin));
        EXPECT_EQ(got, ref_detect(img, t, margin));
        if (margin == 3) {
          for (int y = 3; y < img.height - 3; ++y)
            for (int x = 3; x < img.width - 3; ++x)
              ASSERT_EQ(eslam::is_fast9_corner(img, x, y, t), ref_corner(img, x, y, t))
                  << x << "," << y;
        }
      }
    }
  }
  // The comparison is not vacuous: full-contrast noise has many corners at t = 20.
  EXPECT_GT(eslam::detect_fast9(eslam::test::noise_image(64, 64, 1), 20, 3).size(), 100u);
}

TEST(Fast, DetectOutputIsRasterOrder) {
  const GreyImage img = eslam::test::noise_image(128, 96, 9);
  const std::vector<eslam::Pixel> c = eslam::detect_fast9(img, 7, 3);
  ASSERT_GT(c.size(), 10u);
  for (size_t i = 1; i < c.size(); ++i)
    ASSERT_TRUE(c[i - 1].y < c[i].y || (c[i - 1].y == c[i].y && c[i - 1].x < c[i].x)) << i;
}

void check_two(const GreyImage& img, int low, int high, int margin, size_t* n_strong, size_t* n_weak) {
  const std::vector<eslam::FastCorner> two = eslam::detect_fast9_two(img, low, high, margin);
  const std::vector<eslam::Pixel> at_low = eslam::detect_fast9(img, low, margin);
  const std::vector<eslam::Pixel> at_high = eslam::detect_fast9(img, high, margin);
  std::set<std::pair<int, int>> high_set;
  for (const eslam::Pixel& p : at_high) high_set.insert({p.x, p.y});
  // Every corner at `low`, in the same (raster) order, and nothing else.
  ASSERT_EQ(two.size(), at_low.size());
  for (size_t i = 0; i < two.size(); ++i) {
    ASSERT_EQ(two[i].x, at_low[i].x) << i;
    ASSERT_EQ(two[i].y, at_low[i].y) << i;
    EXPECT_TRUE(ref_corner(img, two[i].x, two[i].y, low));
    // strong exactly when also a corner at `high`.
    const bool corner_high = ref_corner(img, two[i].x, two[i].y, high);
    EXPECT_EQ(two[i].strong, corner_high) << two[i].x << "," << two[i].y;
    EXPECT_EQ(two[i].strong, high_set.count({two[i].x, two[i].y}) == 1);
    ++*(two[i].strong ? n_strong : n_weak);
  }
  // Every corner at `high` is a corner at `low` (so appears, marked strong).
  size_t strong = 0;
  for (const eslam::FastCorner& c : two) strong += c.strong;
  EXPECT_EQ(strong, at_high.size());
}

TEST(Fast, TwoThresholdsOnNoise) {
  size_t n_strong = 0, n_weak = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const GreyImage img = eslam::test::noise_image(96, 80, seed, 40, 200);
    for (const auto& [low, high] : std::vector<std::pair<int, int>>{{7, 20}, {0, 255}, {1, 2}, {20, 60}})
      for (int margin : {3, 5}) {
        SCOPED_TRACE(::testing::Message() << "seed " << seed << " " << low << "/" << high);
        check_two(img, low, high, margin, &n_strong, &n_weak);
      }
  }
  // Both kinds occur, so the strong flag was really tested.
  EXPECT_GT(n_strong, 100u);
  EXPECT_GT(n_weak, 100u);
}

TEST(Fast, TwoThresholdsEqualMakesAllStrong) {
  const GreyImage img = eslam::test::noise_image(96, 80, 21);
  for (int t : {0, 7, 20, 100}) {
    const std::vector<eslam::FastCorner> two = eslam::detect_fast9_two(img, t, t, 3);
    const std::vector<eslam::Pixel> one = eslam::detect_fast9(img, t, 3);
    ASSERT_EQ(two.size(), one.size());
    for (size_t i = 0; i < two.size(); ++i) {
      EXPECT_EQ(two[i].x, one[i].x);
      EXPECT_EQ(two[i].y, one[i].y);
      EXPECT_TRUE(two[i].strong);
    }
    if (t <= 20) {
      EXPECT_FALSE(two.empty());
    }
  }
}

TEST(Fast, TwoThresholdsHandWorked) {
  // A centre of 100 on a background of 100, low = 7 and high = 20, and an arc
  // of 9 at `arc` from circle position `start`.
  struct Case {
    int arc, start;
    bool corner, strong;
  };
  const Case cases[] = {
      // Bright arc of 9 at p + 15: a corner at low = 7 (115 > 107), not at high = 20
      // (115 > 120 false): weak. At p + 21 it is strong (121 > 120).
      {115, 2, true, false},
      {121, 2, true, true},
      // At exactly 100 + 20 it is weak (120 > 120 is false), one more makes it strong.
      {120, 2, true, false},
      // Dark arcs likewise: 100 - 20 = 80 is weak, 79 strong.
      {80, 11, true, false},
      {79, 11, true, true},
      // At 100 + 7 exactly it is not a corner even at low.
      {107, 2, false, false},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE("arc " + std::to_string(k.arc) + " from " + std::to_string(k.start));
    const std::vector<eslam::FastCorner> c =
        eslam::detect_fast9_two(arc_image(100, 100, 100, k.arc, k.start, 9), 7, 20, 3);
    const auto at_centre = std::find_if(
        c.begin(), c.end(), [](const eslam::FastCorner& f) { return f.x == kC && f.y == kC; });
    if (!k.corner) {
      EXPECT_EQ(at_centre, c.end());
      continue;
    }
    ASSERT_NE(at_centre, c.end());
    EXPECT_EQ(at_centre->strong, k.strong);
  }
}

TEST(Fast, InvalidArgumentsThrow) {
  const GreyImage img = eslam::test::noise_image(64, 64, 1);
  EXPECT_THROW(eslam::detect_fast9_two(img, -1, 20, 3), std::runtime_error);
  EXPECT_THROW(eslam::detect_fast9_two(img, 7, 256, 3), std::runtime_error);
  EXPECT_THROW(eslam::detect_fast9_two(img, 21, 20, 3), std::runtime_error);
  EXPECT_THROW(eslam::detect_fast9_two(img, 7, 20, 2), std::runtime_error);
  EXPECT_THROW(eslam::detect_fast9_two(img, 7, 20, 0), std::runtime_error);
  EXPECT_THROW(eslam::detect_fast9_two(img, 7, 20, -3), std::runtime_error);
  EXPECT_THROW(eslam::detect_fast9(img, -1, 3), std::runtime_error);
  EXPECT_THROW(eslam::detect_fast9(img, 256, 3), std::runtime_error);
  EXPECT_THROW(eslam::detect_fast9(img, 20, 2), std::runtime_error);
  // The limits themselves are valid.
  EXPECT_NO_THROW(eslam::detect_fast9_two(img, 0, 255, 3));
  EXPECT_NO_THROW(eslam::detect_fast9_two(img, 20, 20, 3));
  EXPECT_NO_THROW(eslam::detect_fast9(img, 0, 3));
  EXPECT_NO_THROW(eslam::detect_fast9(img, 255, 3));
}

// cv::FAST without NMS, as sorted (x, y) pairs in raster order; checks the
// keypoints lie on integer pixels, 3 <= x < w - 3, 3 <= y < h - 3, once each.
std::vector<std::pair<int, int>> opencv_fast(const GreyImage& img, int t) {
  const cv::Mat m(img.height, img.width, CV_8UC1, const_cast<uint8_t*>(img.pixels.data()));
  std::vector<cv::KeyPoint> kps;
  cv::FAST(m, kps, t, /*nonmaxSuppression=*/false, cv::FastFeatureDetector::TYPE_9_16);
  std::vector<std::pair<int, int>> out;
  out.reserve(kps.size());
  for (const cv::KeyPoint& k : kps) {
    const int x = static_cast<int>(k.pt.x), y = static_cast<int>(k.pt.y);
    EXPECT_EQ(static_cast<float>(x), k.pt.x);
    EXPECT_EQ(static_cast<float>(y), k.pt.y);
    EXPECT_TRUE(x >= 3 && x < img.width - 3 && y >= 3 && y < img.height - 3) << x << "," << y;
    out.emplace_back(x, y);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second < b.second : a.first < b.first;
  });
  EXPECT_EQ(std::adjacent_find(out.begin(), out.end()), out.end()) << "duplicate keypoints";
  return out;
}

TEST(Fast, AgreesWithOpenCvOnNoise) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const GreyImage img = eslam::test::noise_image(97, 65, seed, 30, 220);
    for (int t : {0, 1, 7, 20, 50, 255})
      EXPECT_EQ(as_pairs(eslam::detect_fast9(img, t, 3)), opencv_fast(img, t)) << seed << " " << t;
  }
}

TEST(Fast, AgreesWithOpenCvOnEveryFrameOfFreiburg1Rpy) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_rpy");
  EXPECT_EQ(frames.size(), 250u);
  const int thresholds[] = {eslam::tables::kFastThresholdDefault, eslam::tables::kFastThresholdLowDefault};
  ASSERT_EQ(thresholds[0], 20);
  ASSERT_EQ(thresholds[1], 7);
  size_t total[2] = {0, 0};
  int mismatches = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const GreyImage img = eslam::load_grey_image(frames[f]);
    const std::vector<GreyImage> pyr = eslam::build_pyramid(img, eslam::tables::kPyramidLevels);
    for (int l = 0; l < static_cast<int>(pyr.size()); ++l)
      for (int ti = 0; ti < 2; ++ti) {
        const int t = thresholds[ti];
        const auto ours = as_pairs(eslam::detect_fast9(pyr[l], t, 3));
        const auto cv = opencv_fast(pyr[l], t);
        total[ti] += ours.size();
        if (ours != cv) {
          ++mismatches;
          std::vector<std::pair<int, int>> only_ours, only_cv;
          std::set_difference(ours.begin(), ours.end(), cv.begin(), cv.end(), std::back_inserter(only_ours),
                              [](const auto& a, const auto& b) {
                                return a.second != b.second ? a.second < b.second : a.first < b.first;
                              });
          std::set_difference(cv.begin(), cv.end(), ours.begin(), ours.end(), std::back_inserter(only_cv),
                              [](const auto& a, const auto& b) {
                                return a.second != b.second ? a.second < b.second : a.first < b.first;
                              });
          ::testing::Message msg;
          msg << frames[f] << " level " << l << " t " << t << ": " << ours.size() << " ours, "
              << cv.size() << " cv::FAST; only ours:";
          for (size_t i = 0; i < only_ours.size() && i < 5; ++i)
            msg << " (" << only_ours[i].first << "," << only_ours[i].second << ")";
          msg << "; only cv:";
          for (size_t i = 0; i < only_cv.size() && i < 5; ++i)
            msg << " (" << only_cv[i].first << "," << only_cv[i].second << ")";
          ADD_FAILURE() << msg;
          if (mismatches >= 10) FAIL() << "stopping after 10 mismatching images";
        }
      }
  }
  // Real frames give plenty of corners, so agreement is not agreement on nothing.
  EXPECT_GT(total[0], 100000u);
  EXPECT_GT(total[1], total[0]);
}

}  // namespace
