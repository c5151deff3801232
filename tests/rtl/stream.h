// Stream: the valid/ready loop of the RTL unit tests. It feeds one input of a
// verilated model a sequence of beats with seeded random gaps (valid low),
// takes the beats of one output with seeded random stalls (ready low), counts
// the handshakes on the edge that samples them and fails at a cycle limit (a
// hang). The test keeps what is its own: the payload pins, the model, the
// comparison.
//
// Each cycle, as a registered driver would (between two ticks, after the last
// edge settled):
//   - input: when no beat is on the bus and one is left, a coin (p_valid) puts
//     beat i on it: put(i) sets its payload pins once and they hold it;
//     in_valid then stays high, the payload unchanged, until the edge that
//     accepts it (AXI: valid never waits for ready nor drops before the
//     handshake). With hold_valid off, valid is a fresh coin every cycle and
//     may drop (a port that allows it, e.g. a FIFO's push).
//   - output: out_ready is a coin (p_ready), whether out_valid is high or not.
// Then the inputs settle (eval) and the pins are sampled as the flops are
// about to see them: output first, taken(k) on valid && ready, then input,
// accepted(i) on valid && ready; then SimCtrl::tick(), whose on_sample hooks
// see the same values after these.
// Stream samples before tick() rather than through on_sample() because a
// SimCtrl keeps its hooks for life and tests run one Stream per frame on one
// model.
//
// One generator, from the seed, draws per cycle: the valid coin (only when it
// is tossed, as above), what put() draws from rng(), then the ready coin. A
// seed replays the same stimulus; every failure names it.
//
// The pins are idle (in_valid and out_ready low) from construction, so a
// reset that follows transfers nothing: every input starts random under
// ESLAM_RAND_RESET (sim/sim_ctrl.h).
#pragma once

#include <gtest/gtest.h>
#include <verilated.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <utility>

#include "sim/sim_ctrl.h"

namespace eslam::test {

// The handshake pins of one input and one output stream of a model.
struct StreamPins {
  CData& in_valid;
  const CData& in_ready;
  const CData& out_valid;
  CData& out_ready;
};

struct StreamOptions {
  double p_valid = 1.0;  // chance a waiting beat goes on the bus in a cycle (1 - gap rate)
  double p_ready = 1.0;  // chance out_ready is high in a cycle (1 - stall rate)
  uint32_t seed = 1;
  bool hold_valid = true;  // false: valid a fresh coin every cycle, may drop unaccepted
};

template <typename Model>
class Stream {
 public:
  // Beat or output index.
  using Beat = std::function<void(size_t)>;

  // On the pins in_valid_i, in_ready_o, out_valid_o, out_ready_i.
  Stream(sim::SimCtrl<Model>& sim, StreamOptions options)
      : Stream(sim,
               {sim.top().in_valid_i, sim.top().in_ready_o, sim.top().out_valid_o,
                sim.top().out_ready_i},
               options) {}
  Stream(sim::SimCtrl<Model>& sim, StreamPins pins, StreamOptions options)
      : sim_(sim), pins_(pins), options_(options), rng_(options.seed) {
    set_rates(options.p_valid, options.p_ready);
    pins_.in_valid = 0;
    pins_.out_ready = 0;
  }
  Stream(const Stream&) = delete;
  Stream& operator=(const Stream&) = delete;

  // Input beats 0 .. n-1: put(i) sets beat i's payload pins when it goes on
  // the bus (with hold_valid off: in every cycle it is offered); accepted(i),
  // if given, runs on the edge that accepts it.
  Stream& feed(size_t n, Beat put, Beat accepted = {}) {
    beats_ = n;
    put_ = std::move(put);
    accepted_ = std::move(accepted);
    return *this;
  }
  // taken(k) runs on the edge that hands output beat k over, pins as sampled.
  Stream& take(Beat taken) {
    taken_ = std::move(taken);
    return *this;
  }

  // Cycles until done() holds (asked before each cycle). Fails when a tick
  // leaves sim.cycle() at cycle_limit (cycles since the model was made, reset
  // included): a hang; and, in a test without one so far, at a fatal failure
  // (ASSERT_*) in a callback or an on_sample hook, which stops the run as an
  // ASSERT in a loop of the test would.
  [[nodiscard]] ::testing::AssertionResult run_until(const std::function<bool()>& done,
                                                     uint64_t cycle_limit) {
    const bool fatal_before = ::testing::Test::HasFatalFailure();
    while (!done()) {
      drive();
      sim_.top().eval();
      sample();
      sim_.tick();
      if (!fatal_before && ::testing::Test::HasFatalFailure())
        return ::testing::AssertionFailure()
               << "stopped at cycle " << sim_.cycle() << ", " << state();
      if (sim_.cycle() >= cycle_limit)
        return ::testing::AssertionFailure()
               << "hang: cycle limit " << cycle_limit << " reached, " << state();
    }
    return ::testing::AssertionSuccess();
  }
  // Cycles until `outputs` output beats are taken.
  [[nodiscard]] ::testing::AssertionResult run(size_t outputs, uint64_t cycle_limit) {
    return run_until([&] { return outs_ >= outputs; }, cycle_limit);
  }

  size_t sent() const { return sent_; }   // input beats accepted
  size_t taken() const { return outs_; }  // output beats taken
  // The generator behind the coins, for payloads that put() draws.
  std::mt19937& rng() { return rng_; }
  // Gap and stall rates from the next cycle on; the generator goes on.
  void set_rates(double p_valid, double p_ready) {
    valid_coin_ = std::bernoulli_distribution(p_valid);
    ready_coin_ = std::bernoulli_distribution(p_ready);
  }

 private:
  void drive() {
    if (options_.hold_valid) {
      if (!on_bus_ && sent_ < beats_ && valid_coin_(rng_)) {
        on_bus_ = true;
        put_(sent_);
      }
    } else {
      on_bus_ = sent_ < beats_ && valid_coin_(rng_);
      if (on_bus_) put_(sent_);
    }
    pins_.in_valid = on_bus_;
    pins_.out_ready = ready_coin_(rng_);
  }

  void sample() {
    if (pins_.out_valid && pins_.out_ready) {
      if (taken_) taken_(outs_);
      ++outs_;
    }
    if (pins_.in_valid && pins_.in_ready) {
      if (accepted_) accepted_(sent_);
      ++sent_;
      on_bus_ = false;
    }
  }

  std::string state() const {
    return std::to_string(sent_) + " of " + std::to_string(beats_) + " beats in, " +
           std::to_string(outs_) + " out, seed " + std::to_string(options_.seed);
  }

  sim::SimCtrl<Model>& sim_;
  StreamPins pins_;
  StreamOptions options_;
  std::mt19937 rng_;
  std::bernoulli_distribution valid_coin_, ready_coin_;
  size_t beats_ = 0, sent_ = 0, outs_ = 0;
  bool on_bus_ = false;
  Beat put_, accepted_, taken_;
};

// sim.reset() with in_valid_i and out_ready_i held low: for a model that
// runs one Stream after another (a frame each), all made after its reset.
template <typename Model>
void reset_idle(sim::SimCtrl<Model>& sim) {
  sim.top().in_valid_i = 0;
  sim.top().out_ready_i = 0;
  sim.reset();
}

// A frame of a model with the raster ports start_i / width_i (the window
// buffers): start_i for one cycle with width_i = width, then the stream runs
// (its feed and take set by the caller: `beats` inputs in all) until
// `outputs` outputs are taken, then at full rate until every input is in (the
// last rows complete no output), then idles a few cycles. Fails at 50 cycles
// an input (+1000, a hang) or on a count other than `outputs`.
template <typename Model>
void run_raster_frame(sim::SimCtrl<Model>& sim, Stream<Model>& stream, int width, size_t beats,
                      size_t outputs) {
  auto& top = sim.top();
  top.width_i = static_cast<uint16_t>(width);
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  const uint64_t limit = sim.cycle() + 50 * static_cast<uint64_t>(beats) + 1000;
  ASSERT_TRUE(stream.run(outputs, limit));
  stream.set_rates(1.0, 1.0);
  ASSERT_TRUE(stream.run_until([&] { return stream.sent() == beats; }, limit));
  top.in_valid_i = 0;
  for (int i = 0; i < 4; ++i) sim.tick();
  EXPECT_EQ(stream.taken(), outputs);
}

}  // namespace eslam::test
