// The fast code paths of the golden model (issue 20: block-skipping FAST on
// the min/max arc score, 16-bit Harris gradients, the dense-row NMS, the
// 16-bit split smoothing and its restriction to the pixels near features, the
// blockwise resizer, the dot-product centroid, the per-level BRIEF test
// offsets) against the plain scalar code they replaced (scalar_reference.h),
// stage by stage, on real TUM frames of every sequence and every pyramid
// level, comparing every output value; plus synthetic images at the limits
// of the 8- and 16-bit arithmetic (saturated, all-black, 0/255 patterns,
// noise) and every threshold pair at the edges of 0..255.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/descriptor.h"
#include "feature/fast.h"
#include "feature/harris.h"
#include "feature/nms.h"
#include "feature/orientation.h"
#include "feature/pyramid.h"
#include "feature/scalar_reference.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace eslam {
namespace {

constexpr int kBorder = tables::kFeatureBorder;
constexpr int kFramesPerSequence = 6;

// ---------------------------------------------------------------- comparisons

// Every pixel; the first difference is reported with its position.
void expect_same_image(const GreyImage& got, const GreyImage& want, const std::string& what) {
  ASSERT_EQ(got.width, want.width) << what;
  ASSERT_EQ(got.height, want.height) << what;
  for (int y = 0; y < want.height; ++y)
    for (int x = 0; x < want.width; ++x)
      ASSERT_EQ(int{got.at(x, y)}, int{want.at(x, y)}) << what << " at (" << x << ", " << y << ")";
}

void expect_same_corners(const std::vector<Corner>& got, const std::vector<Corner>& want,
                         const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (size_t i = 0; i < want.size(); ++i) {
    ASSERT_EQ(got[i].x, want[i].x) << what << ", corner " << i;
    ASSERT_EQ(got[i].y, want[i].y) << what << ", corner " << i;
    ASSERT_EQ(got[i].strong, want[i].strong) << what << ", corner " << i;
    ASSERT_EQ(got[i].score, want[i].score)
        << what << " at (" << want[i].x << ", " << want[i].y << ")";
  }
}

std::vector<Corner> as_corners(const std::vector<FastCorner>& fast) {
  std::vector<Corner> out;
  for (const FastCorner& p : fast) out.push_back({p.x, p.y, 0, p.strong});
  return out;
}

// FAST's corners: position and strong flag (score 0), as Harris's corners.
void expect_same_fast(const std::vector<FastCorner>& got, const std::vector<FastCorner>& want,
                      const std::string& what) {
  expect_same_corners(as_corners(got), as_corners(want), what);
}

// Every stage of one level image against the reference, with the thresholds
// of extract_features (main alone, then main with fallback) and a few more.
void check_level(const GreyImage& img, const std::string& name) {
  const int margin = kBorder - 1;
  if (img.width < 2 * margin + 1 || img.height < 2 * margin + 1) return;
  const std::pair<int, int> thresholds[] = {{20, 20}, {7, 20}, {0, 0}, {0, 255}, {60, 90}};
  for (const auto& [low, high] : thresholds) {
    const std::string what = name + " FAST " + std::to_string(low) + "/" + std::to_string(high);
    const std::vector<FastCorner> fast = detect_fast9_two(img, low, high, margin);
    ASSERT_NO_FATAL_FAILURE(
        expect_same_fast(fast, scalar_ref::detect_fast9_two(img, low, high, margin), what));
    if (low == 0) continue;  // nearly every pixel: Harris and NMS are covered by the others
    std::vector<Corner> scored = as_corners(fast), want = scored;
    harris_scores(img, scored);
    scalar_ref::harris_scores(img, want);
    ASSERT_NO_FATAL_FAILURE(expect_same_corners(scored, want, what + ", Harris"));
    ASSERT_NO_FATAL_FAILURE(expect_same_corners(
        suppress_non_maxima(scored, img.width, img.height, kBorder),
        scalar_ref::suppress_non_maxima(want, img.width, img.height, kBorder), what + ", NMS"));
  }
  // The smallest margin FAST allows, and Harris on every pixel of a band
  // (one run of rows through harris_scores).
  ASSERT_NO_FATAL_FAILURE(expect_same_fast(detect_fast9_two(img, 20, 20, 3),
                                           scalar_ref::detect_fast9_two(img, 20, 20, 3),
                                           name + " FAST margin 3"));
  std::vector<Corner> band;
  for (int y = 4; y < std::min(img.height - 4, 24); ++y)
    for (int x = 4; x < img.width - 4; ++x) band.push_back({x, y, 0, true});
  std::vector<Corner> band_want = band;
  harris_scores(img, band);
  scalar_ref::harris_scores(img, band_want);
  ASSERT_NO_FATAL_FAILURE(expect_same_corners(band, band_want, name + " Harris band"));

  const GreyImage smoothed = smooth_image(img);
  ASSERT_NO_FATAL_FAILURE(
      expect_same_image(smoothed, scalar_ref::smooth_image(img), name + " smoothing"));
  // Smoothing only near some points (the NMS survivors, as extract_features
  // does for the kept ones): equal within radius 15 in x and y of a point.
  constexpr int r = tables::kOrientRadius;
  std::vector<Pixel> points;
  for (int y = kBorder; y < img.height - kBorder; y += 23)
    for (int x = kBorder + (y % 7); x < img.width - kBorder; x += 41) points.push_back({x, y});
  const GreyImage near = smooth_image_near(img, points, r);
  for (const Pixel& p : points)
    for (int y = p.y - r; y <= p.y + r; ++y)
      for (int x = p.x - r; x <= p.x + r; ++x)
        ASSERT_EQ(int{near.at(x, y)}, int{smoothed.at(x, y)})
            << name << " smoothing near (" << p.x << ", " << p.y << ") at (" << x << ", " << y
            << ")";

  // Orientation moments and descriptors at every 3rd pixel of the feature area.
  const TestOffsets offsets = test_offsets(tables::kRsBriefTests, smoothed.width);
  for (int y = kBorder; y < img.height - kBorder; y += 3)
    for (int x = kBorder; x < img.width - kBorder; x += 3) {
      const Moments m = centroid_moments(smoothed, x, y);
      const Moments mw = scalar_ref::centroid_moments(smoothed, x, y);
      ASSERT_EQ(m.m10, mw.m10) << name << " m10 at (" << x << ", " << y << ")";
      ASSERT_EQ(m.m01, mw.m01) << name << " m01 at (" << x << ", " << y << ")";
      const Descriptor raw = scalar_ref::rsbrief_raw(smoothed, x, y);
      ASSERT_EQ(rsbrief_raw(smoothed, x, y, offsets), raw)
          << name << " RS-BRIEF at (" << x << ", " << y << ")";
      ASSERT_EQ(rsbrief_raw(smoothed, x, y), raw)
          << name << " RS-BRIEF at (" << x << ", " << y << ")";
      const int bin = (x + y) % tables::kOrbBins;
      ASSERT_EQ(steered_brief(smoothed, x, y, bin), scalar_ref::steered_brief(smoothed, x, y, bin))
          << name << " steered BRIEF bin " << bin << " at (" << x << ", " << y << ")";
    }
}

// The pyramid against the reference resizer, then every level's stages.
void check_frame(const GreyImage& frame, const std::string& name) {
  std::vector<GreyImage> want{frame};
  for (int l = 1; l < tables::kPyramidLevels; ++l)
    want.push_back(scalar_ref::downscale_level(want.back()));
  const std::vector<GreyImage> got = build_pyramid(frame, tables::kPyramidLevels);
  ASSERT_EQ(got.size(), want.size());
  for (size_t l = 0; l < want.size(); ++l) {
    const std::string level = name + " level " + std::to_string(l);
    ASSERT_NO_FATAL_FAILURE(expect_same_image(got[l], want[l], level + " pyramid"));
    ASSERT_NO_FATAL_FAILURE(check_level(got[l], level));
  }
}

// ---------------------------------------------------------------- real frames

class FastPathsOnRealFrames : public ::testing::TestWithParam<std::string> {};

TEST_P(FastPathsOnRealFrames, EveryStageEqualsTheScalarCode) {
  ESLAM_REQUIRE_FRAMES(paths, GetParam());
  // Evenly spaced frames, the first and the last included.
  const size_t n = std::min<size_t>(kFramesPerSequence, paths.size());
  for (size_t i = 0; i < n; ++i) {
    const size_t at = n == 1 ? 0 : i * (paths.size() - 1) / (n - 1);
    const std::string name = paths[at].substr(paths[at].find_last_of('/') + 1);
    ASSERT_NO_FATAL_FAILURE(check_frame(load_grey_image(paths[at]), GetParam() + "/" + name));
  }
}

INSTANTIATE_TEST_SUITE_P(Tum, FastPathsOnRealFrames, ::testing::ValuesIn(test::kSequences),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '_', 'x');
                           return s;
                         });

// ---------------------------------------------------------------- synthetic limits

GreyImage pattern_image(int w, int h, int kind) {
  GreyImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t v = 0;
      switch (kind) {
        case 0:
          v = 255;
          break;  // saturated
        case 1:
          v = 0;
          break;  // black
        case 2:
          v = ((x + y) % 2) ? 255 : 0;
          break;  // checkerboard
        case 3:
          v = ((x / 3 + y / 5) % 2) ? 255 : 0;
          break;  // blocks
        case 4:
          v = (x % 7 == 0 || y % 11 == 0) ? 255 : 0;
          break;  // thin bright lines
        default:
          v = (x % 7 == 0 || y % 11 == 0) ? 0 : 255;
          break;  // thin dark lines
      }
      img.at(x, y) = v;
    }
  return img;
}

TEST(FastPathsOnSyntheticImages, SaturatedAndPatternedImages) {
  for (int kind = 0; kind < 6; ++kind)
    ASSERT_NO_FATAL_FAILURE(
        check_frame(pattern_image(97, 83, kind), "pattern " + std::to_string(kind)));
}

TEST(FastPathsOnSyntheticImages, NoiseOfEveryWidthModulo16) {
  // Widths 64..80 put the end of a row at every offset of the FAST blocks,
  // the resizer's 5-column blocks and the vector loops.
  for (int w = 64; w <= 80; ++w) {
    const GreyImage img = test::noise_image(w, 70, 1000 + w);
    ASSERT_NO_FATAL_FAILURE(check_frame(img, "noise " + std::to_string(w) + "x70"));
    ASSERT_NO_FATAL_FAILURE(
        check_frame(test::block_noise_image(w, 70, 2000 + w), "block noise " + std::to_string(w)));
  }
}

TEST(FastPathsOnSyntheticImages, FastAtEveryThresholdPair) {
  const GreyImage img = test::block_noise_image(96, 72, 7);
  for (int low = 0; low <= 255; low += 15)
    for (int high : {low, std::min(255, low + 1), std::min(255, low + 40), 255}) {
      const std::string what = "FAST " + std::to_string(low) + "/" + std::to_string(high);
      ASSERT_NO_FATAL_FAILURE(expect_same_fast(detect_fast9_two(img, low, high, 3),
                                               scalar_ref::detect_fast9_two(img, low, high, 3),
                                               what));
    }
}

TEST(FastPathsOnSyntheticImages, LargestImage) {
  ASSERT_NO_FATAL_FAILURE(
      check_frame(test::block_noise_image(kMaxImageWidth, 96, 11), "block noise 1280x96"));
}

}  // namespace
}  // namespace eslam
