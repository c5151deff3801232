// verilator-params: -GWidth=16 -GStages=3
// eslam_pipe_delay: data and bubbles delayed by Stages, held under stalls, in
// order, against a reference of the same global-stall rule.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <optional>
#include <random>
#include <string>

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

// The random-initial-state switch of sim/sim_ctrl.h: the data stages have no
// reset, so before any clock their value is whatever the model starts with:
// zero without $ESLAM_RAND_RESET, a value that depends on the seed with it,
// the same value again for the same seed.
uint32_t initial_data(const char* seed) {
  if (seed) {
    setenv("ESLAM_RAND_RESET", seed, 1);
  } else {
    unsetenv("ESLAM_RAND_RESET");
  }
  eslam::sim::SimCtrl<Veslam_pipe_delay> sim;
  // The last data stage (out_data_o) and the data input, 32 bits in all.
  const uint32_t v = uint32_t{sim.top().out_data_o} | uint32_t{sim.top().in_data_i} << 16;
  sim.reset();
  EXPECT_EQ(sim.top().out_valid_o, 0) << "valid is reset, seed " << (seed ? seed : "none");
  return v;
}

TEST(PipeDelayRtl, RandomInitialStateFollowsTheSeed) {
  const char* old = std::getenv("ESLAM_RAND_RESET");
  const std::optional<std::string> saved = old ? std::optional<std::string>(old) : std::nullopt;
  const uint32_t none = initial_data(nullptr);
  const uint32_t s1 = initial_data("1"), s2 = initial_data("2"), s3 = initial_data("3");
  const uint32_t s1_again = initial_data("1");
  if (saved) {
    setenv("ESLAM_RAND_RESET", saved->c_str(), 1);
  } else {
    unsetenv("ESLAM_RAND_RESET");
  }
  std::printf("initial {in_data_i, out_data_o}: no seed %08x, seed 1 %08x, 2 %08x, 3 %08x\n", none,
              s1, s2, s3);
  EXPECT_EQ(none, 0u);
  EXPECT_NE(s1, 0u);
  EXPECT_NE(s1, s2);
  EXPECT_NE(s2, s3);
  EXPECT_NE(s1, s3);
  EXPECT_EQ(s1_again, s1) << "the same seed gives the same start";
}

}  // namespace
