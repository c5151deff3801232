#include "driver/uio_bus.h"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/tables.h"
#include "driver/hex.h"

namespace eslam::driver {
namespace t = eslam::tables;

namespace {

constexpr size_t kWindowBytes = size_t{1} << t::kRegAddrBits;

std::string errno_text() { return std::strerror(errno); }

// The first line of a sysfs attribute, or "" when it cannot be read.
std::string read_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (in) std::getline(in, line);
  while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
  return line;
}

const t::RegisterInfo* find_register(uint32_t offset) {
  for (const auto& r : t::kRegisters)
    if (r.offset == offset) return &r;
  return nullptr;
}

}  // namespace

UioBus::UioBus(const UioBusOptions& options) : options_(options) {
  if (options_.mapping == UioBusOptions::Mapping::kUio)
    open_uio();
  else
    open_dev_mem();
}

UioBus::~UioBus() {
  if (map_ != nullptr) munmap(map_, map_size_);
  if (fd_ >= 0) close(fd_);
}

void UioBus::open_uio() {
  // /sys/class/uio/uioN/name names the device-tree node.
  std::vector<std::string> seen;
  std::string found;
  if (DIR* dir = opendir(options_.sysfs_root.c_str())) {
    while (const dirent* e = readdir(dir)) {
      const std::string entry = e->d_name;
      if (entry.rfind("uio", 0) != 0) continue;
      const std::string name = read_line(options_.sysfs_root + "/" + entry + "/name");
      seen.push_back(entry + " '" + name + "'");
      if (name == options_.name && (found.empty() || entry < found)) found = entry;
    }
    closedir(dir);
  }
  if (found.empty()) {
    std::sort(seen.begin(), seen.end());
    std::string others;
    for (const auto& s : seen) others += (others.empty() ? "" : ", ") + s;
    throw std::runtime_error(
        "no UIO device named '" + options_.name + "' under " + options_.sysfs_root +
        ": is the bitstream loaded and the device-tree overlay applied? "
        "see docs/fpga.md" +
        (others.empty() ? std::string(" (no UIO devices at all)") : " (found: " + others + ")"));
  }

  // Map 0 is the register window; its size is hex in maps/map0/size.
  const std::string map_dir = options_.sysfs_root + "/" + found + "/maps/map0";
  const std::string size_text = read_line(map_dir + "/size");
  size_t size = kWindowBytes;
  if (!size_text.empty()) size = std::strtoull(size_text.c_str(), nullptr, 16);
  if (size < kWindowBytes)
    throw std::runtime_error(
        map_dir + "/size reads " + size_text + ", smaller than the " +
        std::to_string(kWindowBytes) +
        "-byte register window (REG_ADDR_BITS = " + std::to_string(t::kRegAddrBits) +
        "); fix the reg size of the eslam node in the device-tree overlay");
  const std::string dev = options_.dev_root + "/" + found;
  fd_ = open(dev.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0)
    throw std::runtime_error("cannot open " + dev + " (UIO '" + options_.name + "'): " +
                             errno_text() + "; run as root or give the user access to " + dev);
  // UIO selects map N by the mmap offset N pages; map 0 is offset 0.
  map_size_ = kWindowBytes;
  map_ = mmap(nullptr, map_size_, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
  if (map_ == MAP_FAILED) {
    map_ = nullptr;
    throw std::runtime_error("cannot map the registers of " + dev + " (UIO '" + options_.name +
                             "', map 0): " + errno_text());
  }
  has_irq_ = true;
  description_ =
      dev + " (UIO '" + options_.name + "', map 0, " + std::to_string(map_size_) + " bytes)";
}

void UioBus::open_dev_mem() {
  const uint64_t page = static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
  if (options_.phys_base % page != 0)
    throw std::runtime_error("register base " + hex(options_.phys_base) + " is not page aligned (" +
                             std::to_string(page) +
                             " bytes); use the base of the block design's address map");
  fd_ = open(options_.mem_path.c_str(), O_RDWR | O_SYNC | O_CLOEXEC);
  if (fd_ < 0)
    throw std::runtime_error("cannot open " + options_.mem_path + ": " + errno_text() +
                             "; /dev/mem needs root (or use the UIO device, docs/fpga.md)");
  map_size_ = kWindowBytes;
  map_ = mmap(nullptr, map_size_, PROT_READ | PROT_WRITE, MAP_SHARED, fd_,
              static_cast<off_t>(options_.phys_base));
  if (map_ == MAP_FAILED) {
    map_ = nullptr;
    throw std::runtime_error("cannot map " + std::to_string(map_size_) + " bytes of " +
                             options_.mem_path + " at " + hex(options_.phys_base) + ": " +
                             errno_text());
  }
  has_irq_ = false;
  description_ = options_.mem_path + " at " + hex(options_.phys_base) + " (" +
                 std::to_string(map_size_) + " bytes, polled)";
}

volatile uint32_t* UioBus::reg(uint32_t offset, const char* op) const {
  if (offset % 4 != 0 || offset + 4 > map_size_ || find_register(offset) == nullptr)
    throw std::runtime_error("UioBus: " + std::string(op) + " at offset " + hex(offset) +
                             " refused: not a register of the eSLAM map (unmapped or "
                             "misaligned offsets answer SLVERR, a SIGBUS on the board)");
  return static_cast<volatile uint32_t*>(map_) + offset / 4;
}

uint32_t UioBus::read32(uint32_t offset) { return *reg(offset, "read32"); }

void UioBus::write32(uint32_t offset, uint32_t value) { *reg(offset, "write32") = value; }

void UioBus::wait_for_interrupt(std::chrono::milliseconds timeout) {
  // Re-enable the interrupt (uio_pdrv_genirq masks it in its handler), then
  // sleep until it fires or the timeout passes, and consume the event count.
  const int32_t enable = 1;
  if (write(fd_, &enable, sizeof enable) != static_cast<ssize_t>(sizeof enable))
    throw std::runtime_error("UioBus: re-enabling the interrupt of " + description_ + " failed: " +
                             errno_text() + "; does the eslam node have an interrupts property?");
  pollfd p{fd_, POLLIN, 0};
  const int ready = poll(&p, 1, static_cast<int>(std::max<int64_t>(timeout.count(), 0)));
  if (ready < 0) {
    if (errno == EINTR) return;
    throw std::runtime_error("UioBus: poll on " + description_ + " failed: " + errno_text());
  }
  if (ready > 0 && (p.revents & POLLIN)) {
    uint32_t count = 0;
    if (read(fd_, &count, sizeof count) < 0 && errno != EINTR && errno != EAGAIN)
      throw std::runtime_error("UioBus: reading the interrupt count of " + description_ +
                               " failed: " + errno_text());
  } else if (ready > 0 && (p.revents & (POLLERR | POLLHUP | POLLNVAL))) {
    throw std::runtime_error("UioBus: " + description_ + " reports an error on poll (revents " +
                             hex(static_cast<uint32_t>(p.revents)) +
                             "); was the overlay removed or the bitstream reloaded?");
  }
}

bool UioBus::wait_until(const std::function<bool()>& done, const WaitBudget& budget) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + budget.time;
  // IRQ_ENABLE is the driver's (Accelerator enables the sources of each wait
  // before calling this); the bus only sleeps on whatever is enabled.
  const auto interval = std::max(options_.poll_interval, std::chrono::microseconds(1));
  for (;;) {
    if (done()) return true;
    const auto now = clock::now();
    if (now >= deadline) return false;
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - now);
    const auto step = std::min(left, interval);
    if (has_irq_) {
      // poll() counts milliseconds: round up so a short step still sleeps.
      wait_for_interrupt(std::chrono::ceil<std::chrono::milliseconds>(step));
    } else {
      std::this_thread::sleep_for(step);
    }
  }
}

}  // namespace eslam::driver
