// The board backend without a board: UioBus and DmaBuffer with their sysfs
// and /dev roots in a temporary directory. Regular files stand in for
// /dev/uioN, /dev/mem and /dev/udmabufN, so the real open/mmap/poll code runs
// (a regular file maps like a device and always polls readable).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/tables.h"
#include "board/dma_layout.h"
#include "board/dma_memory.h"
#include "driver/accelerator.h"
#include "driver/dma_buffer.h"
#include "driver/uio_bus.h"
#include "support/errors.h"

namespace {

namespace fs = std::filesystem;
namespace t = eslam::tables;
using namespace eslam::driver;  // DmaBuffer, DmaBufferOptions, UioBus, UioBusOptions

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

TEST_F(FakeRoot, WaitReturnsWhenDoneAndLeavesIrqEnableToTheDriver) {
  fake_uio(0, "eslam");
  UioBus bus(uio_options());
  bus.write32(t::kRegIrqEnable, t::kRegIrqEnableMatchDoneMask);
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
  // The bus sleeps on what the driver enabled: it adds no source of its own.
  EXPECT_EQ(irq_enable, t::kRegIrqEnableMatchDoneMask);
  EXPECT_EQ(bus.read32(t::kRegIrqEnable), t::kRegIrqEnableMatchDoneMask);
}

// The driver over UIO: each wait leaves IRQ_ENABLE holding only the sources
// of what it waited for. The mapped file stands in for the registers, with
// STATUS and MATCH_STATUS already showing DONE, so every wait ends at once.
TEST_F(FakeRoot, EachWaitOverUioEnablesOnlyItsOwnInterrupts) {
  fake_uio(0, "eslam");
  UioBus bus(uio_options());
  bus.write32(t::kRegStatus, t::kRegStatusDoneMask);
  bus.write32(t::kRegMatchStatus, t::kRegMatchStatusDoneMask);
  eslam::driver::Accelerator acc(bus);
  const fs::path dev = root_ / "dev/uio0";
  const uint32_t extraction = t::kRegIrqEnableDoneMask | t::kRegIrqEnableErrorMask;
  const uint32_t matching = t::kRegIrqEnableMatchDoneMask | t::kRegIrqEnableMatchErrorMask;

  eslam::driver::ExtractionConfig c;
  c.image_width = 640;
  c.image_height = 480;
  c.image_stride = 640;
  acc.run(c, WaitBudget{});
  EXPECT_EQ(word_at(dev, t::kRegIrqEnable), extraction);

  // A matching-only run after the extraction, whose DONE stays in IRQ_STATUS:
  // enabling DONE here would hold the level interrupt high all through it.
  eslam::driver::MatchConfig m;
  m.source = eslam::driver::QuerySource::kMemory;
  m.query_count = 10;
  m.map_count = 100;
  acc.run_match(m, WaitBudget{});
  EXPECT_EQ(word_at(dev, t::kRegIrqEnable), matching);

  // Following the extractor: the extraction's DONE comes during the wait.
  m.source = eslam::driver::QuerySource::kExtractor;
  acc.configure_match(m);
  acc.start_match();
  acc.wait_match_done(WaitBudget{});
  EXPECT_EQ(word_at(dev, t::kRegIrqEnable), matching);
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
    ASSERT_EQ(b.size(), size_t{1} << 16) << "maps the whole device, not just the minimum";
    b.data()[100] = 0xA5;
    b.data()[(1 << 16) - 1] = 0x5A;  // the last byte is mapped too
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
  const std::string bytes = read_text(root_ / "dev/udmabuf1");
  EXPECT_EQ(static_cast<unsigned char>(bytes[100]), 0xA5);
  EXPECT_EQ(static_cast<unsigned char>(bytes[(1 << 16) - 1]), 0x5A);
}

// The front end's DeviceMemory: bus addresses become buffer offsets, both
// for the bytes and for the cache syncs, and a range past either end throws.
TEST_F(FakeRoot, DmaMemoryTakesBusAddresses) {
  fake_udmabuf("udmabuf0", "0x38100000", 1 << 16);
  {
    DmaBuffer b("udmabuf0", 0, dma_options());
    eslam::board::DmaMemory m(b);
    const uint8_t in[4] = {1, 2, 3, 4};
    m.write(0x38100000 + 100, in, sizeof in);
    EXPECT_EQ(b.data()[100], 1);
    EXPECT_EQ(b.data()[103], 4);
    uint8_t out[4] = {};
    m.read(0x38100000 + 101, out, 2);
    EXPECT_EQ(out[0], 2);
    EXPECT_EQ(out[1], 3);
    m.to_device(0x38100000 + 64, 128);
    const fs::path dir = root_ / "sys/class/u-dma-buf/udmabuf0";
    EXPECT_EQ(read_text(dir / "sync_offset"), "64");
    EXPECT_EQ(read_text(dir / "sync_size"), "128");
    EXPECT_EQ(read_text(dir / "sync_for_device"), "1");
    m.to_cpu(0x38100000 + 4096, 48);
    EXPECT_EQ(read_text(dir / "sync_offset"), "4096");
    EXPECT_EQ(read_text(dir / "sync_size"), "48");
    EXPECT_EQ(read_text(dir / "sync_for_cpu"), "1");
    m.write(0x38100000 + (1 << 16) - 4, in, 4);  // the last bytes
    const std::string past = error_of([&] { m.write(0x38100000 + (1 << 16) - 2, in, 4); });
    EXPECT_NE(past.find("0x3810FFFE + 4 bytes lies outside the u-dma-buf buffer at 0x38100000 "
                        "(65536 bytes)"),
              std::string::npos)
        << past;
    EXPECT_THROW(m.read(0x380fffff, out, 2), std::runtime_error);  // below the buffer
    EXPECT_THROW(m.to_cpu(0x38100000 + (1 << 16), 1), std::runtime_error);
  }
  EXPECT_EQ(static_cast<unsigned char>(read_text(root_ / "dev/udmabuf0")[102]), 3);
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

// --- the board front end's buffer (board/dma_layout.h) --------------------------
// FpgaFrontEnd maps the whole u-dma-buf and gives the map everything behind
// the fixed parts, so the map grows with the buffer.

using eslam::board::DmaLayout;
using eslam::board::open_board_dma;

TEST_F(FakeRoot, BoardMapCapacityGrowsWithTheUdmabufSize) {
  const size_t fixed = DmaLayout::fixed_parts().map;
  ASSERT_GT(fixed, 0u);
  EXPECT_EQ(fixed % t::kBufferAlignBytes, 0u);
  size_t last = 0;
  for (const size_t size : {DmaLayout::min_bytes(), size_t{4} << 20, size_t{16} << 20,
                            size_t{64} << 20}) {
    fake_udmabuf("udmabuf0", "0x30000000", size);
    const auto dma = open_board_dma("udmabuf0", dma_options());
    EXPECT_EQ(dma.buffer->size(), size);
    EXPECT_EQ(dma.layout.bytes, size);
    EXPECT_EQ(dma.layout.map_capacity, (size - fixed) / t::kDescriptorBytes) << size;
    EXPECT_GT(dma.layout.map_capacity, last) << size;
    last = dma.layout.map_capacity;
    // A map filling the capacity fits; one more descriptor names the bytes it needs.
    EXPECT_NO_THROW(dma.layout.check_map(dma.layout.map_capacity, "udmabuf0"));
    const std::string m =
        error_of([&] { dma.layout.check_map(dma.layout.map_capacity + 1, "udmabuf0"); });
    EXPECT_NE(m.find("holds " + std::to_string(size) + " bytes"), std::string::npos) << m;
    EXPECT_NE(m.find("give it at least " +
                     std::to_string(DmaLayout::bytes_for_map(dma.layout.map_capacity + 1)) +
                     " bytes"),
              std::string::npos)
        << m;
  }
  // 16 MiB, the overlay's size: far more than one tile of the matcher.
  EXPECT_GT((size_t{16} << 20) - fixed, size_t{100} * t::kMatchCacheSize * t::kDescriptorBytes);
}

TEST_F(FakeRoot, BoardRefusesAUdmabufTooSmallNamingTheSizeNeeded) {
  const size_t need = DmaLayout::min_bytes();
  EXPECT_EQ(need, DmaLayout::fixed_parts().map + size_t{t::kMatchCacheSize} * t::kDescriptorBytes);
  fake_udmabuf("udmabuf0", "0x30000000", need - 1);
  const std::string m = error_of([&] { open_board_dma("udmabuf0", dma_options()); });
  EXPECT_NE(m.find("/dev/udmabuf0 holds " + std::to_string(need - 1) + " bytes"), std::string::npos)
      << m;
  EXPECT_NE(m.find("give it at least " + std::to_string(need) + " bytes"), std::string::npos) << m;
  EXPECT_NE(m.find("modprobe u-dma-buf udmabuf0=" + std::to_string(need)), std::string::npos) << m;
}

TEST(BoardBuffer, TheOverlaysUdmabufHoldsTheLayout) {
  // fpga/devicetree/eslam-overlay.dtsi's u-dma-buf node: its size (one cell)
  // must hold the fixed parts and a tile of map descriptors.
  std::ifstream in(fs::path(ESLAM_SOURCE_DIR) / "fpga/devicetree/eslam-overlay.dtsi");
  const std::string dts((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto node = dts.find("\"ikwzm,u-dma-buf\"");
  ASSERT_NE(node, std::string::npos) << "no u-dma-buf node in the overlay";
  const auto size = dts.find("size = <", node);
  ASSERT_NE(size, std::string::npos);
  const uint64_t bytes = std::strtoull(dts.c_str() + size + 8, nullptr, 0);
  EXPECT_GE(bytes, DmaLayout::min_bytes())
      << "the overlay's udmabuf0 is too small for FpgaFrontEnd";
}

}  // namespace
