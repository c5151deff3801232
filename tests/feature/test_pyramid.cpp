// Image Resizing (feature/pyramid.h): nearest-neighbour 1/1.2 downsampling with
// extent n' = (5 n + 3) / 6 and source index i + i / 5.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/pyramid.h"
#include "support/images.h"

namespace {

using eslam::GreyImage;

// Independent forms of the two index rules, written from the header's prose.
// n / 1.2 rounded half up = floor(5 n / 6 + 1/2): quotient plus one when the
// remainder of 5 n / 6 is at least half of 6.
int ref_extent(int n) {
  const int q = (5 * n) / 6;
  const int r = (5 * n) % 6;
  return q + (2 * r >= 6 ? 1 : 0);
}
// floor(6 i / 5).
int ref_source(int i) { return (6 * i) / 5; }

uint8_t coord_value(int x, int y) { return static_cast<uint8_t>((x * 7 + y * 13) % 256); }

GreyImage coord_image(int w, int h) { return eslam::test::image_of(w, h, coord_value); }
// Images holding each pixel's own column (row) number, for w, h <= 256.
GreyImage column_image(int w, int h) {
  return eslam::test::image_of(w, h, [](int x, int) { return x; });
}
GreyImage row_image(int w, int h) {
  return eslam::test::image_of(w, h, [](int, int y) { return y; });
}

// Every output pixel of `dst` is src(floor(6x/5), floor(6y/5)).
void expect_downscaled(const GreyImage& src, const GreyImage& dst) {
  ASSERT_EQ(dst.width, ref_extent(src.width));
  ASSERT_EQ(dst.height, ref_extent(src.height));
  ASSERT_EQ(dst.pixels.size(), static_cast<size_t>(dst.width) * dst.height);
  int bad = 0;
  for (int y = 0; y < dst.height; ++y)
    for (int x = 0; x < dst.width; ++x)
      if (dst.at(x, y) != src.at(ref_source(x), ref_source(y)) && ++bad <= 10)
        ADD_FAILURE() << "pixel (" << x << ", " << y << ") = " << int(dst.at(x, y))
                      << ", expected src(" << ref_source(x) << ", " << ref_source(y)
                      << ") = " << int(src.at(ref_source(x), ref_source(y)));
  EXPECT_EQ(bad, 0);
}

// next_level_extent(n) == extent for every {n, extent}.
void expect_extents(std::initializer_list<std::pair<int, int>> cases) {
  for (const auto& [n, extent] : cases) EXPECT_EQ(eslam::next_level_extent(n), extent) << "n = " << n;
}

TEST(Pyramid, LevelSizesOfVga) {
  // 640 / 1.2 = 533.3 -> 533, 533 / 1.2 = 444.2 -> 444, 444 / 1.2 = 370.
  expect_extents({{640, 533}, {533, 444}, {444, 370}});
  // 480 / 1.2 = 400, 400 / 1.2 = 333.3 -> 333, 333 / 1.2 = 277.5 -> 278 (half up).
  expect_extents({{480, 400}, {400, 333}, {333, 278}});
}

TEST(Pyramid, ExtentIsRoundHalfUpOfNOver1_2) {
  for (int n = 1; n <= 2 * eslam::kMaxImageWidth; ++n)
    ASSERT_EQ(eslam::next_level_extent(n), ref_extent(n)) << "n = " << n;
  // Exact halves round up: 3 / 1.2 = 2.5 -> 3, 9 / 1.2 = 7.5 -> 8, 711 / 1.2 = 592.5 -> 593.
  expect_extents({{3, 3}, {9, 8}, {711, 593}});
  // 6 / 1.2 = 5 exactly, 1 / 1.2 = 0.83 -> 1.
  expect_extents({{6, 5}, {1, 1}});
}

TEST(Pyramid, SourceIndexIsFloorSixFifths) {
  for (int i = 0; i <= 4000; ++i)
    ASSERT_EQ(eslam::level_source_index(i), ref_source(i)) << "i = " << i;
  // First values: 0 1 2 3 4 6 7 8 9 10 12 (5 and 11 skipped).
  const int expected[] = {0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 12};
  for (int i = 0; i < 11; ++i) EXPECT_EQ(eslam::level_source_index(i), expected[i]) << i;
}

TEST(Pyramid, SourceIndicesDropOffsetFiveOfEverySix) {
  // The indices read are exactly the source indices s with s % 6 != 5, each once.
  std::vector<int> read;
  for (int i = 0; i < 1200; ++i) read.push_back(eslam::level_source_index(i));
  std::vector<int> expected;
  for (int s = 0; static_cast<int>(expected.size()) < 1200; ++s)
    if (s % 6 != 5) expected.push_back(s);
  EXPECT_EQ(read, expected);
}

TEST(Pyramid, SourceIndexNeverReachesSourceExtent) {
  for (int n = 1; n <= eslam::kMaxImageWidth; ++n) {
    const int m = eslam::next_level_extent(n);
    ASSERT_GE(m, 1) << "n = " << n;
    for (int i = 0; i < m; ++i) {
      const int s = eslam::level_source_index(i);
      ASSERT_GE(s, 0);
      ASSERT_LT(s, n) << "n = " << n << ", i = " << i;
    }
    // The last output reads one of the last two source pixels: no output is
    // left without a source, and none is wasted (the rule drops at most one
    // pixel in six, so the extent is not too small either).
    EXPECT_GE(eslam::level_source_index(m - 1), n - 2) << "n = " << n;
  }
}

TEST(Pyramid, DownscalePicksExactSourcePixels) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{
           {640, 480}, {533, 400}, {97, 65}, {64, 64}, {1280, 1024}, {7, 5}, {1, 1}, {6, 12}}) {
    SCOPED_TRACE(::testing::Message() << w << "x" << h);
    const GreyImage src = coord_image(w, h);
    expect_downscaled(src, eslam::downscale_level(src));
  }
}

TEST(Pyramid, DownscaleDecodesSourceCoordinates) {
  // Images holding their own column (resp. row) number, which is < 256 so the
  // value decodes the exact source coordinate each output pixel came from.
  const int w = 250, h = 200;
  const GreyImage xs = column_image(w, h), ys = row_image(w, h);
  const GreyImage dx = eslam::downscale_level(xs);
  const GreyImage dy = eslam::downscale_level(ys);
  ASSERT_EQ(dx.width, 208);  // 250 / 1.2 = 208.3
  ASSERT_EQ(dx.height, 167);  // 200 / 1.2 = 166.7
  for (int y = 0; y < dx.height; ++y)
    for (int x = 0; x < dx.width; ++x) {
      ASSERT_EQ(dx.at(x, y), (6 * x) / 5) << x << "," << y;
      ASSERT_EQ(dy.at(x, y), (6 * y) / 5) << x << "," << y;
    }
  // Hand-worked: output column 5 reads source column 6, column 9 reads 10.
  EXPECT_EQ(dx.at(5, 0), 6);
  EXPECT_EQ(dx.at(9, 0), 10);
  EXPECT_EQ(dx.at(10, 0), 12);
  EXPECT_EQ(dy.at(0, 4), 4);
  EXPECT_EQ(dy.at(0, 5), 6);
}

// Level l pixel (x, y) is level 0 at (S^l(x), S^l(y)), S = floor(6 i / 5).
void expect_pyramid(const GreyImage& level0, int levels, const std::vector<std::pair<int, int>>& sizes) {
  const std::vector<GreyImage> pyr = eslam::build_pyramid(level0, levels);
  ASSERT_EQ(static_cast<int>(pyr.size()), levels);
  ASSERT_EQ(static_cast<int>(sizes.size()), levels);
  EXPECT_EQ(pyr[0].width, level0.width);
  EXPECT_EQ(pyr[0].height, level0.height);
  EXPECT_EQ(pyr[0].pixels, level0.pixels);  // element 0 is a copy
  for (int l = 0; l < levels; ++l) {
    SCOPED_TRACE(::testing::Message() << "level " << l);
    ASSERT_EQ(pyr[l].width, sizes[l].first);
    ASSERT_EQ(pyr[l].height, sizes[l].second);
    ASSERT_EQ(pyr[l].pixels.size(), static_cast<size_t>(pyr[l].width) * pyr[l].height);
    if (l > 0) expect_downscaled(pyr[l - 1], pyr[l]);
    int bad = 0;
    for (int y = 0; y < pyr[l].height; ++y)
      for (int x = 0; x < pyr[l].width; ++x) {
        int sx = x, sy = y;
        for (int k = 0; k < l; ++k) {
          sx = ref_source(sx);
          sy = ref_source(sy);
        }
        if (pyr[l].at(x, y) != level0.at(sx, sy)) ++bad;
      }
    EXPECT_EQ(bad, 0);
  }
}

TEST(Pyramid, BuildFourLevels64) {
  // 64 / 1.2 = 53.3 -> 53, 53 / 1.2 = 44.2 -> 44, 44 / 1.2 = 36.7 -> 37.
  ASSERT_EQ(eslam::tables::kPyramidLevels, 4);
  expect_pyramid(coord_image(64, 64), 4, {{64, 64}, {53, 53}, {44, 44}, {37, 37}});
}

TEST(Pyramid, BuildFourLevelsVga) {
  expect_pyramid(eslam::test::noise_image(640, 480, 11), 4,
                 {{640, 480}, {533, 400}, {444, 333}, {370, 278}});
}

TEST(Pyramid, BuildFourLevelsMaxSize) {
  // 1280 -> 1066.7 -> 1067 -> 889.2 -> 889 -> 740.8 -> 741;
  // 1024 -> 853.3 -> 853 -> 710.8 -> 711 -> 592.5 -> 593 (half up).
  expect_pyramid(coord_image(1280, 1024), 4, {{1280, 1024}, {1067, 853}, {889, 711}, {741, 593}});
}

TEST(Pyramid, BuildFourLevelsOddSize) {
  // 97 -> 80.8 -> 81 -> 67.5 -> 68 -> 56.7 -> 57; 65 -> 54.2 -> 54 -> 45 -> 37.5 -> 38.
  expect_pyramid(coord_image(97, 65), 4, {{97, 65}, {81, 54}, {68, 45}, {57, 38}});
  // 65 x 97 (transposed) gives the transposed sizes.
  expect_pyramid(eslam::test::noise_image(65, 97, 3), 4, {{65, 97}, {54, 81}, {45, 68}, {38, 57}});
}

TEST(Pyramid, OneLevelIsACopyAndZeroLevelsThrow) {
  const GreyImage img = eslam::test::noise_image(70, 66, 5);
  const std::vector<GreyImage> one = eslam::build_pyramid(img, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].width, 70);
  EXPECT_EQ(one[0].height, 66);
  EXPECT_EQ(one[0].pixels, img.pixels);
  EXPECT_THROW(eslam::build_pyramid(img, 0), std::runtime_error);
  EXPECT_THROW(eslam::build_pyramid(img, -1), std::runtime_error);
}


// level0_index(i, l) = up^l(i), up = level_source_index; written out by hand.
TEST(Pyramid, Level0IndexHandValues) {
  for (int i = 0; i < 2000; ++i) ASSERT_EQ(eslam::level0_index(i, 0), i) << i;
  EXPECT_EQ(eslam::level0_index(100, 1), 120);  // 100 + 20
  EXPECT_EQ(eslam::level0_index(100, 2), 144);  // 120 + 24
  EXPECT_EQ(eslam::level0_index(100, 3), 172);  // 144 + 28
  EXPECT_EQ(eslam::level0_index(4, 3), 4);      // columns 0..4 are kept at every level
  EXPECT_EQ(eslam::level0_index(5, 1), 6);
  EXPECT_EQ(eslam::level0_index(5, 3), 8);      // 5 -> 6 -> 7 -> 8
  for (int i = 0; i < 2000; ++i)
    ASSERT_EQ(eslam::level0_index(i, 3), ref_source(ref_source(ref_source(i)))) << i;
}

// Level l pixel (x, y) of a real pyramid is level-0 pixel
// (level0_index(x, l), level0_index(y, l)): images whose value is their own
// column (row) decode the sampled level-0 coordinate of every pixel.
TEST(Pyramid, Level0IndexIsTheSampledPixel) {
  const int w = 256, h = 240;
  const GreyImage xs = column_image(w, h), ys = row_image(w, h);
  const std::vector<GreyImage> px = eslam::build_pyramid(xs, eslam::tables::kPyramidLevels);
  const std::vector<GreyImage> py = eslam::build_pyramid(ys, eslam::tables::kPyramidLevels);
  for (int l = 0; l < eslam::tables::kPyramidLevels; ++l) {
    SCOPED_TRACE(::testing::Message() << "level " << l);
    for (int y = 0; y < px[l].height; ++y)
      for (int x = 0; x < px[l].width; ++x) {
        ASSERT_EQ(px[l].at(x, y), eslam::level0_index(x, l)) << x << "," << y;
        ASSERT_EQ(py[l].at(x, y), eslam::level0_index(y, l)) << x << "," << y;
      }
  }
}

// The same over the largest image, coordinates above 255 split into a low and
// a high byte image.
TEST(Pyramid, Level0IndexIsTheSampledPixelAtMaxSize) {
  const int w = eslam::kMaxImageWidth, h = eslam::kMaxImageHeight;
  GreyImage x_lo(w, h), x_hi(w, h), y_lo(w, h), y_hi(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      x_lo.at(x, y) = static_cast<uint8_t>(x & 0xFF);
      x_hi.at(x, y) = static_cast<uint8_t>(x >> 8);
      y_lo.at(x, y) = static_cast<uint8_t>(y & 0xFF);
      y_hi.at(x, y) = static_cast<uint8_t>(y >> 8);
    }
  const int levels = eslam::tables::kPyramidLevels;
  const auto pxl = eslam::build_pyramid(x_lo, levels), pxh = eslam::build_pyramid(x_hi, levels);
  const auto pyl = eslam::build_pyramid(y_lo, levels), pyh = eslam::build_pyramid(y_hi, levels);
  for (int l = 0; l < levels; ++l) {
    SCOPED_TRACE(::testing::Message() << "level " << l);
    for (int y = 0; y < pxl[l].height; ++y)
      for (int x = 0; x < pxl[l].width; ++x) {
        ASSERT_EQ(pxl[l].at(x, y) | (pxh[l].at(x, y) << 8), eslam::level0_index(x, l)) << x << "," << y;
        ASSERT_EQ(pyl[l].at(x, y) | (pyh[l].at(x, y) << 8), eslam::level0_index(y, l)) << x << "," << y;
      }
  }
}

}  // namespace
