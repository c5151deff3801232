// SimCtrl: owns time for one verilated model: the clock, the reset (length in
// cycles) and a cycle timeout. Parts of the harness (memory models, checkers,
// drivers) hook in at two points of every cycle:
//   on_sample(): before the rising edge, after the inputs settled: sees exactly
//                the values the flops are about to sample (which handshakes
//                complete on this edge);
//   on_drive():  after the rising edge: sets the inputs for the next cycle, as
//                a registered driver would.
// Code that calls tick() may also set inputs between ticks (a drive).
//
// The model must have ports clk_i and rst_ni.
//
// Initial state: every variable starts at zero, unless $ESLAM_RAND_RESET holds
// a seed (1 to 999999999): then Verilator gives every variable without a
// reset a random initial value from that seed (randReset(2)), so a flop that
// matters and is never reset shows up as a test failure. The k-th model a
// process makes uses seed + k, so a failure replays with the same seed and the
// same test selection (--gtest_filter). ctest runs the RTL tests under a few
// seeds (tests/rtl/CMakeLists.txt).
#pragma once

#include <verilated.h>

#include <cstdint>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace eslam::sim {

template <typename Model>
class SimCtrl {
 public:
  // trace: allow waveform tracing (the model must be verilated with
  // --trace-fst; see on_edge() for where a trace file dumps).
  explicit SimCtrl(const std::string& name = "top", bool trace = false)
      : context_(std::make_unique<VerilatedContext>()) {
    if (const auto seed = rand_reset_seed()) {
      // Each model of the process (of this type) from its own seed: seed,
      // seed + 1, ..., never 0 (Verilator would pick one itself). With one
      // seed for all, every test of a binary would start from the same state
      // and a one-bit flop would be caught by about half the seeds.
      static unsigned models_made = 0;
      context_->randReset(2);
      context_->randSeed(static_cast<int>(1 + (*seed - 1 + models_made++) % 999999999u));
    } else {
      context_->randReset(0);
    }
    if (trace) context_->traceEverOn(true);
    model_ = std::make_unique<Model>(context_.get(), name.c_str());
    model_->clk_i = 0;
    model_->rst_ni = 1;
    model_->eval();
  }
  ~SimCtrl() { model_->final(); }
  SimCtrl(const SimCtrl&) = delete;
  SimCtrl& operator=(const SimCtrl&) = delete;

  Model& top() { return *model_; }
  uint64_t cycle() const { return cycle_; }

  void on_sample(std::function<void()> hook) { sample_.push_back(std::move(hook)); }
  // After each clock edge settled, with the time in half cycles (a trace dump).
  void on_edge(std::function<void(uint64_t)> hook) { edge_.push_back(std::move(hook)); }
  void on_drive(std::function<void()> hook) { drive_.push_back(std::move(hook)); }

  // rst_ni low for `cycles` clock cycles, then high.
  void reset(int cycles = 4) {
    model_->rst_ni = 0;
    model_->eval();
    for (int i = 0; i < cycles; ++i) tick();
    model_->rst_ni = 1;
    model_->eval();
  }

  // One full clock cycle: settle, sample, rising edge, drive, falling edge.
  void tick() {
    model_->eval();
    for (auto& h : sample_) h();
    model_->clk_i = 1;
    model_->eval();
    for (auto& h : edge_) h(2 * cycle_ + 1);
    for (auto& h : drive_) h();
    model_->clk_i = 0;
    model_->eval();
    for (auto& h : edge_) h(2 * cycle_ + 2);
    ++cycle_;
    if (timeout_ && cycle_ > timeout_)
      throw std::runtime_error("simulation timed out after " + std::to_string(timeout_) + " cycles");
  }

  // Runs until done() is true; throws after `max_cycles` (a hang).
  void run_until(const std::function<bool()>& done, uint64_t max_cycles) {
    for (uint64_t i = 0; i < max_cycles; ++i) {
      if (done()) return;
      tick();
    }
    if (!done())
      throw std::runtime_error("condition not reached within " + std::to_string(max_cycles) +
                               " cycles (hang?)");
  }

  void set_timeout(uint64_t cycles) { timeout_ = cycles; }

  // The seed in $ESLAM_RAND_RESET, or none when it is unset or empty.
  static std::optional<unsigned> rand_reset_seed() {
    const char* v = std::getenv("ESLAM_RAND_RESET");
    if (v == nullptr || *v == '\0') return std::nullopt;
    const std::string text = v;
    // 0 would make Verilator pick a seed of its own: a failure could not be rerun.
    if (text.find_first_not_of("0123456789") != std::string::npos || text.size() > 9 ||
        std::stoul(text) == 0)
      throw std::runtime_error("ESLAM_RAND_RESET must be a seed from 1 to 999999999, not '" + text +
                               "'");
    return static_cast<unsigned>(std::stoul(text));
  }

 private:
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Model> model_;
  std::vector<std::function<void()>> sample_;
  std::vector<std::function<void()>> drive_;
  std::vector<std::function<void(uint64_t)>> edge_;
  uint64_t cycle_ = 0;
  uint64_t timeout_ = 0;
};

}  // namespace eslam::sim
