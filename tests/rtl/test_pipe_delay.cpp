// verilator-params: -GWidth=16 -GStages=3
// eslam_pipe_delay: data and bubbles delayed by Stages, held under stalls, in
// order, against a reference of the same global-stall rule.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "Veslam_pipe_delay.h"
#include "sim/sim_ctrl.h"

namespace {

TEST(PipeDelayRtl, OrderLatencyAndStalls) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    eslam::sim::SimCtrl<Veslam_pipe_delay> sim;
    auto& top = sim.top();
    std::mt19937 rng(seed);
    std::bernoulli_distribution valid_coin(0.7), ready_coin(seed == 1 ? 1.0 : 0.5);
    sim.reset();
    // Reference: a 3-slot shift register that moves when its last slot is
    // empty or taken.
    std::deque<int> slots(3, -1);  // -1: bubble
    int sent = 0, got = 0;
    while (got < 300) {
      const bool valid = sent < 300 && valid_coin(rng);
      top.in_valid_i = valid;
      top.in_data_i = static_cast<uint16_t>(sent);
      top.out_ready_i = ready_coin(rng);
      top.eval();
      ASSERT_EQ(top.out_valid_o != 0, slots.back() >= 0) << "seed " << seed;
      if (top.out_valid_o) {
        ASSERT_EQ(top.out_data_o, slots.back()) << "seed " << seed;
      }
      const bool advance = slots.back() < 0 || top.out_ready_i;
      ASSERT_EQ(top.in_ready_o != 0, advance) << "seed " << seed;
      if (advance) {
        if (slots.back() >= 0) ++got;
        slots.pop_back();
        slots.push_front(valid ? sent : -1);
        if (valid) ++sent;
      }
      sim.tick();
      ASSERT_LT(sim.cycle(), 10000u) << "hang, seed " << seed;
    }
  }
}

}  // namespace
