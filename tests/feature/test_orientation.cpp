// Orientation Computing (feature/orientation.h): intensity-centroid moments
// on the disc dx^2 + dy^2 <= 225 and their bins, RS-BRIEF (32 x 11.25 deg,
// integer comparisons) and steered BRIEF (30 x 12 deg, cross products).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/extractor.h"
#include "feature/orientation.h"
#include "feature/pyramid.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace eslam {
namespace {

using test::noise_image;
using test::rotate_quarter;

constexpr double kPi = 3.14159265358979323846;
constexpr int kMargin = tables::kFeatureBorder;  // 18

Moments mom(int64_t m10, int64_t m01) {
  Moments m;
  m.m10 = m10;
  m.m01 = m01;
  return m;
}

// atan2(m01, m10) in degrees, in [0, 360).
double angle_deg(int64_t m10, int64_t m01) {
  double a = std::atan2(static_cast<double>(m01), static_cast<double>(m10)) * 180.0 / kPi;
  if (a < 0) a += 360.0;
  return a;
}

// Float bin of `bins` equal sectors, sector n covering [(n - 0.5) s, (n + 0.5) s);
// sets `near` when the angle is within 0.01 degree of a sector boundary.
int float_bin(int64_t m10, int64_t m01, int bins, bool& near) {
  const double step = 360.0 / bins;
  const double t = angle_deg(m10, m01) / step + 0.5;
  const double f = std::floor(t);
  near = (t - f) * step < 0.01 || (f + 1 - t) * step < 0.01;
  return static_cast<int>(f) % bins;
}

// Moments written out from the definition, with no half-width table.
Moments naive_moments(const GreyImage& s, int x, int y) {
  Moments m;
  for (int dy = -15; dy <= 15; ++dy)
    for (int dx = -15; dx <= 15; ++dx)
      if (dx * dx + dy * dy <= 225) {
        m.m10 += dx * s.at(x + dx, y + dy);
        m.m01 += dy * s.at(x + dx, y + dy);
      }
  return m;
}

// ---------------------------------------------------------------- patch

TEST(OrientationPatch, HalfWidthMatchesDisc) {
  ASSERT_EQ(tables::kOrientRadius, 15);
  int count = 0;
  for (int dy = -15; dy <= 15; ++dy) {
    const int u = orientation_patch_half_width(std::abs(dy));
    for (int dx = -20; dx <= 20; ++dx)
      EXPECT_EQ(std::abs(dx) <= u, dx * dx + dy * dy <= 225) << "dx " << dx << " dy " << dy;
    count += 2 * u + 1;
  }
  // Lattice points with dx^2 + dy^2 <= 15^2 (Gauss circle count for r = 15).
  EXPECT_EQ(count, 709);
  // Hand-worked rows: 15^2 = 9^2 + 12^2, so rows 9 and 12 reach exactly the circle.
  EXPECT_EQ(orientation_patch_half_width(0), 15);
  EXPECT_EQ(orientation_patch_half_width(9), 12);
  EXPECT_EQ(orientation_patch_half_width(12), 9);
  EXPECT_EQ(orientation_patch_half_width(14), 5);  // 196 + 25 = 221, 196 + 36 = 232
  EXPECT_EQ(orientation_patch_half_width(15), 0);
}

// ---------------------------------------------------------------- moments

TEST(CentroidMoments, SinglePixelSigns) {
  // One pixel of 200 at offset (3, -4) (right and up, image y grows down):
  // m10 = 3 * 200, m01 = -4 * 200.
  GreyImage s(40, 40, 0);
  s.at(20 + 3, 20 - 4) = 200;
  Moments m = centroid_moments(s, 20, 20);
  EXPECT_EQ(m.m10, 600);
  EXPECT_EQ(m.m01, -800);
  // Exactly on the circle (9, 12) counts; (11, 11) (242 > 225) does not.
  s = GreyImage(40, 40, 0);
  s.at(20 + 9, 20 + 12) = 1;
  s.at(20 - 11, 20 + 11) = 100;
  m = centroid_moments(s, 20, 20);
  EXPECT_EQ(m.m10, 9);
  EXPECT_EQ(m.m01, 12);
}

TEST(CentroidMoments, FlatPatchIsZero) {
  const GreyImage s(40, 40, 255);
  const Moments m = centroid_moments(s, 20, 20);
  EXPECT_EQ(m.m10, 0);
  EXPECT_EQ(m.m01, 0);
  EXPECT_EQ(rsbrief_orientation_bin(m), 0);
  EXPECT_EQ(steered_orientation_bin(m), 0);
}

TEST(CentroidMoments, MatchesNaiveSum) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const GreyImage s = smooth_image(noise_image(70, 61, seed));
    for (int y = kMargin; y < s.height - kMargin; ++y)
      for (int x = kMargin; x < s.width - kMargin; ++x) {
        const Moments a = centroid_moments(s, x, y), b = naive_moments(s, x, y);
        ASSERT_EQ(a.m10, b.m10) << x << "," << y;
        ASSERT_EQ(a.m01, b.m01) << x << "," << y;
      }
  }
  // The extreme: 255 on the right half-disc, 0 elsewhere; m10 = 255 * sum of dx > 0.
  GreyImage s(40, 40, 0);
  for (int y = 0; y < 40; ++y)
    for (int x = 21; x < 40; ++x) s.at(x, y) = 255;
  const Moments a = centroid_moments(s, 20, 20), b = naive_moments(s, 20, 20);
  EXPECT_EQ(a.m10, b.m10);
  EXPECT_EQ(a.m01, 0);
  EXPECT_LT(a.m10, int64_t{1} << 21);  // the header's |m| < 2^21
}

// ---------------------------------------------------------------- RS-BRIEF bin

TEST(RsbriefBin, AxesAndDiagonals) {
  EXPECT_EQ(rsbrief_orientation_bin(mom(0, 0)), 0);
  EXPECT_EQ(rsbrief_orientation_bin(mom(1, 0)), 0);
  EXPECT_EQ(rsbrief_orientation_bin(mom(0, 1)), 8);
  EXPECT_EQ(rsbrief_orientation_bin(mom(-1, 0)), 16);
  EXPECT_EQ(rsbrief_orientation_bin(mom(0, -1)), 24);
  // 45 degrees = 4 * 11.25 lies inside bin 4 = [39.375, 50.625).
  EXPECT_EQ(rsbrief_orientation_bin(mom(1, 1)), 4);
  EXPECT_EQ(rsbrief_orientation_bin(mom(-1, 1)), 12);   // 135
  EXPECT_EQ(rsbrief_orientation_bin(mom(-1, -1)), 20);  // 225
  EXPECT_EQ(rsbrief_orientation_bin(mom(1, -1)), 28);   // 315
  EXPECT_EQ(rsbrief_orientation_bin(mom(1000000, 0)), 0);
  EXPECT_EQ(rsbrief_orientation_bin(mom(0, -77)), 24);
}

TEST(RsbriefBin, ThresholdsAndWrap) {
  // kOrientTanQ12[0] = 403: b * 4096 >= a * 403 puts (4096, 403) exactly on
  // the first threshold, which belongs to the upper bin (half-open [ )).
  ASSERT_EQ(tables::kOrientTanQ12[0], 403);
  EXPECT_EQ(rsbrief_orientation_bin(mom(4096, 403)), 1);
  EXPECT_EQ(rsbrief_orientation_bin(mom(4096, 402)), 0);
  // The same in quadrant 1: (-403, 4096) has a = 4096, b = 403 -> 8 + 1.
  EXPECT_EQ(rsbrief_orientation_bin(mom(-403, 4096)), 9);
  EXPECT_EQ(rsbrief_orientation_bin(mom(-402, 4096)), 8);
  // Just below 360 degrees: quadrant 3, a = 1, b = 1000, all 8 thresholds pass,
  // 24 + 8 = 32 wraps to bin 0.
  EXPECT_EQ(rsbrief_orientation_bin(mom(1000, -1)), 0);
  // Just below 90 degrees (quadrant 0, r = 8) is bin 8, like 90 itself.
  EXPECT_EQ(rsbrief_orientation_bin(mom(1, 1000)), 8);
  // kOrientTanQ12[7] = 41587: (4096, 41587) passes all 8 -> 8; (4096, 41586) -> 7.
  ASSERT_EQ(tables::kOrientTanQ12[7], 41587);
  EXPECT_EQ(rsbrief_orientation_bin(mom(4096, 41587)), 8);
  EXPECT_EQ(rsbrief_orientation_bin(mom(4096, 41586)), 7);
}

// bin_of(m) equals the float bin of `bins` sectors for 50000 random vectors
// (generator seeded with `seed`) in each of four ranges and for every small
// vector, (0, 0) and vectors within 0.01 degree of a boundary left out; more
// than 200000 compared.
void expect_float_bins_away_from_boundaries(int (*bin_of)(const Moments&), int bins,
                                            uint64_t seed) {
  std::vector<std::pair<int64_t, int64_t>> vectors;
  std::mt19937_64 rng(seed);
  for (int64_t range : {int64_t{3}, int64_t{50}, int64_t{5000}, (int64_t{1} << 21) - 1}) {
    std::uniform_int_distribution<int64_t> d(-range, range);
    for (int n = 0; n < 50000; ++n) {
      const int64_t u = d(rng), v = d(rng);
      vectors.push_back({u, v});
    }
  }
  // Every small vector too.
  for (int u = -60; u <= 60; ++u)
    for (int v = -60; v <= 60; ++v) vectors.push_back({u, v});
  int checked = 0;
  for (const auto& [u, v] : vectors) {
    if (u == 0 && v == 0) continue;
    bool near = false;
    const int expect = float_bin(u, v, bins, near);
    if (near) continue;
    ++checked;
    ASSERT_EQ(bin_of(mom(u, v)), expect) << "m = (" << u << ", " << v << ")";
  }
  EXPECT_GT(checked, 200000);
}

TEST(RsbriefBin, MatchesFloatAtan2AwayFromBoundaries) {
  expect_float_bins_away_from_boundaries(rsbrief_orientation_bin, 32, 42);
}

TEST(RsbriefBin, QuarterTurnAddsEight) {
  EXPECT_EQ(rsbrief_orientation_bin(mom(0, 0)), 0);  // the one exception: (0, 0) turns into itself
  auto check = [](int64_t u, int64_t v) {
    if (u == 0 && v == 0) return;
    const int b = rsbrief_orientation_bin(mom(u, v));
    ASSERT_GE(b, 0);
    ASSERT_LT(b, 32);
    ASSERT_EQ(rsbrief_orientation_bin(mom(-v, u)), (b + 8) % 32) << "m = (" << u << ", " << v << ")";
  };
  std::mt19937_64 rng(7);
  for (int64_t range : {int64_t{2}, int64_t{100}, (int64_t{1} << 21) - 1}) {
    std::uniform_int_distribution<int64_t> d(-range, range);
    for (int n = 0; n < 100000; ++n) check(d(rng), d(rng));
  }
  // Huge values just below 2^21, all sign combinations, and the axes.
  std::uniform_int_distribution<int64_t> big((int64_t{1} << 21) - 5000, (int64_t{1} << 21) - 1);
  for (int n = 0; n < 20000; ++n) {
    const int64_t u = big(rng) * (n & 1 ? -1 : 1), v = big(rng) * (n & 2 ? -1 : 1);
    check(u, v);
    check(u, 0);
    check(0, v);
  }
  for (int u = -40; u <= 40; ++u)
    for (int v = -40; v <= 40; ++v)
      if (u != 0 || v != 0) check(u, v);
}

// ---------------------------------------------------------------- on images

// For every p in `points` of level image `img`: the moments of the turned
// image at the turned point are (-m01, m10) and the bin moves by 8 (unless
// the moments are (0, 0)). Returns the number of points checked.
int check_quarter_turn(const GreyImage& img, const std::vector<std::pair<int, int>>& points,
                       const std::string& what) {
  const GreyImage s = smooth_image(img);
  const GreyImage sr = smooth_image(rotate_quarter(img));
  int checked = 0;
  for (const auto& [x, y] : points) {
    const int xr = img.height - 1 - y, yr = x;  // (x, y) -> (H - 1 - y, x)
    const Moments m = centroid_moments(s, x, y);
    const Moments mr = centroid_moments(sr, xr, yr);
    EXPECT_EQ(mr.m10, -m.m01) << what << " at " << x << "," << y;
    EXPECT_EQ(mr.m01, m.m10) << what << " at " << x << "," << y;
    if (m.m10 == 0 && m.m01 == 0) continue;
    ++checked;
    const int b = rsbrief_orientation_bin(m);
    const int br = rsbrief_orientation_bin(mr);
    if (br != (b + 8) % 32) {
      ADD_FAILURE() << what << " at " << x << "," << y << ": bin " << b << ", turned " << br
                    << " (m = " << m.m10 << ", " << m.m01 << ")";
      return checked;
    }
  }
  return checked;
}

std::vector<std::pair<int, int>> interior_points(const GreyImage& img, int margin) {
  std::vector<std::pair<int, int>> pts;
  for (int y = margin; y < img.height - margin; ++y)
    for (int x = margin; x < img.width - margin; ++x) pts.push_back({x, y});
  return pts;
}

TEST(OrientationImage, QuarterTurnOnNoise) {
  // Non-square sizes so that width and height cannot be confused.
  const std::pair<int, int> sizes[] = {{64, 80}, {101, 67}, {64, 64}};
  uint64_t seed = 100;
  for (const auto& [w, h] : sizes) {
    const GreyImage img = noise_image(w, h, ++seed);
    const auto pts = interior_points(img, kMargin);
    EXPECT_EQ(check_quarter_turn(img, pts, std::to_string(w) + "x" + std::to_string(h)),
              static_cast<int>(pts.size()));
  }
}

TEST(OrientationImage, QuarterTurnOnRealFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  int total = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const GreyImage img = load_grey_image(frames[i]);
    if (i == 0) {
      // Every interior point of the first frame, at level 0 and at level 2.
      total += check_quarter_turn(img, interior_points(img, kMargin), frames[i]);
      const GreyImage l2 = build_pyramid(img, 3)[2];
      total += check_quarter_turn(l2, interior_points(l2, kMargin), frames[i] + " level 2");
    }
    // Every level-0 feature of every frame.
    std::vector<std::pair<int, int>> pts;
    for (const Feature& f : extract_features(img, ExtractorConfig{}))
      if (f.level == 0) pts.push_back({f.x, f.y});
    EXPECT_GT(pts.size(), 100u) << frames[i];
    total += check_quarter_turn(img, pts, frames[i] + " features");
    if (HasFailure()) return;
  }
  EXPECT_GT(total, 250000);
}

// ---------------------------------------------------------------- steered bin

TEST(SteeredBin, AxesAndBoundaries) {
  EXPECT_EQ(steered_orientation_bin(mom(0, 0)), 0);
  EXPECT_EQ(steered_orientation_bin(mom(1, 0)), 0);     // 0 deg, inside [-6, 6)
  EXPECT_EQ(steered_orientation_bin(mom(-1, 0)), 15);   // 180 = 15 * 12
  EXPECT_EQ(steered_orientation_bin(mom(1, 1)), 4);     // 45 in [42, 54)
  EXPECT_EQ(steered_orientation_bin(mom(-1, -1)), 19);  // 225 in [222, 234)
  // 90 and 270 degrees are boundaries (7.5 * 12, 22.5 * 12). The boundary
  // rays there are exactly B_7 = (0, 16384) and B_22 = (0, -16384); a vector on
  // B_i has cross(B_i, m) = 0 >= 0, so it goes to the bin above, i + 1.
  ASSERT_EQ(tables::kOrbBoundaryQ14[7][0], 0);
  ASSERT_EQ(tables::kOrbBoundaryQ14[7][1], 16384);
  ASSERT_EQ(tables::kOrbBoundaryQ14[22][0], 0);
  ASSERT_EQ(tables::kOrbBoundaryQ14[22][1], -16384);
  EXPECT_EQ(steered_orientation_bin(mom(0, 1)), 8);
  EXPECT_EQ(steered_orientation_bin(mom(0, -1)), 23);
  EXPECT_EQ(steered_orientation_bin(mom(1, 1000000)), 7);   // just below 90
  EXPECT_EQ(steered_orientation_bin(mom(-1, 1000000)), 8);  // just above 90
  // B_0 = (16294, 1713) is the boundary between bins 0 and 1 at 6 degrees.
  ASSERT_EQ(tables::kOrbBoundaryQ14[0][0], 16294);
  ASSERT_EQ(tables::kOrbBoundaryQ14[0][1], 1713);
  EXPECT_EQ(steered_orientation_bin(mom(16294, 1713)), 1);
  EXPECT_EQ(steered_orientation_bin(mom(16294, 1712)), 0);
  // Just below 360: bin 0 (the boundary at 354 = 29.5 * 12 is below it).
  EXPECT_EQ(steered_orientation_bin(mom(1000, -1)), 0);
}

TEST(SteeredBin, MatchesFloatAtan2AwayFromBoundaries) {
  expect_float_bins_away_from_boundaries(steered_orientation_bin, 30, 43);
}

TEST(SteeredBin, SatisfiesTheDefiningCrossProducts) {
  // bin n (n = i + 1) requires cross(B_i, m) >= 0 and cross(B_{i+1}, m) < 0,
  // and exactly one i satisfies that for every m != 0.
  auto cross = [](int i, int64_t u, int64_t v) {
    const auto& b = tables::kOrbBoundaryQ14[((i % 30) + 30) % 30];
    return b[0] * v - b[1] * u;
  };
  std::mt19937_64 rng(44);
  std::uniform_int_distribution<int64_t> d(-(int64_t{1} << 21) + 1, (int64_t{1} << 21) - 1);
  for (int n = 0; n < 200000; ++n) {
    const int64_t u = n < 14641 ? n % 121 - 60 : d(rng);
    const int64_t v = n < 14641 ? n / 121 - 60 : d(rng);
    if (u == 0 && v == 0) continue;
    int matches = 0;
    for (int i = 0; i < 30; ++i) matches += cross(i, u, v) >= 0 && cross(i + 1, u, v) < 0;
    ASSERT_EQ(matches, 1) << "m = (" << u << ", " << v << ")";
    const int b = steered_orientation_bin(mom(u, v));
    ASSERT_GE(b, 0);
    ASSERT_LT(b, 30);
    ASSERT_GE(cross(b - 1, u, v), 0) << "m = (" << u << ", " << v << ") bin " << b;
    ASSERT_LT(cross(b, u, v), 0) << "m = (" << u << ", " << v << ") bin " << b;
  }
}

TEST(SteeredBin, HalfTurnAddsFifteen) {
  // The boundaries come in opposite pairs (B_{i+15} = -B_i exactly), so
  // negating m moves the bin by 15 of 30, boundary rays included.
  for (int i = 0; i < 15; ++i) {
    ASSERT_EQ(tables::kOrbBoundaryQ14[i + 15][0], -tables::kOrbBoundaryQ14[i][0]) << i;
    ASSERT_EQ(tables::kOrbBoundaryQ14[i + 15][1], -tables::kOrbBoundaryQ14[i][1]) << i;
  }
  std::mt19937_64 rng(45);
  std::uniform_int_distribution<int64_t> d(-(int64_t{1} << 21) + 1, (int64_t{1} << 21) - 1);
  for (int n = 0; n < 100000; ++n) {
    const int64_t u = d(rng), v = d(rng);
    ASSERT_EQ(steered_orientation_bin(mom(-u, -v)), (steered_orientation_bin(mom(u, v)) + 15) % 30)
        << "m = (" << u << ", " << v << ")";
  }
  for (int i = 0; i < 30; ++i) {  // on the boundary rays themselves
    const auto& b = tables::kOrbBoundaryQ14[i];
    EXPECT_EQ(steered_orientation_bin(mom(b[0], b[1])), (i + 1) % 30) << i;
    EXPECT_EQ(steered_orientation_bin(mom(-b[0], -b[1])), (i + 16) % 30) << i;
  }
}

}  // namespace
}  // namespace eslam
