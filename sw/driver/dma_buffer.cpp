#include "driver/dma_buffer.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "driver/hex.h"

namespace eslam::driver {

namespace {

// The first line of a sysfs attribute; throws naming the file when absent.
std::string read_attr(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line) || line.empty())
    throw std::runtime_error("no u-dma-buf device '" + name + "': cannot read " + path +
                             "; load the module (modprobe u-dma-buf udmabuf0=SIZE) or add the "
                             "u-dma-buf node of fpga/devicetree/eslam-overlay.dtsi, see "
                             "docs/fpga.md");
  return line;
}

// A u-dma-buf attribute is a number: hex (phys_addr, with or without 0x) or
// decimal (size).
uint64_t parse(const std::string& text, int base, const std::string& path) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, base);
  if (errno != 0 || end == text.c_str())
    throw std::runtime_error(path + " reads '" + text + "', not a number");
  return v;
}

void write_attr(const std::string& path, const std::string& value) {
  std::ofstream out(path);
  out << value;
  out.flush();
  if (!out)
    throw std::runtime_error("cannot write '" + value + "' to " + path +
                             "; is the u-dma-buf module loaded and the file writable (root)?");
}

}  // namespace

DmaBuffer::DmaBuffer(const std::string& name, size_t min_size, const DmaBufferOptions& options)
    : name_(name), sysfs_dir_(options.sysfs_root + "/" + name), options_(options) {
  const std::string phys_path = sysfs_dir_ + "/phys_addr";
  const std::string size_path = sysfs_dir_ + "/size";
  phys_addr_ = parse(read_attr(phys_path, name), 16, phys_path);
  const uint64_t device_size = parse(read_attr(size_path, name), 10, size_path);
  if (device_size < min_size)
    throw std::runtime_error("u-dma-buf device '" + name + "' holds " +
                             std::to_string(device_size) + " bytes, " + std::to_string(min_size) +
                             " are needed; reload it larger (modprobe u-dma-buf " + name + "=" +
                             std::to_string(min_size) +
                             ", or the size of its device-tree node) and check the CMA pool "
                             "(cma= on the kernel command line)");
  // The whole device, not just min_size: what lies behind the caller's
  // minimum is room it can use (FpgaFrontEnd's map descriptors).
  if (device_size == 0)
    throw std::runtime_error("u-dma-buf device '" + name + "' is empty (size 0)");
  if (device_size > SIZE_MAX)
    throw std::runtime_error("u-dma-buf device '" + name + "' holds " +
                             std::to_string(device_size) +
                             " bytes, more than this process can map");
  size_ = static_cast<size_t>(device_size);
  if (phys_addr_ + size_ > (uint64_t{1} << 32))
    throw std::runtime_error("u-dma-buf device '" + name + "' lies at " + hex(phys_addr_) + ".." +
                             hex(phys_addr_ + size_ - 1) +
                             ", beyond the accelerator's 32-bit address bus; place its CMA "
                             "region below 4 GiB");

  const std::string dev = options_.dev_root + "/" + name;
  fd_ = open(dev.c_str(), O_RDWR | O_CLOEXEC | (options_.cached ? 0 : O_SYNC));
  if (fd_ < 0)
    throw std::runtime_error("cannot open " + dev + " (u-dma-buf '" + name +
                             "'): " + std::strerror(errno) +
                             "; load the module or run as root, see docs/fpga.md");
  map_ = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
  if (map_ == MAP_FAILED) {
    map_ = nullptr;
    const std::string why = std::strerror(errno);
    close(fd_);
    fd_ = -1;
    throw std::runtime_error("cannot map " + std::to_string(size_) + " bytes of " + dev + ": " +
                             why);
  }
}

DmaBuffer::~DmaBuffer() {
  if (map_ != nullptr) munmap(map_, size_);
  if (fd_ >= 0) close(fd_);
}

void DmaBuffer::sync_for_device(size_t offset, size_t size) {
  sync("sync_for_device", offset, size);
}

void DmaBuffer::sync_for_cpu(size_t offset, size_t size) { sync("sync_for_cpu", offset, size); }

void DmaBuffer::sync(const char* what, size_t offset, size_t size) {
  if (offset > size_ || size > size_ - offset)
    throw std::runtime_error(std::string("DmaBuffer::") + what + "(" + std::to_string(offset) +
                             ", " + std::to_string(size) + ") leaves the " + std::to_string(size_) +
                             "-byte buffer '" + name_ + "'");
  if (!options_.cached || size == 0) return;
  // The range, both directions (0 = DMA_BIDIRECTIONAL), then the hand-over.
  write_attr(sysfs_dir_ + "/sync_offset", std::to_string(offset));
  write_attr(sysfs_dir_ + "/sync_size", std::to_string(size));
  write_attr(sysfs_dir_ + "/sync_direction", "0");
  write_attr(sysfs_dir_ + "/" + what, "1");
}

}  // namespace eslam::driver
