// verilator-params: -GWidth=16 -GDepth=16
// eslam_sync_fifo: order, capacity (Depth in memory + 1 in the output
// register), full/empty back-pressure, clear, under random push/pop patterns
// against a std::deque reference. test_sync_fifo__depth12.cpp runs the same
// with a depth that is not a power of two.
#include <gtest/gtest.h>

#ifndef ESLAM_FIFO_DEPTH
#define ESLAM_FIFO_DEPTH 16  // = -GDepth above
#endif

#include <algorithm>
#include <deque>

#include "Veslam_sync_fifo.h"
#include "sim/sim_ctrl.h"
#include "stream.h"

namespace {

void run(uint32_t seed, double p_push, double p_pop, int words) {
  eslam::sim::SimCtrl<Veslam_sync_fifo> sim;
  auto& top = sim.top();
  std::deque<uint16_t> model;
  int max_held = 0;
  top.clear_i = 0;
  // push_valid a fresh coin every cycle: it may drop unaccepted, which a FIFO allows.
  eslam::test::Stream stream(sim,
                             {top.push_valid_i, top.push_ready_o, top.pop_valid_o, top.pop_ready_i},
                             {p_push, p_pop, seed, false});
  stream.feed(
      words, [&](size_t i) { top.push_data_i = static_cast<uint16_t>(i * 7 + 3); },
      [&](size_t i) { model.push_back(static_cast<uint16_t>(i * 7 + 3)); });
  stream.take([&](size_t k) {
    ASSERT_FALSE(model.empty()) << "pop from an empty FIFO, seed " << seed;
    ASSERT_EQ(top.pop_data_o, model.front()) << "word " << k << ", seed " << seed;
    model.pop_front();
  });
  sim.on_sample([&] {
    max_held = std::max(max_held, static_cast<int>(model.size()));
    ASSERT_EQ(top.behind_o != 0, top.count_o != 0) << "seed " << seed;
    // The FIFO refuses a push only when it holds Depth words in its memory.
    if (top.push_valid_i && !top.push_ready_o) {
      ASSERT_GE(model.size(), size_t{ESLAM_FIFO_DEPTH}) << "seed " << seed;
    }
  });
  sim.reset();
  ASSERT_TRUE(stream.run(words, 100u * words + 100));
  EXPECT_TRUE(model.empty());
  if (p_pop < p_push) {
    EXPECT_GE(max_held, ESLAM_FIFO_DEPTH) << "never filled, seed " << seed;
  }
}

TEST(SyncFifoRtl, RandomTraffic) {
  run(1, 1.0, 1.0, 500);
  run(2, 0.9, 0.2, 500);  // fills up
  run(3, 0.2, 0.9, 500);  // runs empty
  run(4, 0.5, 0.5, 2000);
}

TEST(SyncFifoRtl, ClearEmptiesIt) {
  eslam::sim::SimCtrl<Veslam_sync_fifo> sim;
  auto& top = sim.top();
  top.clear_i = 0;
  top.pop_ready_i = 0;
  sim.reset();
  for (int i = 0; i < 5; ++i) {
    top.push_valid_i = 1;
    top.push_data_i = static_cast<uint16_t>(i);
    sim.tick();
  }
  top.push_valid_i = 0;
  sim.tick();
  sim.tick();
  EXPECT_TRUE(top.pop_valid_o);
  top.clear_i = 1;
  sim.tick();
  top.clear_i = 0;
  top.pop_ready_i = 1;
  for (int i = 0; i < 4; ++i) {
    sim.tick();
    EXPECT_FALSE(top.pop_valid_o);
  }
  EXPECT_EQ(top.count_o, 0);
}

}  // namespace
