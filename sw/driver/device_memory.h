// DeviceMemory: the buffers the accelerator reads and writes, as the CPU sees
// them: bytes at the bus addresses the accelerator's AXI masters use. The
// board's u-dma-buf (sw/board, with cache syncs) and the simulator's AXI memory
// model (sim/rtl_accelerator) each provide one, so a single record and config
// path (frame_session.h) serves both front ends.
#pragma once

#include <cstddef>
#include <cstdint>

namespace eslam::driver {

class DeviceMemory {
 public:
  virtual ~DeviceMemory() = default;

  // CPU access to [addr, addr + n). Throw std::runtime_error naming the range
  // when it lies outside the memory.
  virtual void write(uint32_t addr, const uint8_t* data, size_t n) = 0;
  virtual void read(uint32_t addr, uint8_t* out, size_t n) = 0;

  // Cache maintenance around a device run: CPU writes in the range reach the
  // device (to_device), device writes in it reach the CPU (to_cpu). Memory
  // without a CPU cache in between does nothing.
  virtual void to_device(uint32_t /*addr*/, size_t /*n*/) {}
  virtual void to_cpu(uint32_t /*addr*/, size_t /*n*/) {}
};

}  // namespace eslam::driver
