// DmaMemory: the u-dma-buf as the driver's DeviceMemory (driver/device_memory.h):
// the CPU reads and writes it at the accelerator's bus addresses (the buffer's
// physical address plus the offset), and the cache syncs go to DmaBuffer's
// sync_for_device / sync_for_cpu (no-ops when uncached). A range outside the
// buffer throws, naming it and the buffer. Header-only so the driver tests
// (tests/driver) check it against a fake device.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "driver/device_memory.h"
#include "driver/dma_buffer.h"
#include "driver/hex.h"

namespace eslam::board {

class DmaMemory : public driver::DeviceMemory {
 public:
  explicit DmaMemory(driver::DmaBuffer& dma) : dma_(dma) {}

  void write(uint32_t addr, const uint8_t* data, size_t n) override {
    std::memcpy(dma_.data() + offset(addr, n), data, n);
  }
  void read(uint32_t addr, uint8_t* out, size_t n) override {
    std::memcpy(out, dma_.data() + offset(addr, n), n);
  }
  void to_device(uint32_t addr, size_t n) override { dma_.sync_for_device(offset(addr, n), n); }
  void to_cpu(uint32_t addr, size_t n) override { dma_.sync_for_cpu(offset(addr, n), n); }

 private:
  size_t offset(uint32_t addr, size_t n) const {
    const uint64_t first = dma_.bus_addr();
    if (addr < first || addr - first + uint64_t{n} > dma_.size())
      throw std::runtime_error("the bus address range " + driver::hex(addr) + " + " +
                               std::to_string(n) + " bytes lies outside the u-dma-buf buffer at " +
                               driver::hex(dma_.bus_addr()) + " (" + std::to_string(dma_.size()) +
                               " bytes)");
    return static_cast<size_t>(addr - first);
  }

  driver::DmaBuffer& dma_;
};

}  // namespace eslam::board
