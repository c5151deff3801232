// eslam_nms against suppress_non_maxima (docs/spec.md, 4) on random key maps
// with dense candidates, many ties and mixed strong / weak keys, under stalls.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "Veslam_nms.h"
#include "feature/nms.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"

namespace {

struct Key {
  bool candidate, strong;
  int32_t score;
};

struct Map {
  int w, h;
  std::vector<Key> keys;
  const Key& at(int x, int y) const { return keys[static_cast<size_t>(y) * w + x]; }
};

Map random_map(int w, int h, uint32_t seed, double density, int32_t lo, int32_t hi) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution cand(density), strong(0.5);
  std::uniform_int_distribution<int32_t> score(lo, hi);
  Map m{w, h, {}};
  for (int i = 0; i < w * h; ++i) m.keys.push_back({cand(rng), strong(rng), score(rng)});
  return m;
}

void set_element(VlWide<10>& port, int i, const Key& k) {
  // Element i: bits [34 i +: 34] = {candidate, strong, score}.
  const uint64_t v = (uint64_t{k.candidate} << 33) | (uint64_t{k.strong} << 32) |
                     static_cast<uint32_t>(k.score);
  for (int b = 0; b < 34; ++b) {
    const int bit = 34 * i + b;
    const uint32_t mask = 1u << (bit % 32);
    if ((v >> b) & 1) port[bit / 32] |= mask; else port[bit / 32] &= ~mask;
  }
}

void run(const Map& m, uint32_t seed, double p_valid, double p_ready) {
  std::vector<eslam::Corner> corners;
  for (int y = 0; y < m.h; ++y)
    for (int x = 0; x < m.w; ++x)
      if (m.at(x, y).candidate) corners.push_back({x, y, m.at(x, y).score, m.at(x, y).strong});
  std::set<std::pair<int, int>> survivors;
  for (const auto& c : eslam::suppress_non_maxima(corners, m.w, m.h, 1)) survivors.insert({c.x, c.y});

  const std::vector<std::pair<int, int>> centres = eslam::test::window_centres(m.w, m.h, 1);

  size_t kept = 0;
  eslam::test::expect_one_output_per_input<Veslam_nms>(
      {p_valid, p_ready, seed}, centres.size(),
      [&](Veslam_nms& top, size_t i) {
        const auto [x, y] = centres[i];
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            set_element(top.win_i, (dy + 1) * 3 + dx + 1, m.at(x + dx, y + dy));
        top.x_i = static_cast<uint16_t>(x);
        top.y_i = static_cast<uint16_t>(y);
      },
      [&](const Veslam_nms& top, size_t i) {
        const auto [x, y] = centres[i];
        const bool want = survivors.count({x, y}) != 0;
        kept += want;
        const bool ok = (top.survive_o != 0) == want && top.x_o == x && top.y_o == y &&
                        static_cast<int32_t>(top.score_o) == m.at(x, y).score &&
                        (top.strong_o != 0) == m.at(x, y).strong;
        if (ok) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "(" << x << ", " << y << "): rtl survive "
                                             << int(top.survive_o) << ", model " << want
                                             << ", seed " << seed;
      });
  if (::testing::Test::HasFatalFailure()) return;  // the run stopped
  EXPECT_GT(kept, 0u);
}

TEST(NmsRtl, DenseTiesSmallScores) { run(random_map(60, 40, 1, 0.8, -2, 2), 1, 1.0, 1.0); }

TEST(NmsRtl, FullRangeScoresUnderStalls) {
  run(random_map(50, 30, 2, 0.5, INT32_MIN, INT32_MAX), 2, 0.7, 0.5);
  run(random_map(50, 30, 3, 0.3, -1000, 1000), 3, 0.5, 0.8);
}

TEST(NmsRtl, EqualPlateauKeepsItsFirstPixel) {
  // A 5x5 plateau of equal keys inside non-candidates: only (5, 3) survives.
  Map m{20, 12, std::vector<Key>(240, Key{false, false, 0})};
  for (int y = 3; y < 8; ++y)
    for (int x = 5; x < 10; ++x) m.keys[static_cast<size_t>(y) * 20 + x] = Key{true, true, 7};
  run(m, 4, 1.0, 0.7);
}

}  // namespace
