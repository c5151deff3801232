// Bus: 32-bit register access to the accelerator's AXI4-Lite slave, at byte
// offsets from its base. Implementations: SimBus (sim/axi_lite_master.h, a
// verilated model through an AXI4-Lite master), fakes in tests/driver, and
// UioBus (uio_bus.h, the board's mapped registers and UIO interrupt).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

namespace eslam::driver {

// How long Bus::wait_until may wait. A simulated bus counts clock cycles, a
// real one wall-clock time; each uses its own field.
struct WaitBudget {
  uint64_t cycles = 200'000'000;         // simulated clock cycles
  std::chrono::milliseconds time{2000};  // wall-clock time on hardware
};

class Bus {
 public:
  virtual ~Bus() = default;

  // Throw std::runtime_error naming the offset on a bus error (SLVERR,
  // DECERR, no answer).
  virtual uint32_t read32(uint32_t offset) = 0;
  virtual void write32(uint32_t offset, uint32_t value) = 0;

  // Calls done() until it returns true, letting time pass between calls (a
  // simulated bus runs the clock, a real one sleeps or polls, or sleeps on
  // the interrupt). Returns false when the budget ran out first; exceptions
  // from done() propagate. It accesses no register itself: which interrupt
  // sources may wake it is the caller's (Accelerator sets IRQ_ENABLE).
  virtual bool wait_until(const std::function<bool()>& done, const WaitBudget& budget) = 0;
};

}  // namespace eslam::driver
