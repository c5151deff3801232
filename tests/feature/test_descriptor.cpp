// BRIEF Computing and BRIEF Rotator (feature/descriptor.h): RS-BRIEF raw
// tests, the byte-rotating Rotator, its equality with the rotated pattern,
// the exact quarter-turn invariance, and steered BRIEF.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/descriptor.h"
#include "feature/extractor.h"
#include "feature/orientation.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "support/matching.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace eslam {
namespace {

using test::noise_image;
using test::rotate_quarter;

constexpr int kMargin = tables::kFeatureBorder;  // 18 >= 15 (pattern radius)

int bit(const Descriptor& d, int i) { return (d[i / 8] >> (i % 8)) & 1; }

std::string hex(const Descriptor& d) {
  static const char* k = "0123456789abcdef";
  std::string s;
  for (uint8_t b : d) {
    s += k[b >> 4];
    s += k[b & 15];
  }
  return s;
}

// Descriptor from a table of tests, done by hand: bit i from test row(i).
template <typename Tests, typename Row>
Descriptor by_hand(const GreyImage& s, int x, int y, const Tests& tests, Row row) {
  Descriptor d{};
  for (int i = 0; i < 256; ++i) {
    const auto& t = tests[row(i)];
    if (s.at(x + t[0], y + t[1]) > s.at(x + t[2], y + t[3])) d[i / 8] |= uint8_t(1u << (i % 8));
  }
  return d;
}

using test::random_descriptor;

std::vector<std::pair<int, int>> grid(const GreyImage& img, int step) {
  std::vector<std::pair<int, int>> pts;
  for (int y = kMargin; y < img.height - kMargin; y += step)
    for (int x = kMargin; x < img.width - kMargin; x += step) pts.push_back({x, y});
  return pts;
}

// Smoothed test images: noise, and the first desk frame when present.
struct Sample {
  std::string name;
  GreyImage image;     // unsmoothed
  GreyImage smoothed;  // smooth_image(image)
  int step;            // grid step for the points tested
};

std::vector<Sample> samples() {
  std::vector<Sample> out;
  for (uint64_t seed : {21u, 22u}) {
    GreyImage img = noise_image(seed == 21 ? 64 : 90, seed == 21 ? 80 : 67, seed);
    GreyImage s = smooth_image(img);
    out.push_back({"noise " + std::to_string(seed), std::move(img), std::move(s), 1});
  }
  const auto frames = test::rgb_frames("rgbd_dataset_freiburg1_desk");
  if (!frames.empty()) {
    GreyImage img = load_grey_image(frames.front());
    GreyImage s = smooth_image(img);
    out.push_back({frames.front(), std::move(img), std::move(s), 7});
  }
  return out;
}

// ---------------------------------------------------------------- the Rotator

TEST(RotateDescriptor, ZeroIsIdentity) {
  std::mt19937_64 rng(1);
  for (int n = 0; n < 100; ++n) {
    const Descriptor d = random_descriptor(rng);
    EXPECT_EQ(rotate_descriptor(d, 0), d);
  }
}

TEST(RotateDescriptor, BitIComesFromRawBitIPlus8n) {
  std::mt19937_64 rng(2);
  for (int rep = 0; rep < 20; ++rep) {
    const Descriptor raw = random_descriptor(rng);
    for (int n = 0; n < 32; ++n) {
      const Descriptor r = rotate_descriptor(raw, n);
      for (int i = 0; i < 256; ++i)
        ASSERT_EQ(bit(r, i), bit(raw, (i + 8 * n) % 256)) << "bin " << n << " bit " << i;
    }
  }
  // Hand-worked: only raw bit 8 (byte 1, bit 0) set. Bin 1 moves it to bit 0,
  // bin 2 to bit 248 (= 8 - 16 mod 256: byte 31).
  Descriptor one{};
  one[1] = 1;
  EXPECT_EQ(rotate_descriptor(one, 1)[0], 1);
  EXPECT_EQ(rotate_descriptor(one, 2)[31], 1);
  EXPECT_EQ(rotate_descriptor(one, 2)[0], 0);
}

TEST(RotateDescriptor, Composes) {
  std::mt19937_64 rng(3);
  for (int rep = 0; rep < 10; ++rep) {
    const Descriptor d = random_descriptor(rng);
    for (int n = 0; n < 32; ++n)
      for (int m = 0; m < 32; ++m)
        ASSERT_EQ(rotate_descriptor(rotate_descriptor(d, n), m), rotate_descriptor(d, (n + m) % 32))
            << "n " << n << " m " << m;
  }
}

// ---------------------------------------------------------------- raw tests

TEST(RsbriefRaw, MatchesTestTableByHand) {
  for (const Sample& smp : samples()) {
    // On the smoothed image (the real use) and on raw noise (sharper bits).
    for (const GreyImage* img : {&smp.smoothed, &smp.image}) {
      for (const auto& [x, y] : grid(*img, smp.step)) {
        const Descriptor expect =
            by_hand(*img, x, y, tables::kRsBriefTests, [](int i) { return i; });
        ASSERT_EQ(rsbrief_raw(*img, x, y), expect) << smp.name << " at " << x << "," << y;
      }
    }
  }
}

TEST(RsbriefRaw, StrictlyGreater) {
  // Flat: every test compares equal pixels, so every bit is 0.
  GreyImage s(40, 40, 100);
  const int x = 20, y = 20;
  EXPECT_EQ(rsbrief_raw(s, x, y), Descriptor{});
  // Test 0 is {-9, 2, 2, 0}: s_0 = (-9, 2), d_0 = (2, 0).
  const auto& t0 = tables::kRsBriefTests[0];
  ASSERT_EQ(t0[0], -9);
  ASSERT_EQ(t0[1], 2);
  ASSERT_EQ(t0[2], 2);
  ASSERT_EQ(t0[3], 0);
  // S(s_0) = 101 > S(d_0) = 100: bit 0 is 1.
  s.at(x - 9, y + 2) = 101;
  EXPECT_EQ(bit(rsbrief_raw(s, x, y), 0), 1);
  // S(s_0) = 101 = S(d_0): equal pixels give 0.
  s.at(x + 2, y + 0) = 101;
  EXPECT_EQ(bit(rsbrief_raw(s, x, y), 0), 0);
  // S(s_0) = 100 < S(d_0) = 101: 0.
  s.at(x - 9, y + 2) = 100;
  EXPECT_EQ(bit(rsbrief_raw(s, x, y), 0), 0);
  // Every bit of this last image (only (2, 0) is brighter, 101 against 100):
  // 1 exactly for the tests whose first point s_i is (2, 0).
  const Descriptor d = rsbrief_raw(s, x, y);
  for (int i = 0; i < 256; ++i) {
    const auto& t = tables::kRsBriefTests[i];
    const bool s_bright = t[0] == 2 && t[1] == 0;
    const bool d_bright = t[2] == 2 && t[3] == 0;
    EXPECT_EQ(bit(d, i), s_bright && !d_bright ? 1 : 0) << "bit " << i;
  }
}

// ---------------------------------------------------------------- Rotator == rotated pattern

TEST(RsbriefRotation, ShiftEqualsRotatedPatternForAllBins) {
  for (const Sample& smp : samples()) {
    for (const auto& [x, y] : grid(smp.smoothed, smp.step)) {
      const Descriptor raw = rsbrief_raw(smp.smoothed, x, y);
      for (int n = 0; n < 32; ++n) {
        const Descriptor rotated = rsbrief_rotated_pattern(smp.smoothed, x, y, n);
        ASSERT_EQ(rotate_descriptor(raw, n), rotated)
            << smp.name << " at " << x << "," << y << " bin " << n;
      }
    }
  }
}

TEST(RsbriefRotation, RotatedPatternByHand) {
  // Test 8k + j of bin n is taken from row 8((k + n) mod 32) + j.
  const GreyImage s = smooth_image(noise_image(50, 50, 31));
  for (int n = 0; n < 32; ++n)
    for (const auto& [x, y] : grid(s, 3)) {
      const Descriptor expect = by_hand(s, x, y, tables::kRsBriefTests, [n](int i) {
        const int k = i / 8, j = i % 8;
        return 8 * ((k + n) % 32) + j;
      });
      ASSERT_EQ(rsbrief_rotated_pattern(s, x, y, n), expect) << "bin " << n << " at " << x << ","
                                                             << y;
    }
}

// ---------------------------------------------------------------- quarter turn

// The pattern is exactly 4-fold symmetric (test 8(k + 8) + j is the quarter
// turn of test 8k + j), so on the turned image at the turned point the tests
// of bin b + 8 read the very pixels the tests of bin b read here.
TEST(RsbriefRotation, QuarterTurnInvariance) {
  for (const Sample& smp : samples()) {
    const GreyImage& s = smp.smoothed;
    const GreyImage sr = smooth_image(rotate_quarter(smp.image));
    for (const auto& [x, y] : grid(s, smp.step)) {
      const int xr = s.height - 1 - y, yr = x;
      const Descriptor raw = rsbrief_raw(s, x, y), raw_r = rsbrief_raw(sr, xr, yr);
      for (int b = 0; b < 32; ++b)
        ASSERT_EQ(rotate_descriptor(raw_r, (b + 8) % 32), rotate_descriptor(raw, b))
            << smp.name << " at " << x << "," << y << " bin " << b;
      // With the bins the orientation stage computes (they differ by 8).
      const Moments m = centroid_moments(s, x, y);
      if (m.m10 == 0 && m.m01 == 0) continue;
      const int b = rsbrief_orientation_bin(m);
      const int br = rsbrief_orientation_bin(centroid_moments(sr, xr, yr));
      ASSERT_EQ(br, (b + 8) % 32) << smp.name << " at " << x << "," << y;
      ASSERT_EQ(hex(rotate_descriptor(raw_r, br)), hex(rotate_descriptor(raw, b)))
          << smp.name << " at " << x << "," << y;
    }
  }
}

TEST(RsbriefRotation, QuarterTurnInvarianceAtFeatures) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  const GreyImage img = load_grey_image(frames.back());
  const GreyImage sr = smooth_image(rotate_quarter(img));
  int checked = 0;
  for (const Feature& f : extract_features(img, ExtractorConfig{})) {
    if (f.level != 0) continue;
    const int xr = img.height - 1 - f.y, yr = f.x;
    const Moments mr = centroid_moments(sr, xr, yr);
    if (mr.m10 == 0 && mr.m01 == 0) continue;
    const int br = rsbrief_orientation_bin(mr);
    ASSERT_EQ(br, (f.orientation + 8) % 32) << "feature at " << f.x << "," << f.y;
    ASSERT_EQ(hex(rotate_descriptor(rsbrief_raw(sr, xr, yr), br)), hex(f.descriptor))
        << "feature at " << f.x << "," << f.y;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// ---------------------------------------------------------------- steered BRIEF

TEST(SteeredBrief, UsesTheTableOfItsBin) {
  for (const Sample& smp : samples()) {
    for (const auto& [x, y] : grid(smp.smoothed, smp.step * 3)) {
      for (int b = 0; b < tables::kOrbBins; ++b) {
        const Descriptor expect = by_hand(smp.smoothed, x, y, tables::kOrbTests[b],
                                          [](int i) { return i; });
        ASSERT_EQ(steered_brief(smp.smoothed, x, y, b), expect)
            << smp.name << " at " << x << "," << y << " bin " << b;
      }
    }
  }
  // Strict comparison there too: a flat image gives all zeros.
  const GreyImage flat(40, 40, 37);
  for (int b = 0; b < tables::kOrbBins; ++b) EXPECT_EQ(steered_brief(flat, 20, 20, b), Descriptor{});
}

TEST(SteeredBrief, BinsDiffer) {
  // Different bins really read different tables (a noise image makes the
  // descriptors of bins 0 and 7 differ in many bits).
  const GreyImage s = noise_image(40, 40, 5);
  const Descriptor d0 = steered_brief(s, 20, 20, 0), d7 = steered_brief(s, 20, 20, 7);
  int diff = 0;
  for (int i = 0; i < 256; ++i) diff += bit(d0, i) != bit(d7, i);
  EXPECT_GT(diff, 40);
}

}  // namespace
}  // namespace eslam
