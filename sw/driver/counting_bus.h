// CountingBus: a Bus that passes every access on to another and counts the
// register reads and writes: the register accesses a frame that `eslam run`
// reports for the simulated and the board back end alike (Accelerator counts
// through one). Reads inside wait_until (a wait's status polls: as many as
// the bus polls, a simulated bus every few cycles, a board's UIO wait once
// per interrupt) are counted apart, as polls.
#pragma once

#include <cstdint>
#include <functional>

#include "driver/bus.h"

namespace eslam::driver {

class CountingBus final : public Bus {
 public:
  explicit CountingBus(Bus& inner) : inner_(inner) {}

  uint32_t read32(uint32_t offset) override {
    ++(waiting_ ? polls_ : reads_);
    return inner_.read32(offset);
  }
  void write32(uint32_t offset, uint32_t value) override {
    ++writes_;
    inner_.write32(offset, value);
  }
  bool wait_until(const std::function<bool()>& done, const WaitBudget& budget) override {
    waiting_ = true;
    try {
      const bool ok = inner_.wait_until(done, budget);
      waiting_ = false;
      return ok;
    } catch (...) {
      waiting_ = false;
      throw;
    }
  }

  uint64_t reads() const { return reads_; }    // outside waits
  uint64_t writes() const { return writes_; }
  uint64_t polls() const { return polls_; }    // reads inside waits

 private:
  Bus& inner_;
  bool waiting_ = false;
  uint64_t reads_ = 0, writes_ = 0, polls_ = 0;
};

}  // namespace eslam::driver
