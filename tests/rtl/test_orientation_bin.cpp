// eslam_orientation_bin against rsbrief_orientation_bin (docs/spec.md, 6) on
// axis, diagonal, boundary, extreme and real moment pairs, under stalls.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "Veslam_orientation_bin.h"
#include "common/tables.h"
#include "feature/orientation.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/tum_data.h"

namespace {

using eslam::Moments;

constexpr int64_t kMax = (int64_t{1} << 21) - 1;

void run(const std::vector<Moments>& in, uint32_t seed, double p_valid, double p_ready) {
  eslam::test::expect_one_output_per_input<Veslam_orientation_bin>(
      {p_valid, p_ready, seed}, in.size(),
      [&](Veslam_orientation_bin& top, size_t i) {
        top.m10_i = static_cast<uint32_t>(in[i].m10) & 0x3FFFFF;
        top.m01_i = static_cast<uint32_t>(in[i].m01) & 0x3FFFFF;
      },
      [&](const Veslam_orientation_bin& top, size_t k) {
        const int want = eslam::rsbrief_orientation_bin(in[k]);
        if (top.bin_o == want) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure()
               << "pair " << k << " (" << in[k].m10 << ", " << in[k].m01 << "): rtl "
               << int(top.bin_o) << ", model " << want << ", seed " << seed;
      });
}

// Axes, diagonals, extremes, and points just either side of every bin boundary.
std::vector<Moments> special_pairs() {
  std::vector<Moments> v;
  for (int64_t a : {int64_t{0}, int64_t{1}, int64_t{-1}, kMax, -kMax, int64_t{1000}, int64_t{-1000}})
    for (int64_t b : {int64_t{0}, int64_t{1}, int64_t{-1}, kMax, -kMax, int64_t{1000}, int64_t{-1000}})
      v.push_back({a, b});
  for (int i = 0; i < 8; ++i) {
    const int64_t t = eslam::tables::kOrientTanQ12[i];
    // b * 4096 == a * t exactly at a = 4096 k, b = t k, then one off either side.
    for (int64_t k : {int64_t{1}, int64_t{7}, int64_t{30}})
      for (int64_t db : {int64_t{-1}, int64_t{0}, int64_t{1}}) {
        const int64_t a = 4096 * k, b = t * k + db;
        if (a > kMax || b > kMax) continue;
        for (int q = 0; q < 4; ++q) {  // the same point in all four quadrants
          int64_t u = a, w = b;
          for (int r = 0; r < q; ++r) {
            const int64_t nu = -w;
            w = u;
            u = nu;
          }
          v.push_back({u, w});
        }
      }
  }
  return v;
}

std::vector<Moments> random_pairs(int n, uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int64_t> d(-kMax, kMax), small(-50, 50);
  std::vector<Moments> v;
  for (int i = 0; i < n; ++i) v.push_back(i % 3 ? Moments{d(rng), d(rng)} : Moments{small(rng), small(rng)});
  return v;
}

TEST(OrientationBinRtl, SpecialPairs) { run(special_pairs(), 1, 1.0, 1.0); }

TEST(OrientationBinRtl, RandomPairsUnderStalls) {
  for (uint32_t seed : {2u, 3u, 4u}) run(random_pairs(5000, seed), seed, 0.7, 0.6);
}

TEST(OrientationBinRtl, MomentsOfARealFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_xyz");
  const eslam::GreyImage s = eslam::smooth_image(eslam::load_grey_image(frames[0]));
  std::vector<Moments> v;
  for (int y = 18; y < s.height - 18; y += 3)
    for (int x = 18; x < s.width - 18; x += 3) v.push_back(eslam::centroid_moments(s, x, y));
  run(v, 5, 0.9, 0.9);
}

}  // namespace
