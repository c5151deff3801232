// eslam_level0_pos against eslam::level0_index (sw/feature/pyramid.h, the
// golden model's level-0 position of docs/spec.md 9.1): every level, the
// corners of the 16-bit range and random positions, back to back and with
// gaps, in order with their tags and the documented latency; busy_o while a
// position is in flight.
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "Veslam_level0_pos.h"
#include "feature/pyramid.h"
#include "sim/sim_ctrl.h"

namespace {

struct Pos {
  uint32_t x, y, level, tag;
};

TEST(Level0PosRtl, EqualsTheGoldenModelInOrderWithLatencySeven) {
  for (uint32_t seed : {1u, 2u}) {
    eslam::sim::SimCtrl<Veslam_level0_pos> sim;
    auto& t = sim.top();
    t.in_valid_i = 0;
    sim.reset();
    std::mt19937 rng(seed);
    std::vector<Pos> in;
    for (uint32_t level = 0; level < 4; ++level)
      for (uint32_t v : {0u, 1u, 4u, 5u, 6u, 639u, 1279u, 32767u, 65534u, 65535u})
        in.push_back({v, 65535u - v, level, static_cast<uint32_t>(in.size())});
    while (in.size() < 3000)
      in.push_back({rng() & 0xFFFFu, rng() % 1300u, rng() % 4u, static_cast<uint32_t>(in.size())});
    std::bernoulli_distribution gap(seed == 1 ? 0.0 : 0.4);
    std::deque<std::pair<Pos, uint64_t>> flight;  // sent, with the cycle it entered
    size_t sent = 0, got = 0;
    while (got < in.size()) {
      const bool valid = sent < in.size() && !gap(rng);
      t.in_valid_i = valid;
      if (valid) {
        t.x_i = in[sent].x;
        t.y_i = in[sent].y;
        t.level_i = in[sent].level;
        t.tag_i = in[sent].tag & 0x3FF;
      }
      t.eval();
      EXPECT_EQ(t.busy_o != 0, !flight.empty()) << "cycle " << sim.cycle();
      if (t.out_valid_o) {
        ASSERT_FALSE(flight.empty());
        const auto [p, when] = flight.front();
        flight.pop_front();
        EXPECT_EQ(sim.cycle() - when, 7u) << "latency";
        const int level = static_cast<int>(p.level);
        EXPECT_EQ(t.x0_o, static_cast<uint32_t>(eslam::level0_index(static_cast<int>(p.x), level)))
            << "x " << p.x << " level " << level;
        EXPECT_EQ(t.y0_o, static_cast<uint32_t>(eslam::level0_index(static_cast<int>(p.y), level)))
            << "y " << p.y << " level " << level;
        EXPECT_EQ(t.level_o, p.level);
        EXPECT_EQ(t.tag_o, p.tag & 0x3FF);
        ++got;
      }
      if (valid) flight.push_back({in[sent++], sim.cycle()});
      sim.tick();
      ASSERT_LT(sim.cycle(), 20000u) << "hang, seed " << seed;
    }
    t.in_valid_i = 0;
    t.eval();
    EXPECT_EQ(t.busy_o, 0);
  }
}

}  // namespace
