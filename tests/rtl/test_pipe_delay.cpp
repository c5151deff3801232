// verilator-params: -GWidth=16 -GStages=3
// eslam_pipe_delay: data and bubbles delayed by Stages, held under stalls, in
// order, against a reference of the same global-stall rule.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <optional>
#include <random>
#include <string>

#include "Veslam_pipe_delay.h"
#include "sim/sim_ctrl.h"
#include "support/shell.h"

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
// zero without $ESLAM_RAND_RESET, a value that depends on the seed with it.
// The k-th model of a process uses seed + k, so models in one process differ
// and a whole process replays with the same seed.
uint32_t initial_data() {
  eslam::sim::SimCtrl<Veslam_pipe_delay> sim;
  // The last data stage (out_data_o) and the data input, 32 bits in all.
  const uint32_t v = uint32_t{sim.top().out_data_o} | uint32_t{sim.top().in_data_i} << 16;
  sim.reset();
  EXPECT_EQ(sim.top().out_valid_o, 0) << "valid is reset";
  return v;
}

// Run by the test below in a child process: prints the initial data of three
// models made one after another.
TEST(PipeDelayRtl, DISABLED_PrintInitialState) {
  const uint32_t a = initial_data(), b = initial_data(), c = initial_data();
  std::printf("initial: %08x %08x %08x\n", a, b, c);
}

// This binary, under `seed` (or none), printing its three initial states.
std::string initial_states(const char* seed) {
  const std::string env = seed ? std::string("ESLAM_RAND_RESET=") + seed : "-u ESLAM_RAND_RESET";
  const eslam::test::ScriptRun r = eslam::test::run_shell(
      "env " + env + " /proc/" + std::to_string(::getpid()) +
      "/exe --gtest_also_run_disabled_tests --gtest_filter=PipeDelayRtl.DISABLED_PrintInitialState");
  EXPECT_EQ(r.status, 0) << r.out;
  const size_t at = r.out.find("initial: ");
  EXPECT_NE(at, std::string::npos) << r.out;
  return at == std::string::npos ? "" : r.out.substr(at + 9, 26);
}

TEST(PipeDelayRtl, RandomInitialStateFollowsTheSeed) {
  const std::string none = initial_states(nullptr), s1 = initial_states("1"),
                    s2 = initial_states("2"), s1_again = initial_states("1");
  std::printf("no seed: %s\nseed 1:  %s\nseed 2:  %s\n", none.c_str(), s1.c_str(), s2.c_str());
  EXPECT_EQ(none, "00000000 00000000 00000000");
  EXPECT_EQ(s1_again, s1) << "the same seed gives the same start";
  EXPECT_NE(s1, s2);
  // Three models of one process start from three states.
  ASSERT_EQ(s1.size(), 26u);
  EXPECT_NE(s1.substr(0, 8), "00000000");
  EXPECT_NE(s1.substr(0, 8), s1.substr(9, 8));
  EXPECT_NE(s1.substr(9, 8), s1.substr(18, 8));
  // Seed 2's first model is seed 1's second.
  EXPECT_EQ(s2.substr(0, 8), s1.substr(9, 8));
}

}  // namespace
