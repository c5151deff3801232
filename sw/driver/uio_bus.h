// UioBus: the driver's Bus on the board. The accelerator's register window
// (2^kRegAddrBits bytes, 0x43C00000 in the ZC706 design, docs/fpga.md) is
// mapped into this process either through UIO (the device-tree node of
// fpga/devicetree/eslam-overlay.dtsi under uio_pdrv_genirq: /dev/uioN, found
// by its name in /sys/class/uio/uio*/name, map 0) or through /dev/mem at a
// physical address. wait_until sleeps on the UIO interrupt (IRQ_F2P[0]):
// re-enable by writing 1 to /dev/uioN, poll() with a timeout, read the event
// count, check done() again. Without UIO it polls every poll_interval. It
// never writes IRQ_ENABLE: which sources may interrupt a wait is the
// driver's choice (driver/accelerator.h enables only those that end it).
//
// Offsets that are not registers of the generated map (sw/common/tables.h) or
// not 32-bit aligned throw before any access: on Zynq an AXI SLVERR is a
// SIGBUS, not an answer. The sysfs and /dev roots are options so tests can
// point them at a temporary directory (a regular file maps like a device).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "driver/bus.h"

namespace eslam::driver {

struct UioBusOptions {
  enum class Mapping { kUio, kDevMem };
  Mapping mapping = Mapping::kUio;

  // UIO: the device whose /sys/class/uio/uioN/name reads `name`.
  std::string name = "eslam";
  std::string sysfs_root = "/sys/class/uio";
  std::string dev_root = "/dev";

  // /dev/mem: the register window's physical address (page aligned).
  uint64_t phys_base = 0x43C00000;
  std::string mem_path = "/dev/mem";

  // Longest sleep between two done() calls: the poll() timeout with UIO (a
  // missed or disabled interrupt costs at most this), the polling period
  // with /dev/mem.
  std::chrono::microseconds poll_interval{1000};
};

class UioBus final : public Bus {
 public:
  // Opens and maps the device; throws std::runtime_error naming the missing
  // device or file and the fix.
  explicit UioBus(const UioBusOptions& options = {});
  ~UioBus() override;
  UioBus(const UioBus&) = delete;
  UioBus& operator=(const UioBus&) = delete;

  uint32_t read32(uint32_t offset) override;
  void write32(uint32_t offset, uint32_t value) override;
  // Uses budget.time (wall clock); budget.cycles is the simulator's.
  bool wait_until(const std::function<bool()>& done, const WaitBudget& budget) override;

  // What was opened, e.g. "/dev/uio0 (UIO 'eslam', map 0, 4096 bytes)".
  const std::string& description() const { return description_; }

 private:
  void open_uio();
  void open_dev_mem();
  volatile uint32_t* reg(uint32_t offset, const char* op) const;
  void wait_for_interrupt(std::chrono::milliseconds timeout);

  UioBusOptions options_;
  int fd_ = -1;  // /dev/uioN (mapping and interrupt) or /dev/mem
  bool has_irq_ = false;
  void* map_ = nullptr;
  size_t map_size_ = 0;
  std::string description_;
};

}  // namespace eslam::driver
