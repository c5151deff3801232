// eslam_brief_rotator against rotate_descriptor (docs/spec.md, 7), under
// random input gaps and output stalls, for every orientation bin.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "Veslam_brief_rotator.h"
#include "feature/descriptor.h"
#include "sim/sim_ctrl.h"
#include "stream.h"

namespace {

using eslam::Descriptor;

void put_desc(VlWide<8>& port, const Descriptor& d) {
  for (int w = 0; w < 8; ++w)
    port[w] = uint32_t{d[4 * w]} | uint32_t{d[4 * w + 1]} << 8 | uint32_t{d[4 * w + 2]} << 16 |
              uint32_t{d[4 * w + 3]} << 24;
}

Descriptor get_desc(const VlWide<8>& port) {
  Descriptor d{};
  for (int i = 0; i < 32; ++i) d[i] = static_cast<uint8_t>(port[i / 4] >> (8 * (i % 4)));
  return d;
}

struct Item {
  Descriptor raw;
  int bin;
};

// Streams `n` random descriptors through the rotator; in_valid and out_ready
// are random with the given probabilities. Returns the number checked.
int run(uint32_t seed, double p_valid, double p_ready, int n) {
  eslam::sim::SimCtrl<Veslam_brief_rotator> sim;
  auto& top = sim.top();
  std::deque<Descriptor> expected;
  int checked = 0;
  Item cur{};
  bool prev_stalled = false;
  Descriptor prev_out{};

  eslam::test::Stream stream(sim, {p_valid, p_ready, seed});
  // Each item drawn as it goes on the bus, from the stream's generator.
  std::mt19937& rng = stream.rng();
  stream.feed(
      n,
      [&](size_t i) {
        for (auto& b : cur.raw) b = static_cast<uint8_t>(rng());
        cur.bin = (i < 32) ? static_cast<int>(i) : static_cast<int>(rng() % 32);
        put_desc(top.in_desc_i, cur.raw);
        top.in_bin_i = static_cast<uint8_t>(cur.bin);
      },
      [&](size_t) { expected.push_back(eslam::rotate_descriptor(cur.raw, cur.bin)); });
  stream.take([&](size_t) {
    EXPECT_FALSE(expected.empty()) << "unexpected output, seed " << seed;
    if (!expected.empty()) {
      EXPECT_EQ(get_desc(top.out_desc_o), expected.front())
          << "record " << checked << ", seed " << seed;
      expected.pop_front();
      ++checked;
    }
  });
  // The output holds while stalled.
  sim.on_sample([&] {
    if (top.out_valid_o) {
      const Descriptor out = get_desc(top.out_desc_o);
      if (prev_stalled) {
        EXPECT_EQ(out, prev_out) << "output changed while stalled, seed " << seed;
      }
      prev_stalled = !top.out_ready_i;
      prev_out = out;
    } else {
      prev_stalled = false;
    }
  });
  sim.reset();
  EXPECT_TRUE(
      stream.run_until([&] { return checked >= n; }, 200u * static_cast<unsigned>(n) + 1001u));
  EXPECT_TRUE(expected.empty());
  return checked;
}

TEST(BriefRotatorRtl, FullThroughputNoStalls) { EXPECT_EQ(run(1, 1.0, 1.0, 500), 500); }

TEST(BriefRotatorRtl, RandomGapsAndStalls) {
  for (uint32_t seed : {2u, 3u, 4u}) EXPECT_EQ(run(seed, 0.6, 0.5, 400), 400) << "seed " << seed;
}

TEST(BriefRotatorRtl, LongStalls) { EXPECT_EQ(run(5, 1.0, 0.1, 200), 200); }

}  // namespace
