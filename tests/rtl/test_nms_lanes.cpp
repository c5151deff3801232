// eslam_nms_lanes (4 lanes here, 2 in the __lanes2 variant): every lane of every beat against
// suppress_non_maxima (docs/spec.md 4) on key images of widths of every
// remainder modulo 4, with many ties (scores from a small range, so the
// raster-order rule decides) and extreme scores, under random input gaps and
// output stalls; the lane mask, the centres and the centre's strong and score.
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "Veslam_nms_lanes.h"
#include "tests/rtl/lanes.h"
#include "feature/nms.h"
#include "sim/sim_ctrl.h"
#include "stream.h"
#include "support/port_bits.h"

namespace {

using Model = Veslam_nms_lanes;
using eslam::test::port_bits;
constexpr uint32_t kCoordMask = (1u << 11) - 1;

struct Key {
  bool candidate = false, strong = false;
  int32_t score = 0;
};

struct KeyImage {
  int width = 0, height = 0;
  std::vector<Key> keys;
  const Key& at(int x, int y) const { return keys[static_cast<size_t>(y) * width + x]; }
};

KeyImage random_keys(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  KeyImage img{w, h, std::vector<Key>(static_cast<size_t>(w) * h)};
  for (Key& k : img.keys) {
    k.candidate = rng() % 5 < 2;
    k.strong = rng() % 2 == 0;
    const uint32_t kind = rng() % 16;
    if (kind == 0) {
      k.score = std::numeric_limits<int32_t>::min();
    } else if (kind == 1) {
      k.score = std::numeric_limits<int32_t>::max();
    } else if (kind < 4) {
      k.score = static_cast<int32_t>(rng());
    } else {
      k.score = static_cast<int32_t>(rng() % 7) - 3;  // ties
    }
  }
  return img;
}

// Bits [pos, pos + width) of a Verilator wide signal set to `value`.
template <size_t N>
void set_bits(VlWide<N>& w, int pos, int width, uint64_t value) {
  for (int i = 0; i < width; ++i) {
    const int b = pos + i;
    const uint32_t bit = 1u << (b % 32);
    if ((value >> i) & 1u) {
      w[b / 32] |= bit;
    } else {
      w[b / 32] &= ~bit;
    }
  }
}

void run_frame(eslam::sim::SimCtrl<Model>& sim, const KeyImage& img, uint32_t seed,
               double p_valid, double p_ready) {
  auto& top = sim.top();
  const int beats = (img.width + kLanes - 1) / kLanes;
  std::vector<eslam::Corner> corners;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y).candidate) corners.push_back({x, y, img.at(x, y).score, img.at(x, y).strong});
  std::set<std::pair<int, int>> survivors;
  for (const eslam::Corner& c : eslam::suppress_non_maxima(corners, img.width, img.height, 1))
    survivors.insert({c.x, c.y});

  struct Expected {
    int b, y;
  };
  std::deque<Expected> expected;
  for (int y = 2; y < img.height; ++y)
    for (int b = 0; b < beats; ++b)
      if (b * kLanes + kLanes - 1 >= 2) expected.push_back({b, y});
  const size_t total = expected.size();
  size_t lanes_seen = 0, survivors_seen = 0;
  int mismatches = 0;

  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  stream.feed(static_cast<size_t>(beats) * img.height, [&](size_t i) {
    const int b = static_cast<int>(i % beats), y = static_cast<int>(i / beats);
    for (int k = 0; k < kLanes; ++k) {
      const int x = b * kLanes + k;
      // Padding past the row's end: a strong candidate of the highest score,
      // which would suppress its neighbours if it were ever read.
      const Key key = x < img.width ? img.at(x, y) : Key{true, true, 0x7FFFFFFF};
      const uint64_t bits = (uint64_t{key.candidate} << 33) | (uint64_t{key.strong} << 32) |
                            static_cast<uint32_t>(key.score);
      set_bits(top.in_keys_i, 34 * k, 34, bits);
    }
  });
  stream.take([&](size_t) {
    ASSERT_FALSE(expected.empty()) << "extra beat";
    const Expected e = expected.front();
    expected.pop_front();
    const int x0 = e.b * kLanes - 1, cy = e.y - 1;
    bool ok = top.x_o == (static_cast<uint32_t>(x0) & kCoordMask) && top.y_o == cy;
    for (int k = 0; k < kLanes && ok; ++k) {
      const int x = x0 + k;
      const bool inside = x >= 1 && x <= img.width - 2;
      ok = ((top.valid_o >> k) & 1u) == (inside ? 1u : 0u);
      if (!inside || !ok) continue;
      ++lanes_seen;
      const bool survive = survivors.count({x, cy}) != 0;
      survivors_seen += survive ? 1 : 0;
      const Key& key = img.at(x, cy);
      ok = (((top.survive_o >> k) & 1u) != 0) == survive &&
           (((top.strong_o >> k) & 1u) != 0) == key.strong &&
           static_cast<int32_t>(port_bits(top.score_o, 32 * k, 32)) == key.score;
    }
    if (!ok && ++mismatches <= 5)
      ADD_FAILURE() << "beat " << e.b << " of row " << e.y << " wrong (width " << img.width
                    << ", seed " << seed << "): x " << top.x_o << ", y " << top.y_o
                    << ", valid 0x" << std::hex << int{top.valid_o} << ", survive 0x"
                    << int{top.survive_o} << std::dec;
  });
  eslam::test::run_raster_frame(sim, stream, img.width, static_cast<size_t>(beats) * img.height,
                                total);
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(lanes_seen, static_cast<size_t>(img.width - 2) * (img.height - 2));
  EXPECT_EQ(survivors_seen, survivors.size());
  EXPECT_GT(survivors.size(), 0u);
}

TEST(NmsLanesRtl, FullRate) {
  eslam::sim::SimCtrl<Model> sim;
  eslam::test::reset_idle(sim);
  run_frame(sim, random_keys(64, 12, 1), 1, 1.0, 1.0);
}

TEST(NmsLanesRtl, TiesAndExtremesUnderStallsAtEveryWidthRemainder) {
  eslam::sim::SimCtrl<Model> sim;
  eslam::test::reset_idle(sim);
  uint32_t seed = 2;
  for (int w : {12, 13, 14, 15, 61, 370, 1272}) {
    run_frame(sim, random_keys(w, w > 100 ? 6 : 17, seed), seed, 0.7, 0.6);
    ++seed;
  }
}

}  // namespace
