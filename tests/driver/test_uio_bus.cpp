// The board backend without a board: UioBus and DmaBuffer with their sysfs
// and /dev roots in a temporary directory. Regular files stand in for
// /dev/uioN, /dev/mem and /dev/udmabufN, so the real open/mmap/poll code runs
// (a regular file maps like a device and always polls readable).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/tables.h"
#include "driver/accelerator.h"
#include "driver/dma_buffer.h"
#include "driver/uio_bus.h"
#include "support/errors.h"

namespace {

namespace fs = std::filesystem;
namespace t = eslam::tables;
using eslam::driver::DmaBuffer;
using eslam::driver::DmaBufferOptions;
using eslam::driver::UioBus;
using eslam::driver::UioBusOptions;
using eslam::driver::WaitBudget;

constexpr size_t kWindow = size_t{1} << t::kRegAddrBits;

// A fresh temporary root per test, removed afterwards.
class FakeRoot : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "eslam_uio_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    root_ = tmpl;
    fs::create_directories(root_ / "sys/class/uio");
    fs::create_directories(root_ / "sys/class/u-dma-buf");
    fs::create_directories(root_ / "dev");
  }
  void TearDown() override { fs::remove_all(root_); }

  static void write_text(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  static std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return s;
  }
  // A "device" file of `size` bytes holding 32-bit words at byte offsets.
  static void write_device(const fs::path& p, size_t size,
                           const std::vector<std::pair<uint32_t, uint32_t>>& words = {}) {
    std::vector<char> bytes(size, 0);
    for (const auto& [off, v] : words) std::memcpy(bytes.data() + off, &v, 4);
    std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(size));
  }
  static uint32_t word_at(const fs::path& p, uint32_t off) {
    const std::string s = read_text(p);
    uint32_t v = 0;
    std::memcpy(&v, s.data() + off, 4);
    return v;
  }
  // sysfs for UIO device uioN named `name`, map 0 of `map_size` bytes, and
  // its /dev/uioN with the ID and VERSION reset values.
  void fake_uio(int n, const std::string& name, size_t map_size = kWindow) {
    const fs::path dir = root_ / "sys/class/uio" / ("uio" + std::to_string(n));
    write_text(dir / "name", name + "\n");
    char size[16];
    std::snprintf(size, sizeof size, "0x%08zx\n", map_size);
    write_text(dir / "maps/map0/size", size);
    write_text(dir / "maps/map0/addr", "0x43c00000\n");
    write_device(root_ / "dev" / ("uio" + std::to_string(n)), kWindow,
                 {{t::kRegId, t::kRegIdReset}, {t::kRegVersion, t::kRegVersionReset}});
  }
  UioBusOptions uio_options() const {
    UioBusOptions o;
    o.sysfs_root = (root_ / "sys/class/uio").string();
    o.dev_root = (root_ / "dev").string();
    return o;
  }
  DmaBufferOptions dma_options() const {
    DmaBufferOptions o;
    o.sysfs_root = (root_ / "sys/class/u-dma-buf").string();
    o.dev_root = (root_ / "dev").string();
    return o;
  }
  void fake_udmabuf(const std::string& name, const std::string& phys, size_t size) {
    const fs::path dir = root_ / "sys/class/u-dma-buf" / name;
    write_text(dir / "phys_addr", phys + "\n");
    write_text(dir / "size", std::to_string(size) + "\n");
    write_device(root_ / "dev" / name, size);
  }

  fs::path root_;
};

using eslam::test::error_of;

// --- UIO: finding the device ---------------------------------------------------

TEST_F(FakeRoot, NoUioDeviceSaysWhatToCheck) {
  const std::string msg = error_of([&] { UioBus bus(uio_options()); });
  EXPECT_NE(msg.find("no UIO device named 'eslam' under " + uio_options().sysfs_root +
                     ": is the bitstream loaded and the device-tree overlay applied? see "
                     "docs/fpga.md"),
            std::string::npos)
      << msg;
}

TEST_F(FakeRoot, AbsentSysfsRootIsTheSameError) {
  UioBusOptions o = uio_options();
  o.sysfs_root = (root_ / "nowhere").string();
  EXPECT_NE(error_of([&] { UioBus bus(o); }).find("no UIO device named 'eslam'"),
            std::string::npos);
}

TEST_F(FakeRoot, OtherUioDevicesAreListed) {
  fake_uio(0, "axi-gpio");
  const std::string msg = error_of([&] { UioBus bus(uio_options()); });
  EXPECT_NE(msg.find("found: uio0 'axi-gpio'"), std::string::npos) << msg;
}

TEST_F(FakeRoot, MissingDeviceNodeNamesIt) {
  fake_uio(2, "eslam");
  fs::remove(root_ / "dev/uio2");
  const std::string msg = error_of([&] { UioBus bus(uio_options()); });
  EXPECT_NE(msg.find("cannot open " + (root_ / "dev/uio2").string()), std::string::npos) << msg;
}

TEST_F(FakeRoot, TooSmallMapIsRefused) {
  fake_uio(0, "eslam", kWindow / 2);
  const std::string msg = error_of([&] { UioBus bus(uio_options()); });
  EXPECT_NE(msg.find("smaller than the " + std::to_string(kWindow)), std::string::npos) << msg;
}

// --- UIO: registers through the mapping ----------------------------------------

TEST_F(FakeRoot, FindsTheDeviceByNameAndReadsRegisters) {
  fake_uio(0, "other");
  fake_uio(3, "eslam");
  UioBus bus(uio_options());
  EXPECT_NE(bus.description().find("uio3"), std::string::npos) << bus.description();
  EXPECT_EQ(bus.read32(t::kRegId), t::kRegIdReset);
  EXPECT_EQ(bus.read32(t::kRegVersion), t::kRegVersionReset);
}

TEST_F(FakeRoot, WritesLandInTheMappedFile) {
  fake_uio(0, "eslam");
  {
    UioBus bus(uio_options());
    bus.write32(t::kRegImageBase, 0x1F000000u);
    bus.write32(t::kRegMaxFeatures, 1000u);
    EXPECT_EQ(bus.read32(t::kRegImageBase), 0x1F000000u);
  }
  const fs::path dev = root_ / "dev/uio0";
  EXPECT_EQ(word_at(dev, t::kRegImageBase), 0x1F000000u);
  EXPECT_EQ(word_at(dev, t::kRegMaxFeatures), 1000u);
}

TEST_F(FakeRoot, UnmappedAndMisalignedOffsetsThrowBeforeAccess) {
  fake_uio(0, "eslam");
  UioBus bus(uio_options());
  EXPECT_NE(error_of([&] { bus.read32(t::kRegId + 2); }).find("offset 0x00000002"),
            std::string::npos);
  EXPECT_NE(error_of([&] { bus.write32(0xFFC, 0); }).find("not a register"), std::string::npos);
  EXPECT_THROW(bus.read32(static_cast<uint32_t>(kWindow)), std::runtime_error);
}

TEST_F(FakeRoot, AcceleratorChecksTheDeviceThroughUio) {
  fake_uio(0, "eslam");
  UioBus bus(uio_options());
  eslam::driver::Accelerator acc(bus);
  EXPECT_NO_THROW(acc.check_device());
}

// --- UIO: waiting ------------------------------------------------------------------
// The regular file polls readable at once and its write/read move the file
// offset (a real /dev/uioN ignores it), so the waits below check done() calls
// and time, not register contents after the wait.

TEST_F(FakeRoot, WaitEnablesTheInterruptAndReturnsWhenDone) {
  fake_uio(0, "eslam");
  UioBus bus(uio_options());
  int calls = 0;
  uint32_t irq_enable = 0;
  const bool ok = bus.wait_until(
      [&] {
        if (calls == 0) irq_enable = bus.read32(t::kRegIrqEnable);
        return ++calls == 3;
      },
      WaitBudget{});
  EXPECT_TRUE(ok);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(irq_enable, t::kRegIrqEnableMask);
}

TEST_F(FakeRoot, WaitGivesUpAfterTheTimeBudget) {
  fake_uio(0, "eslam");
  UioBus bus(uio_options());
  WaitBudget budget;
  budget.time = std::chrono::milliseconds(30);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(bus.wait_until([] { return false; }, budget));
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_GE(took, std::chrono::milliseconds(30));
  EXPECT_LT(took, std::chrono::seconds(5));
}

TEST_F(FakeRoot, ExceptionsFromDonePropagate) {
  fake_uio(0, "eslam");
  UioBus bus(uio_options());
  EXPECT_THROW(bus.wait_until([]() -> bool { throw std::runtime_error("x"); }, WaitBudget{}),
               std::runtime_error);
}

// --- /dev/mem ---------------------------------------------------------------------

TEST_F(FakeRoot, DevMemMapsAtThePhysicalAddress) {
  const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  const fs::path mem = root_ / "dev/mem";
  write_device(mem, page + kWindow, {{static_cast<uint32_t>(page) + t::kRegId, t::kRegIdReset}});
  UioBusOptions o;
  o.mapping = UioBusOptions::Mapping::kDevMem;
  o.mem_path = mem.string();
  o.phys_base = page;
  o.poll_interval = std::chrono::microseconds(100);
  {
    UioBus bus(o);
    EXPECT_EQ(bus.read32(t::kRegId), t::kRegIdReset);
    bus.write32(t::kRegResultSize, 48u * 1024u);
    int calls = 0;
    EXPECT_TRUE(bus.wait_until([&] { return ++calls == 4; }, WaitBudget{}));
    WaitBudget short_budget;
    short_budget.time = std::chrono::milliseconds(5);
    EXPECT_FALSE(bus.wait_until([] { return false; }, short_budget));
  }
  EXPECT_EQ(word_at(mem, static_cast<uint32_t>(page) + t::kRegResultSize), 48u * 1024u);
}

TEST_F(FakeRoot, DevMemRefusesAnUnalignedBaseAndAMissingFile) {
  UioBusOptions o;
  o.mapping = UioBusOptions::Mapping::kDevMem;
  o.mem_path = (root_ / "dev/mem").string();
  o.phys_base = 0x43C00010;
  EXPECT_NE(error_of([&] { UioBus bus(o); }).find("not page aligned"), std::string::npos);
  o.phys_base = 0;
  EXPECT_NE(error_of([&] { UioBus bus(o); }).find("cannot open " + o.mem_path),
            std::string::npos);
}

// --- u-dma-buf ----------------------------------------------------------------------

TEST_F(FakeRoot, AbsentUdmabufSaysHowToLoadIt) {
  const std::string msg = error_of([&] { DmaBuffer b("udmabuf0", 4096, dma_options()); });
  EXPECT_NE(msg.find("no u-dma-buf device 'udmabuf0'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("modprobe u-dma-buf"), std::string::npos) << msg;
}

TEST_F(FakeRoot, TooSmallUdmabufSaysHowMuch) {
  fake_udmabuf("udmabuf0", "0x38000000", 4096);
  const std::string msg = error_of([&] { DmaBuffer b("udmabuf0", 8192, dma_options()); });
  EXPECT_NE(msg.find("holds 4096 bytes, 8192 are needed"), std::string::npos) << msg;
}

TEST_F(FakeRoot, UdmabufBeyondThe32BitBusIsRefused) {
  fake_udmabuf("udmabuf0", "0xFFFFF000", 8192);
  EXPECT_NE(error_of([&] { DmaBuffer b("udmabuf0", 0, dma_options()); }).find("32-bit"),
            std::string::npos);
}

TEST_F(FakeRoot, UdmabufMapsAndSyncs) {
  fake_udmabuf("udmabuf1", "0x38100000", 1 << 16);
  {
    DmaBuffer b("udmabuf1", 1 << 14, dma_options());
    EXPECT_EQ(b.bus_addr(), 0x38100000u);
    EXPECT_EQ(b.size(), size_t{1} << 14);
    b.data()[100] = 0xA5;
    b.sync_for_device(64, 128);
    const fs::path dir = root_ / "sys/class/u-dma-buf/udmabuf1";
    EXPECT_EQ(read_text(dir / "sync_offset"), "64");
    EXPECT_EQ(read_text(dir / "sync_size"), "128");
    EXPECT_EQ(read_text(dir / "sync_direction"), "0");
    EXPECT_EQ(read_text(dir / "sync_for_device"), "1");
    b.sync_for_cpu(0, b.size());
    EXPECT_EQ(read_text(dir / "sync_for_cpu"), "1");
    EXPECT_THROW(b.sync_for_cpu(b.size() - 4, 8), std::runtime_error);
  }
  EXPECT_EQ(static_cast<unsigned char>(read_text(root_ / "dev/udmabuf1")[100]), 0xA5);
}

TEST_F(FakeRoot, UncachedUdmabufNeedsNoSync) {
  fake_udmabuf("udmabuf0", "38000000", 4096);  // phys_addr without 0x
  DmaBufferOptions o = dma_options();
  o.cached = false;
  DmaBuffer b("udmabuf0", 0, o);
  EXPECT_EQ(b.bus_addr(), 0x38000000u);
  EXPECT_EQ(b.size(), 4096u);
  b.sync_for_device(0, 4096);
  EXPECT_FALSE(fs::exists(root_ / "sys/class/u-dma-buf/udmabuf0/sync_for_device"));
}

}  // namespace
