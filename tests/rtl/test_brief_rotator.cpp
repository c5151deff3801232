// eslam_brief_rotator against rotate_descriptor (docs/spec.md, 7), under
// random input gaps and output stalls, for every orientation bin.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "Veslam_brief_rotator.h"
#include "feature/descriptor.h"
#include "sim/sim_ctrl.h"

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
  std::mt19937 rng(seed);
  std::bernoulli_distribution valid_coin(p_valid), ready_coin(p_ready);
  std::deque<Descriptor> expected;
  int sent = 0, checked = 0;
  bool have = false;
  Item cur{};
  bool prev_stalled = false;
  Descriptor prev_out{};

  sim.on_sample([&] {
    // Output side: check what is handed over on this edge.
    if (top.out_valid_o) {
      const Descriptor out = get_desc(top.out_desc_o);
      if (prev_stalled) {
        EXPECT_EQ(out, prev_out) << "output changed while stalled, seed " << seed;
      }
      if (top.out_ready_i) {
        EXPECT_FALSE(expected.empty()) << "unexpected output, seed " << seed;
        if (!expected.empty()) {
          EXPECT_EQ(out, expected.front()) << "record " << checked << ", seed " << seed;
          expected.pop_front();
          ++checked;
        }
      }
      prev_stalled = !top.out_ready_i;
      prev_out = out;
    } else {
      prev_stalled = false;
    }
    // Input side: an accepted item leaves; a held item stays (valid never drops).
    if (top.in_valid_i && top.in_ready_o) {
      expected.push_back(eslam::rotate_descriptor(cur.raw, cur.bin));
      have = false;
      ++sent;
    }
  });

  // Idle handshakes through reset: every input starts random under
  // ESLAM_RAND_RESET (sim/sim_ctrl.h), and no transfer happens in reset.
  top.in_valid_i = 0;
  top.out_ready_i = 0;
  sim.reset();
  while (checked < n) {
    // Drive the inputs for the next edge (after the previous one settled).
    if (!have && sent < n && valid_coin(rng)) {
      for (auto& b : cur.raw) b = static_cast<uint8_t>(rng());
      cur.bin = (sent < 32) ? sent : static_cast<int>(rng() % 32);
      have = true;
    }
    top.in_valid_i = have;
    put_desc(top.in_desc_i, cur.raw);
    top.in_bin_i = static_cast<uint8_t>(cur.bin);
    top.out_ready_i = ready_coin(rng);
    sim.tick();
    if (sim.cycle() > 200u * static_cast<unsigned>(n) + 1000u) {
      ADD_FAILURE() << "hang, seed " << seed;
      break;
    }
  }
  EXPECT_TRUE(expected.empty());
  return checked;
}

TEST(BriefRotatorRtl, FullThroughputNoStalls) { EXPECT_EQ(run(1, 1.0, 1.0, 500), 500); }

TEST(BriefRotatorRtl, RandomGapsAndStalls) {
  for (uint32_t seed : {2u, 3u, 4u}) EXPECT_EQ(run(seed, 0.6, 0.5, 400), 400) << "seed " << seed;
}

TEST(BriefRotatorRtl, LongStalls) { EXPECT_EQ(run(5, 1.0, 0.1, 200), 200); }

}  // namespace
