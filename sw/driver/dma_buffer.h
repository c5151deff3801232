// DmaBuffer: a physically contiguous buffer the accelerator's AXI master can
// reach, from the u-dma-buf kernel module (/dev/udmabufN, its physical
// address and size in /sys/class/u-dma-buf/udmabufN/{phys_addr,size}),
// mapped into this process.
//
// Cache: cached (the default) needs sync_for_device() after the CPU writes
// what the accelerator reads (the image) and sync_for_cpu() before the CPU
// reads what it wrote (features, matches); both go through u-dma-buf's
// sync_offset/sync_size/sync_direction/sync_for_* files. Uncached (open with
// O_SYNC; u-dma-buf's sync_mode decides how) needs neither: slower CPU
// access, no flushes. The roots are options so tests can fake the device.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace eslam::driver {

struct DmaBufferOptions {
  std::string dev_root = "/dev";
  std::string sysfs_root = "/sys/class/u-dma-buf";
  bool cached = true;  // false: O_SYNC, no sync_* calls needed
};

class DmaBuffer {
 public:
  // Opens /dev/<name> and maps all of it: size() is the device's size from
  // sysfs, however large, so a larger buffer gives its user more room.
  // min_size is only what the caller cannot do without (0: anything). Throws
  // std::runtime_error when the device is absent, empty, smaller than
  // min_size (the message names both sizes and how to reload it larger), or
  // its physical range does not fit the accelerator's 32-bit bus.
  DmaBuffer(const std::string& name, size_t min_size, const DmaBufferOptions& options = {});
  ~DmaBuffer();
  DmaBuffer(const DmaBuffer&) = delete;
  DmaBuffer& operator=(const DmaBuffer&) = delete;

  uint8_t* data() { return static_cast<uint8_t*>(map_); }
  const uint8_t* data() const { return static_cast<const uint8_t*>(map_); }
  size_t size() const { return size_; }  // mapped bytes: the whole device
  // The address the accelerator uses for data()[0]; the whole buffer lies
  // below 4 GiB.
  uint32_t bus_addr() const { return static_cast<uint32_t>(phys_addr_); }
  uint64_t phys_addr() const { return phys_addr_; }

  // Cached buffers only (no-ops when uncached). Throws on an offset/size
  // outside the buffer or when the sysfs write fails.
  void sync_for_device(size_t offset, size_t size);  // CPU writes -> DDR
  void sync_for_cpu(size_t offset, size_t size);     // DDR -> CPU reads

 private:
  void sync(const char* what, size_t offset, size_t size);

  std::string name_;
  std::string sysfs_dir_;
  DmaBufferOptions options_;
  int fd_ = -1;
  void* map_ = nullptr;
  size_t size_ = 0;
  uint64_t phys_addr_ = 0;
};

}  // namespace eslam::driver
