// eslam_regfile through the AXI4-Lite master (sim/axi_lite_master.h) against
// the register map of its header and docs/spec.md, written out by hand below
// (spec::; the generated sw/common/tables.h is only compared with it, in
// GeneratedMapIsTheHandWrittenOne): reset values, RW read-back
// with masks and strobes, RO and W1C semantics, the START pulse, the status
// inputs, ERROR_FLAGS, irq_o, SLVERR, AW / W in both orders under late
// B / R ready. Then the driver (sw/driver) runs its whole sequence over SimBus
// with the core faked in the test.
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "Veslam_regfile.h"
#include "common/tables.h"
#include "driver/accelerator.h"
#include "sim/axi_lite_master.h"
#include "sim/sim_ctrl.h"
#include "tests/rtl/flat_axi.h"

namespace {

namespace t = eslam::tables;  // the generated map: only compared with spec:: below
using eslam::sim::AxiLiteResp;
using eslam::sim::WriteOrder;
// The register file with the s_axi_* names of its axi_lite_req_i / axi_lite_rsp_o
// (sim/axi_lite_master.h drives them).
using Model = eslam::test::FlatAxiLiteSlave<Veslam_regfile>;

// The register map as the header of rtl/eslam_regfile.sv and docs/spec.md
// (section 0) state it, written out by hand. Every expected offset, reset
// value, width mask and field bit of this file comes from here, never from
// the generated tables (sw/gen -> sw/common/tables.h, rtl/eslam_pkg.sv): a
// generator that moves a register, widens one, or changes a default fails
// these tests instead of changing what they expect.
namespace spec {

enum class Access { kRO, kRW, kW1C, kWO };

struct Reg {
  const char* name;
  uint32_t offset;
  Access access;
  uint32_t reset;
  uint32_t mask;  // implemented bits
};

struct Bit {
  const char* name;
  uint32_t mask;
};

constexpr int kRegAddrBits = 12;                 // a 4 KiB window
constexpr int kFeatureRecordBytes = 48;          // docs/spec.md section 10
constexpr int kFastThresholdDefault = 20;        // t_hi after reset
constexpr int kFastThresholdLowDefault = 7;      // t_lo after reset
constexpr int kMaxFeatures = 1024;               // N after reset, and its largest value
constexpr uint32_t kIdValue = 0x45534C4Du;       // "ESLM"
constexpr uint32_t kVersionValue = 0x00010002u;  // MAJOR 1, MINOR 2 (the guided mode)

constexpr uint32_t kRegId = 0x000;
constexpr uint32_t kRegVersion = 0x004;
constexpr uint32_t kRegCtrl = 0x008;
constexpr uint32_t kRegStatus = 0x00C;
constexpr uint32_t kRegIrqEnable = 0x010;
constexpr uint32_t kRegIrqStatus = 0x014;
constexpr uint32_t kRegErrorFlags = 0x018;
constexpr uint32_t kRegImageBase = 0x020;
constexpr uint32_t kRegImageStride = 0x024;
constexpr uint32_t kRegImageWidth = 0x028;
constexpr uint32_t kRegImageHeight = 0x02C;
constexpr uint32_t kRegScratchBase = 0x030;
constexpr uint32_t kRegScratchSize = 0x034;
constexpr uint32_t kRegResultBase = 0x038;
constexpr uint32_t kRegResultSize = 0x03C;
constexpr uint32_t kRegFastThreshold = 0x040;
constexpr uint32_t kRegMaxFeatures = 0x044;
constexpr uint32_t kRegFeatureCount = 0x048;
constexpr uint32_t kRegCycles = 0x04C;
constexpr uint32_t kRegMatchCtrl = 0x080;
constexpr uint32_t kRegMatchStatus = 0x084;
constexpr uint32_t kRegMatchErrorFlags = 0x088;
constexpr uint32_t kRegQuerySource = 0x08C;
constexpr uint32_t kRegMapBase = 0x090;
constexpr uint32_t kRegMapStride = 0x094;
constexpr uint32_t kRegMapCount = 0x098;
constexpr uint32_t kRegQueryBase = 0x0A0;
constexpr uint32_t kRegQueryStride = 0x0A4;
constexpr uint32_t kRegQueryCount = 0x0A8;
constexpr uint32_t kRegMatchResultBase = 0x0B0;
constexpr uint32_t kRegMatchResultSize = 0x0B4;
constexpr uint32_t kRegMatchCount = 0x0B8;
constexpr uint32_t kRegMatchCycles = 0x0BC;
constexpr uint32_t kRegMatchGuide = 0x0C0;
constexpr uint32_t kRegMatchWindow = 0x0C4;

// Fields (bit masks in place).
constexpr uint32_t kRegCtrlStartMask = 0x1;
constexpr uint32_t kRegStatusBusyMask = 0x1;
constexpr uint32_t kRegStatusDoneMask = 0x2;
constexpr uint32_t kRegStatusErrorMask = 0x4;
constexpr uint32_t kRegIrqEnableDoneMask = 0x1;
constexpr uint32_t kRegIrqEnableMatchDoneMask = 0x4;
constexpr uint32_t kRegIrqStatusDoneMask = 0x1;
constexpr uint32_t kRegIrqStatusErrorMask = 0x2;
constexpr uint32_t kRegIrqStatusMatchDoneMask = 0x4;
constexpr uint32_t kRegIrqStatusMatchErrorMask = 0x8;
constexpr uint32_t kRegIrqStatusMask = 0xF;
constexpr uint32_t kRegErrorFlagsBadSizeMask = 0x001;
constexpr uint32_t kRegErrorFlagsBadAlignMask = 0x002;
constexpr uint32_t kRegErrorFlagsBadNMask = 0x004;
constexpr uint32_t kRegErrorFlagsAxiReadErrorMask = 0x010;
constexpr uint32_t kRegErrorFlagsStartWhileBusyMask = 0x080;
constexpr uint32_t kRegErrorFlagsMask = 0x3FF;
constexpr uint32_t kRegFastThresholdMainLsb = 0;      // [7:0]
constexpr uint32_t kRegFastThresholdFallbackLsb = 8;  // [15:8]
constexpr uint32_t kRegFeatureCountMask = 0xFFF;
constexpr uint32_t kRegMatchCtrlStartMask = 0x1;
constexpr uint32_t kRegMatchStatusBusyMask = 0x1;
constexpr uint32_t kRegMatchStatusDoneMask = 0x2;
constexpr uint32_t kRegMatchStatusErrorMask = 0x4;
constexpr uint32_t kRegMatchErrorFlagsAxiReadErrorMask = 0x04;
constexpr uint32_t kRegMatchErrorFlagsStartWhileBusyMask = 0x40;
constexpr uint32_t kRegQuerySourceMemoryMask = 0x1;

using A = Access;
constexpr Reg kMap[] = {
    {"ID", kRegId, A::kRO, kIdValue, 0xFFFFFFFFu},
    {"VERSION", kRegVersion, A::kRO, kVersionValue, 0xFFFFFFFFu},
    {"CTRL", kRegCtrl, A::kWO, 0, 0x1},
    {"STATUS", kRegStatus, A::kRO, 0, 0x7},
    {"IRQ_ENABLE", kRegIrqEnable, A::kRW, 0, 0xF},
    {"IRQ_STATUS", kRegIrqStatus, A::kW1C, 0, 0xF},
    {"ERROR_FLAGS", kRegErrorFlags, A::kRO, 0, 0x3FF},
    {"IMAGE_BASE", kRegImageBase, A::kRW, 0, 0xFFFFFFFFu},
    {"IMAGE_STRIDE", kRegImageStride, A::kRW, 0, 0xFFFF},
    {"IMAGE_WIDTH", kRegImageWidth, A::kRW, 0, 0xFFF},
    {"IMAGE_HEIGHT", kRegImageHeight, A::kRW, 0, 0xFFF},
    {"SCRATCH_BASE", kRegScratchBase, A::kRW, 0, 0xFFFFFFFFu},
    {"SCRATCH_SIZE", kRegScratchSize, A::kRW, 0, 0xFFFFFFFFu},
    {"RESULT_BASE", kRegResultBase, A::kRW, 0, 0xFFFFFFFFu},
    {"RESULT_SIZE", kRegResultSize, A::kRW, 0, 0xFFFFFFFFu},
    {"FAST_THRESHOLD", kRegFastThreshold, A::kRW, 0x0714, 0xFFFF},  // 7 << 8 | 20
    {"MAX_FEATURES", kRegMaxFeatures, A::kRW, 0x400, 0xFFF},        // 1024
    {"FEATURE_COUNT", kRegFeatureCount, A::kRO, 0, 0xFFF},
    {"CYCLES", kRegCycles, A::kRO, 0, 0xFFFFFFFFu},
    {"MATCH_CTRL", kRegMatchCtrl, A::kWO, 0, 0x1},
    {"MATCH_STATUS", kRegMatchStatus, A::kRO, 0, 0x7},
    {"MATCH_ERROR_FLAGS", kRegMatchErrorFlags, A::kRO, 0, 0x7FF},
    {"QUERY_SOURCE", kRegQuerySource, A::kRW, 0, 0x1},
    {"MAP_BASE", kRegMapBase, A::kRW, 0, 0xFFFFFFFFu},
    {"MAP_STRIDE", kRegMapStride, A::kRW, 0, 0xFFFF},
    {"MAP_COUNT", kRegMapCount, A::kRW, 0, 0xFFFFFF},
    {"QUERY_BASE", kRegQueryBase, A::kRW, 0, 0xFFFFFFFFu},
    {"QUERY_STRIDE", kRegQueryStride, A::kRW, 0, 0xFFFF},
    {"QUERY_COUNT", kRegQueryCount, A::kRW, 0, 0xFFF},
    {"MATCH_RESULT_BASE", kRegMatchResultBase, A::kRW, 0, 0xFFFFFFFFu},
    {"MATCH_RESULT_SIZE", kRegMatchResultSize, A::kRW, 0, 0xFFFFFFFFu},
    {"MATCH_COUNT", kRegMatchCount, A::kRO, 0, 0xFFF},
    {"MATCH_CYCLES", kRegMatchCycles, A::kRO, 0, 0xFFFFFFFFu},
    {"MATCH_GUIDE", kRegMatchGuide, A::kRW, 0, 0xFFFFFF},
    {"MATCH_WINDOW", kRegMatchWindow, A::kRW, 0, 0xFFFFFFFFu},
};

// Every named field: {register, field, mask in place}.
struct Field {
  const char* reg;
  const char* name;
  uint32_t mask;
};
constexpr Field kFields[] = {
    {"VERSION", "MINOR", 0x0000FFFFu},
    {"VERSION", "MAJOR", 0xFFFF0000u},
    {"CTRL", "START", 0x1},
    {"STATUS", "BUSY", 0x1},
    {"STATUS", "DONE", 0x2},
    {"STATUS", "ERROR", 0x4},
    {"IRQ_ENABLE", "DONE", 0x1},
    {"IRQ_ENABLE", "ERROR", 0x2},
    {"IRQ_ENABLE", "MATCH_DONE", 0x4},
    {"IRQ_ENABLE", "MATCH_ERROR", 0x8},
    {"IRQ_STATUS", "DONE", 0x1},
    {"IRQ_STATUS", "ERROR", 0x2},
    {"IRQ_STATUS", "MATCH_DONE", 0x4},
    {"IRQ_STATUS", "MATCH_ERROR", 0x8},
    {"ERROR_FLAGS", "BAD_SIZE", 0x001},
    {"ERROR_FLAGS", "BAD_ALIGN", 0x002},
    {"ERROR_FLAGS", "BAD_N", 0x004},
    {"ERROR_FLAGS", "BAD_THRESHOLD", 0x008},
    {"ERROR_FLAGS", "AXI_READ_ERROR", 0x010},
    {"ERROR_FLAGS", "AXI_WRITE_ERROR", 0x020},
    {"ERROR_FLAGS", "RESULT_TRUNCATED", 0x040},
    {"ERROR_FLAGS", "START_WHILE_BUSY", 0x080},
    {"ERROR_FLAGS", "SCRATCH_TOO_SMALL", 0x100},
    {"ERROR_FLAGS", "BAD_RANGE", 0x200},
    {"FAST_THRESHOLD", "MAIN", 0x00FF},
    {"FAST_THRESHOLD", "FALLBACK", 0xFF00},
    {"MATCH_CTRL", "START", 0x1},
    {"MATCH_STATUS", "BUSY", 0x1},
    {"MATCH_STATUS", "DONE", 0x2},
    {"MATCH_STATUS", "ERROR", 0x4},
    {"MATCH_ERROR_FLAGS", "BAD_ALIGN", 0x01},
    {"MATCH_ERROR_FLAGS", "BAD_QUERY_COUNT", 0x02},
    {"MATCH_ERROR_FLAGS", "AXI_READ_ERROR", 0x04},
    {"MATCH_ERROR_FLAGS", "AXI_WRITE_ERROR", 0x08},
    {"MATCH_ERROR_FLAGS", "RESULT_TRUNCATED", 0x10},
    {"MATCH_ERROR_FLAGS", "EXTRACTION_FAILED", 0x20},
    {"MATCH_ERROR_FLAGS", "START_WHILE_BUSY", 0x40},
    {"MATCH_ERROR_FLAGS", "BAD_RANGE", 0x80},
    {"MATCH_ERROR_FLAGS", "BAD_GRID", 0x100},
    {"MATCH_ERROR_FLAGS", "BAD_MAP", 0x200},
    {"MATCH_ERROR_FLAGS", "BAD_QUERY_LEVEL", 0x400},
    {"QUERY_SOURCE", "MEMORY", 0x1},
    {"MATCH_GUIDE", "GUIDED", 0x1},
    {"MATCH_GUIDE", "CELL_SHIFT", 0x70},
    {"MATCH_GUIDE", "CELLS_X", 0xFF00},
    {"MATCH_GUIDE", "CELLS_Y", 0xFF0000},
    {"MATCH_WINDOW", "R0", 0xFF},
    {"MATCH_WINDOW", "R1", 0xFF00},
    {"MATCH_WINDOW", "R2", 0xFF0000},
    {"MATCH_WINDOW", "R3", 0xFF000000u},
};

// The bits of ERROR_FLAGS that error_flags_i may raise.
constexpr Bit kErrorFlagBits[] = {
    {"BAD_SIZE", 0x001},         {"BAD_ALIGN", 0x002},        {"BAD_N", 0x004},
    {"BAD_THRESHOLD", 0x008},    {"AXI_READ_ERROR", 0x010},   {"AXI_WRITE_ERROR", 0x020},
    {"RESULT_TRUNCATED", 0x040}, {"START_WHILE_BUSY", 0x080}, {"SCRATCH_TOO_SMALL", 0x100},
    {"BAD_RANGE", 0x200},
};

}  // namespace spec

class Bench {
 public:
  explicit Bench(unsigned ready_delay = 0) : bus(sim, {}, master_config(ready_delay)) {
    auto& m = sim.top();
    m.busy_i = 0;
    m.done_pulse_i = 0;
    m.error_flags_i = 0;
    m.feature_count_i = 0;
    m.cycles_i = 0;
    m.match_busy_i = 0;
    m.match_done_pulse_i = 0;
    m.match_error_flags_i = 0;
    m.match_count_i = 0;
    m.match_cycles_i = 0;
    sim.set_timeout(10'000'000);
    sim.on_sample([this] {
      auto& top = sim.top();
      if (top.match_start_o) {
        ++match_pulses;
        if (top.match_follow_o) ++follow_pulses;
      }
      if (top.start_o) {
        ++start_pulses;
        if (start_prev) ++start_long;  // high on two cycles in a row
      }
      start_prev = top.start_o != 0;
    });
    sim.reset();
  }

  Model& top() { return sim.top(); }
  eslam::sim::AxiLiteMaster<Model>& axi() { return bus.master(); }
  uint32_t rd(uint32_t off) { return bus.read32(off); }
  void wr(uint32_t off, uint32_t v) { bus.write32(off, v); }

  // Inputs set between ticks are seen for exactly one cycle.
  void pulse_done() {
    top().done_pulse_i = 1;
    sim.tick();
    top().done_pulse_i = 0;
  }
  void pulse_errors(uint32_t bits) {
    top().error_flags_i = static_cast<uint16_t>(bits);
    sim.tick();
    top().error_flags_i = 0;
  }

  // The core-side output of an RW configuration register, if it has one.
  bool port_of(uint32_t off, uint32_t& v) {
    auto& m = top();
    switch (off) {
      case spec::kRegImageBase:
        v = m.image_base_o;
        return true;
      case spec::kRegImageStride:
        v = m.image_stride_o;
        return true;
      case spec::kRegImageWidth:
        v = m.image_width_o;
        return true;
      case spec::kRegImageHeight:
        v = m.image_height_o;
        return true;
      case spec::kRegScratchBase:
        v = m.scratch_base_o;
        return true;
      case spec::kRegScratchSize:
        v = m.scratch_size_o;
        return true;
      case spec::kRegResultBase:
        v = m.result_base_o;
        return true;
      case spec::kRegResultSize:
        v = m.result_size_o;
        return true;
      case spec::kRegFastThreshold:
        v = (uint32_t{m.fast_threshold_o} << spec::kRegFastThresholdMainLsb) |
            (uint32_t{m.fast_threshold_low_o} << spec::kRegFastThresholdFallbackLsb);
        return true;
      case spec::kRegMaxFeatures:
        v = m.max_features_o;
        return true;
      case spec::kRegMapBase:
        v = m.map_base_o;
        return true;
      case spec::kRegMapStride:
        v = m.map_stride_o;
        return true;
      case spec::kRegMapCount:
        v = m.map_count_o;
        return true;
      case spec::kRegQueryBase:
        v = m.query_base_o;
        return true;
      case spec::kRegQueryStride:
        v = m.query_stride_o;
        return true;
      case spec::kRegQueryCount:
        v = m.query_count_o;
        return true;
      case spec::kRegMatchResultBase:
        v = m.match_result_base_o;
        return true;
      case spec::kRegMatchResultSize:
        v = m.match_result_size_o;
        return true;
      case spec::kRegMatchGuide:
        v = m.match_guide_o;
        return true;
      case spec::kRegMatchWindow:
        v = m.match_window_o;
        return true;
      default:
        return false;
    }
  }

  // Every register's value (all are readable).
  std::map<uint32_t, uint32_t> snapshot() {
    std::map<uint32_t, uint32_t> s;
    for (const auto& r : spec::kMap) s[r.offset] = rd(r.offset);
    return s;
  }

  eslam::sim::SimCtrl<Model> sim;
  eslam::sim::SimBus<Model> bus;
  int start_pulses = 0;
  int start_long = 0;
  int match_pulses = 0;
  int follow_pulses = 0;  // match starts with QUERY_SOURCE 0

 private:
  static eslam::sim::AxiLiteMasterConfig master_config(unsigned ready_delay) {
    eslam::sim::AxiLiteMasterConfig c;
    c.ready_delay = ready_delay;
    c.addr_bits = spec::kRegAddrBits;
    return c;
  }
  bool start_prev = false;
};

std::vector<const spec::Reg*> registers_of(spec::Access a) {
  std::vector<const spec::Reg*> out;
  for (const auto& r : spec::kMap)
    if (r.access == a) out.push_back(&r);
  return out;
}

uint32_t strobe_mask(unsigned strb) {
  uint32_t m = 0;
  for (int i = 0; i < 4; ++i)
    if (strb & (1u << i)) m |= 0xFFu << (8 * i);
  return m;
}

TEST(RegfileRtl, GeneratedMapIsTheHandWrittenOne) {
  // The generated table the driver programs with (sw/common/tables.h) holds
  // exactly the registers and fields of spec::, in offset order.
  ASSERT_EQ(std::size(t::kRegisters), std::size(spec::kMap));
  for (size_t i = 0; i < std::size(spec::kMap); ++i) {
    const auto& g = t::kRegisters[i];
    const auto& w = spec::kMap[i];
    EXPECT_STREQ(g.name, w.name) << "register " << i;
    EXPECT_EQ(g.offset, w.offset) << w.name;
    EXPECT_EQ(static_cast<int>(g.access), static_cast<int>(w.access)) << w.name;
    EXPECT_EQ(g.reset, w.reset) << w.name;
    EXPECT_EQ(g.mask, w.mask) << w.name;
  }
  static_assert(static_cast<int>(t::RegAccess::kReadOnly) == static_cast<int>(spec::Access::kRO));
  static_assert(static_cast<int>(t::RegAccess::kReadWrite) == static_cast<int>(spec::Access::kRW));
  static_assert(static_cast<int>(t::RegAccess::kWriteOneToClear) ==
                static_cast<int>(spec::Access::kW1C));
  static_assert(static_cast<int>(t::RegAccess::kWritePulse) == static_cast<int>(spec::Access::kWO));
  ASSERT_EQ(std::size(t::kRegisterFields), std::size(spec::kFields));
  for (size_t i = 0; i < std::size(spec::kFields); ++i) {
    const auto& g = t::kRegisterFields[i];
    const auto& w = spec::kFields[i];
    EXPECT_STREQ(g.reg, w.reg) << "field " << i;
    EXPECT_STREQ(g.name, w.name) << "field " << i;
    EXPECT_EQ(g.mask, w.mask) << w.reg << "." << w.name;
  }
  EXPECT_EQ(t::kRegAddrBits, spec::kRegAddrBits);
  EXPECT_EQ(t::kRegVersionReset, spec::kVersionValue);
  EXPECT_EQ(t::kFastThresholdDefault, spec::kFastThresholdDefault);
  EXPECT_EQ(t::kFastThresholdLowDefault, spec::kFastThresholdLowDefault);
  EXPECT_EQ(t::kMaxFeatures, spec::kMaxFeatures);
  EXPECT_EQ(t::kFeatureRecordBytes, spec::kFeatureRecordBytes);
}

TEST(RegfileRtl, ResetValues) {
  Bench b;
  for (const auto& r : spec::kMap) EXPECT_EQ(b.rd(r.offset), r.reset & r.mask) << r.name;
  EXPECT_EQ(b.rd(spec::kRegId), 0x45534C4Du);
  EXPECT_EQ(b.rd(spec::kRegVersion), 0x00010002u);
  EXPECT_EQ(b.rd(spec::kRegMaxFeatures), 1024u);
  EXPECT_EQ(b.rd(spec::kRegFastThreshold), (uint32_t{spec::kFastThresholdLowDefault} << 8) |
                                               uint32_t{spec::kFastThresholdDefault});
  EXPECT_EQ(b.top().fast_threshold_o, spec::kFastThresholdDefault);
  EXPECT_EQ(b.top().fast_threshold_low_o, spec::kFastThresholdLowDefault);
  EXPECT_EQ(b.top().max_features_o, spec::kMaxFeatures);
  EXPECT_EQ(b.top().irq_o, 0);
  EXPECT_EQ(b.top().start_o, 0);
}

TEST(RegfileRtl, ReadWriteRegistersHoldRandomValuesUnderLateReady) {
  for (unsigned delay : {0u, 1u, 3u}) {
    for (uint32_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", ready delay " + std::to_string(delay));
      Bench b(delay);
      std::mt19937 rng(seed);
      for (int round = 0; round < 8; ++round) {
        std::map<uint32_t, uint32_t> want;
        for (const auto* r : registers_of(spec::Access::kRW)) {
          const uint32_t v = rng();
          b.wr(r->offset, v);
          want[r->offset] = v & r->mask;
        }
        for (const auto& [off, v] : want) {
          EXPECT_EQ(b.rd(off), v) << "offset " << off;
          uint32_t port = 0;
          if (b.port_of(off, port)) {
            EXPECT_EQ(port, v) << "port of offset " << off;
          }
        }
      }
      EXPECT_EQ(b.start_pulses, 0);
    }
  }
}

TEST(RegfileRtl, AllOnesAndZerosShowTheMasks) {
  Bench b;
  for (const auto* r : registers_of(spec::Access::kRW)) {
    b.wr(r->offset, 0xFFFFFFFFu);
    EXPECT_EQ(b.rd(r->offset), r->mask) << r->name;
    b.wr(r->offset, 0);
    EXPECT_EQ(b.rd(r->offset), 0u) << r->name;
  }
  // IMAGE_WIDTH keeps 12 bits, so an out-of-range 2047 or 4095 reaches the core's check.
  b.wr(spec::kRegImageWidth, 2047);
  EXPECT_EQ(b.top().image_width_o, 2047);
  b.wr(spec::kRegImageWidth, 4095);
  EXPECT_EQ(b.top().image_width_o, 4095);
}

TEST(RegfileRtl, ByteStrobesReplaceOnlyTheirBytes) {
  Bench b;
  std::mt19937 rng(7);
  for (const auto* r : registers_of(spec::Access::kRW)) {
    for (unsigned strb = 0; strb < 16; ++strb) {
      const uint32_t old = rng() & r->mask;
      const uint32_t v = rng();
      b.wr(r->offset, old);
      ASSERT_EQ(b.axi().write(r->offset, v, static_cast<uint8_t>(strb)), AxiLiteResp::kOkay);
      const uint32_t m = strobe_mask(strb);
      EXPECT_EQ(b.rd(r->offset), ((old & ~m) | (v & m)) & r->mask) << r->name << " strb " << strb;
    }
  }
  // START and W1C act only through a strobed byte 0.
  b.axi().write(spec::kRegCtrl, spec::kRegCtrlStartMask, 0xE);
  b.sim.tick();
  EXPECT_EQ(b.start_pulses, 0);
  b.pulse_done();
  b.axi().write(spec::kRegIrqStatus, spec::kRegIrqStatusMask, 0xE);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusDoneMask);
}

TEST(RegfileRtl, ReadOnlyRegistersIgnoreWrites) {
  Bench b;
  b.top().busy_i = 1;
  b.top().feature_count_i = 0x2A5;
  b.top().cycles_i = 0x89ABCDEFu;
  b.pulse_errors(spec::kRegErrorFlagsBadNMask);
  b.pulse_done();
  const auto before = b.snapshot();
  for (const auto* r : registers_of(spec::Access::kRO)) {
    EXPECT_EQ(b.axi().write(r->offset, 0xFFFFFFFFu), AxiLiteResp::kOkay) << r->name;
    EXPECT_EQ(b.axi().write(r->offset, 0), AxiLiteResp::kOkay) << r->name;
  }
  EXPECT_EQ(b.snapshot(), before);
  EXPECT_EQ(before.at(spec::kRegFeatureCount), 0x2A5u);
  EXPECT_EQ(before.at(spec::kRegCycles), 0x89ABCDEFu);
  EXPECT_EQ(before.at(spec::kRegStatus),
            spec::kRegStatusBusyMask | spec::kRegStatusDoneMask | spec::kRegStatusErrorMask);
}

TEST(RegfileRtl, StatusFollowsTheCore) {
  Bench b;
  std::mt19937 rng(11);
  for (int i = 0; i < 20; ++i) {
    const bool busy = rng() & 1;
    const uint32_t count = rng() & spec::kRegFeatureCountMask;
    const uint32_t cycles = rng();
    b.top().busy_i = busy;
    b.top().feature_count_i = static_cast<uint16_t>(count);
    b.top().cycles_i = cycles;
    EXPECT_EQ(b.rd(spec::kRegStatus) & spec::kRegStatusBusyMask,
              busy ? spec::kRegStatusBusyMask : 0u);
    EXPECT_EQ(b.rd(spec::kRegFeatureCount), count);
    EXPECT_EQ(b.rd(spec::kRegCycles), cycles);
  }
}

TEST(RegfileRtl, StartIsOneCyclePulseAndClearsDoneAndErrors) {
  Bench b;
  b.pulse_done();
  b.pulse_errors(spec::kRegErrorFlagsAxiReadErrorMask);
  EXPECT_EQ(b.rd(spec::kRegStatus), spec::kRegStatusDoneMask | spec::kRegStatusErrorMask);
  EXPECT_EQ(b.rd(spec::kRegCtrl), 0u);  // WO reads 0
  b.wr(spec::kRegCtrl, 0);              // a 0 does nothing
  b.sim.tick();
  EXPECT_EQ(b.start_pulses, 0);
  for (int run = 1; run <= 3; ++run) {
    b.wr(spec::kRegCtrl, 0xFFFFFFFFu);
    for (int i = 0; i < 5; ++i) b.sim.tick();
    EXPECT_EQ(b.start_pulses, run);
  }
  EXPECT_EQ(b.start_long, 0);
  EXPECT_EQ(b.rd(spec::kRegStatus), 0u);
  EXPECT_EQ(b.rd(spec::kRegErrorFlags), 0u);
  EXPECT_EQ(b.rd(spec::kRegCtrl), 0u);
  // Events stay until software clears them.
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusDoneMask | spec::kRegIrqStatusErrorMask);
}

TEST(RegfileRtl, StartWhileBusyIsIgnoredAndFlagged) {
  Bench b;
  b.pulse_done();
  b.top().busy_i = 1;
  b.wr(spec::kRegCtrl, spec::kRegCtrlStartMask);
  for (int i = 0; i < 5; ++i) b.sim.tick();
  EXPECT_EQ(b.start_pulses, 0);
  EXPECT_EQ(b.rd(spec::kRegErrorFlags), spec::kRegErrorFlagsStartWhileBusyMask);
  EXPECT_EQ(b.rd(spec::kRegStatus),
            spec::kRegStatusBusyMask | spec::kRegStatusDoneMask | spec::kRegStatusErrorMask);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusDoneMask | spec::kRegIrqStatusErrorMask);
  b.top().busy_i = 0;
  b.wr(spec::kRegCtrl, spec::kRegCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.start_pulses, 1);
  EXPECT_EQ(b.rd(spec::kRegErrorFlags), 0u);
}

// MATCH_CTRL.START: a matching-only run (QUERY_SOURCE 1) pulses the matcher
// alone; with QUERY_SOURCE 0 the extractor starts in the same cycle. Busy
// engines make it ignored and flagged in MATCH_ERROR_FLAGS only.
TEST(RegfileRtl, MatchStartFollowsTheQuerySource) {
  Bench b;
  b.wr(spec::kRegQuerySource, spec::kRegQuerySourceMemoryMask);
  b.wr(spec::kRegMatchCtrl, spec::kRegMatchCtrlStartMask);
  for (int i = 0; i < 5; ++i) b.sim.tick();
  EXPECT_EQ(b.match_pulses, 1);
  EXPECT_EQ(b.follow_pulses, 0);
  EXPECT_EQ(b.start_pulses, 0);
  b.top().busy_i = 1;  // an extraction runs: a memory-fed match may still start
  b.wr(spec::kRegMatchCtrl, spec::kRegMatchCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.match_pulses, 2);
  EXPECT_EQ(b.rd(spec::kRegMatchErrorFlags), 0u);
  // Following the extractor while it is busy: ignored, flagged.
  b.wr(spec::kRegQuerySource, 0);
  b.wr(spec::kRegMatchCtrl, spec::kRegMatchCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.match_pulses, 2);
  EXPECT_EQ(b.rd(spec::kRegMatchErrorFlags), spec::kRegMatchErrorFlagsStartWhileBusyMask);
  EXPECT_EQ(b.rd(spec::kRegErrorFlags), 0u);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusMatchErrorMask);
  b.top().busy_i = 0;
  b.pulse_done();
  b.wr(spec::kRegMatchCtrl, spec::kRegMatchCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.match_pulses, 3);
  EXPECT_EQ(b.follow_pulses, 1);
  EXPECT_EQ(b.start_pulses, 1);  // the extraction with it
  EXPECT_EQ(b.rd(spec::kRegMatchErrorFlags), 0u);
  EXPECT_EQ(b.rd(spec::kRegStatus) & spec::kRegStatusDoneMask, 0u);  // cleared as by START
  // The matcher busy: ignored and flagged.
  b.top().match_busy_i = 1;
  b.wr(spec::kRegMatchCtrl, spec::kRegMatchCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.match_pulses, 3);
  EXPECT_EQ(b.rd(spec::kRegMatchStatus),
            spec::kRegMatchStatusBusyMask | spec::kRegMatchStatusErrorMask);
  b.top().match_busy_i = 0;
  // Done and errors of the matcher, its interrupt bits.
  b.wr(spec::kRegIrqStatus, spec::kRegIrqStatusMask);
  b.wr(spec::kRegIrqEnable, spec::kRegIrqEnableMatchDoneMask);
  b.top().match_done_pulse_i = 1;
  b.top().match_error_flags_i = spec::kRegMatchErrorFlagsAxiReadErrorMask;
  b.top().match_count_i = 17;
  b.sim.tick();
  b.top().match_done_pulse_i = 0;
  b.top().match_error_flags_i = 0;
  EXPECT_EQ(b.top().irq_o, 1);
  EXPECT_EQ(b.rd(spec::kRegMatchStatus),
            spec::kRegMatchStatusDoneMask | spec::kRegMatchStatusErrorMask);
  EXPECT_EQ(b.rd(spec::kRegMatchErrorFlags), spec::kRegMatchErrorFlagsAxiReadErrorMask |
                                                 spec::kRegMatchErrorFlagsStartWhileBusyMask);
  EXPECT_EQ(b.rd(spec::kRegMatchCount), 17u);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus),
            spec::kRegIrqStatusMatchDoneMask | spec::kRegIrqStatusMatchErrorMask);
  EXPECT_EQ(b.rd(spec::kRegStatus) & spec::kRegStatusErrorMask, 0u);  // the extractor's untouched
}

TEST(RegfileRtl, ErrorFlagsAccumulateUntilStart) {
  Bench b;
  uint32_t want = 0;
  for (const auto& f : spec::kErrorFlagBits) {
    b.wr(spec::kRegIrqStatus, spec::kRegIrqStatusMask);
    EXPECT_EQ(b.rd(spec::kRegIrqStatus), 0u);
    b.pulse_errors(f.mask);
    want |= f.mask;
    EXPECT_EQ(b.rd(spec::kRegErrorFlags), want) << f.name;
    EXPECT_EQ(b.rd(spec::kRegStatus), spec::kRegStatusErrorMask) << f.name;
    EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusErrorMask) << f.name;
  }
  EXPECT_EQ(want, spec::kRegErrorFlagsMask);
  b.wr(spec::kRegCtrl, spec::kRegCtrlStartMask);
  EXPECT_EQ(b.rd(spec::kRegErrorFlags), 0u);
  EXPECT_EQ(b.rd(spec::kRegStatus), 0u);
}

TEST(RegfileRtl, WriteOneToClear) {
  Bench b;
  b.pulse_done();
  b.pulse_errors(spec::kRegErrorFlagsBadSizeMask);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusDoneMask | spec::kRegIrqStatusErrorMask);
  b.wr(spec::kRegIrqStatus, 0);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusDoneMask | spec::kRegIrqStatusErrorMask);
  b.wr(spec::kRegIrqStatus, spec::kRegIrqStatusDoneMask);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusErrorMask);
  b.wr(spec::kRegIrqStatus, 0xFFFFFFFFu);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), 0u);
  // ERROR_FLAGS and STATUS.DONE are not touched by the W1C.
  EXPECT_EQ(b.rd(spec::kRegErrorFlags), spec::kRegErrorFlagsBadSizeMask);
  EXPECT_EQ(b.rd(spec::kRegStatus), spec::kRegStatusDoneMask | spec::kRegStatusErrorMask);
}

TEST(RegfileRtl, AnEventInTheCycleOfItsClearWins) {
  Bench b;
  b.pulse_done();
  // Pulse done in the cycle after the AW handshake, when the write is applied.
  bool armed = true, fire = false;
  b.sim.on_sample([&] {
    auto& m = b.top();
    if (armed && m.s_axi_awvalid && m.s_axi_awready && m.s_axi_awaddr == spec::kRegIrqStatus) {
      fire = true;
      armed = false;
    }
  });
  b.sim.on_drive([&] {
    b.top().done_pulse_i = fire;
    fire = false;
  });
  b.wr(spec::kRegIrqStatus, spec::kRegIrqStatusDoneMask);
  EXPECT_FALSE(armed);
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), spec::kRegIrqStatusDoneMask);
  b.wr(spec::kRegIrqStatus, spec::kRegIrqStatusDoneMask);  // a clear alone still works
  EXPECT_EQ(b.rd(spec::kRegIrqStatus), 0u);
}

TEST(RegfileRtl, IrqIsEnableAndStatus) {
  Bench b;
  for (uint32_t en = 0; en < 4; ++en) {
    for (uint32_t st = 0; st < 4; ++st) {
      SCOPED_TRACE("enable " + std::to_string(en) + " status " + std::to_string(st));
      b.wr(spec::kRegIrqEnable, 0);
      b.wr(spec::kRegIrqStatus, spec::kRegIrqStatusMask);
      EXPECT_EQ(b.top().irq_o, 0);
      b.wr(spec::kRegIrqEnable, en);
      if (st & spec::kRegIrqStatusDoneMask) b.pulse_done();
      if (st & spec::kRegIrqStatusErrorMask) b.pulse_errors(spec::kRegErrorFlagsBadAlignMask);
      EXPECT_EQ(b.rd(spec::kRegIrqStatus), st);
      EXPECT_EQ(b.top().irq_o, (en & st) ? 1 : 0);
    }
  }
  // irq_o rises with IRQ_STATUS: right after the edge that takes the event.
  b.wr(spec::kRegIrqEnable, spec::kRegIrqEnableDoneMask);
  b.wr(spec::kRegIrqStatus, spec::kRegIrqStatusMask);
  EXPECT_EQ(b.top().irq_o, 0);
  b.pulse_done();
  EXPECT_EQ(b.top().irq_o, 1);
  b.wr(spec::kRegIrqStatus, spec::kRegIrqStatusDoneMask);
  EXPECT_EQ(b.top().irq_o, 0);
}

TEST(RegfileRtl, UnmappedAndMisalignedAnswerSlverrAndChangeNothing) {
  Bench b;
  std::mt19937 rng(5);
  for (const auto* r : registers_of(spec::Access::kRW)) b.wr(r->offset, rng());
  b.pulse_done();
  const auto before = b.snapshot();
  std::vector<uint32_t> bad = {0x01C, 0x050, 0x054, 0x07C, 0x09C, 0x0AC,
                               0x0C8, 0x0FC, 0x100, 0x800, 0xFFC};
  for (const auto& r : spec::kMap)
    for (uint32_t lo = 1; lo < 4; ++lo) bad.push_back(r.offset + lo);
  for (uint32_t a : bad) {
    const auto rd = b.axi().read(a);
    EXPECT_EQ(rd.resp, AxiLiteResp::kSlvErr) << "read " << a;
    EXPECT_EQ(rd.data, 0u) << "read " << a;
    EXPECT_EQ(b.axi().write(a, 0xFFFFFFFFu), AxiLiteResp::kSlvErr) << "write " << a;
  }
  EXPECT_EQ(b.start_pulses, 0);  // CTRL + 1..3 did not start
  EXPECT_EQ(b.snapshot(), before);
  // The bus error reaches the driver as an exception naming the offset.
  try {
    b.bus.read32(0x01C);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("0x01C answered SLVERR"), std::string::npos) << e.what();
  }
  EXPECT_THROW(b.bus.write32(0x021, 1), std::runtime_error);
  EXPECT_THROW(b.bus.read32(0x1000), std::runtime_error);  // outside the 12-bit window
}

TEST(RegfileRtl, AddressAndDataInEitherOrder) {
  Bench b;
  std::mt19937 rng(9);
  const WriteOrder orders[] = {WriteOrder::kTogether, WriteOrder::kAddressFirst,
                               WriteOrder::kDataFirst};
  for (WriteOrder order : orders) {
    for (unsigned gap = 0; gap < 4; ++gap) {
      SCOPED_TRACE("order " + std::to_string(static_cast<int>(order)) + " gap " +
                   std::to_string(gap));
      for (const auto* r : registers_of(spec::Access::kRW)) {
        const uint32_t v = rng();
        ASSERT_EQ(b.axi().write(r->offset, v, 0xF, order, gap), AxiLiteResp::kOkay);
        EXPECT_EQ(b.rd(r->offset), v & r->mask) << r->name;
      }
      const int pulses = b.start_pulses;
      EXPECT_EQ(b.axi().write(spec::kRegCtrl, 1, 0xF, order, gap), AxiLiteResp::kOkay);
      b.sim.tick();
      EXPECT_EQ(b.start_pulses, pulses + 1);
      EXPECT_EQ(b.axi().write(0x01C, 1, 0xF, order, gap), AxiLiteResp::kSlvErr);
    }
  }
  EXPECT_EQ(b.start_long, 0);
}

// The core behind the register file, faked: start_o -> busy for `cycles`
// cycles -> done pulse with the scripted results. The configuration is
// captured at start_o, as the core latches it.
struct FakeCore {
  uint32_t cycles = 200;
  uint32_t feature_count = 0;
  uint32_t errors = 0;
  std::map<uint32_t, uint32_t> latched;
  int runs = 0;

  void attach(Bench& b) {
    b.sim.on_sample([this, &b] {
      if (!b.top().start_o) return;
      started_ = true;
      for (const auto* r : registers_of(spec::Access::kRW)) {
        uint32_t v = 0;
        if (b.port_of(r->offset, v)) latched[r->offset] = v;
      }
    });
    b.sim.on_drive([this, &b] {
      auto& m = b.top();
      m.done_pulse_i = 0;
      m.error_flags_i = 0;
      if (started_) {
        started_ = false;
        m.busy_i = 1;
        left_ = cycles;
      } else if (m.busy_i && --left_ == 0) {
        m.busy_i = 0;
        m.done_pulse_i = 1;
        m.error_flags_i = static_cast<uint16_t>(errors);
        m.feature_count_i = static_cast<uint16_t>(feature_count);
        m.cycles_i = cycles;
        ++runs;
      }
    });
  }

 private:
  bool started_ = false;
  uint32_t left_ = 0;
};

TEST(RegfileRtl, DriverRunsItsSequenceOverSimBus) {
  Bench b(1);
  FakeCore core;
  core.attach(b);
  eslam::driver::Accelerator acc(b.bus);
  acc.check_device();

  eslam::driver::ExtractionConfig c;
  c.image_base = 0x1000'0000;
  c.image_stride = 648;
  c.image_width = 640;
  c.image_height = 480;
  c.scratch_base = 0x1100'0000;
  c.scratch_size = 0x40000;
  c.result_base = 0x1200'0000;
  c.result_size = 1024 * spec::kFeatureRecordBytes;
  c.fast_threshold = 31;
  c.fast_threshold_low = 8;
  c.max_features = 700;
  eslam::driver::WaitBudget budget;
  budget.cycles = 5000;

  core.feature_count = 700;
  core.cycles = 1234;
  const auto r = acc.run(c, budget);
  EXPECT_EQ(r.feature_count, 700u);
  EXPECT_EQ(r.cycles, 1234u);
  EXPECT_EQ(core.runs, 1);
  EXPECT_EQ(b.start_pulses, 1);
  EXPECT_EQ(core.latched.at(spec::kRegImageBase), c.image_base);
  EXPECT_EQ(core.latched.at(spec::kRegImageStride), c.image_stride);
  EXPECT_EQ(core.latched.at(spec::kRegImageWidth), c.image_width);
  EXPECT_EQ(core.latched.at(spec::kRegImageHeight), c.image_height);
  EXPECT_EQ(core.latched.at(spec::kRegScratchBase), c.scratch_base);
  EXPECT_EQ(core.latched.at(spec::kRegScratchSize), c.scratch_size);
  EXPECT_EQ(core.latched.at(spec::kRegResultBase), c.result_base);
  EXPECT_EQ(core.latched.at(spec::kRegResultSize), c.result_size);
  EXPECT_EQ(core.latched.at(spec::kRegFastThreshold), (8u << 8) | 31u);
  EXPECT_EQ(core.latched.at(spec::kRegMaxFeatures), 700u);

  // A failing run: the flag comes back as the driver's message.
  core.errors = spec::kRegErrorFlagsBadSizeMask;
  c.image_width = 2000;
  try {
    acc.run(c, budget);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ERROR_FLAGS.BAD_SIZE: image 2000x480"), std::string::npos)
        << e.what();
  }

  // The next START clears the flags; a run still in progress refuses START;
  // a too-small budget times out.
  core.errors = 0;
  core.cycles = 3000;
  c.image_width = 640;
  acc.configure(c);
  acc.start();
  EXPECT_THROW(acc.start(), std::runtime_error);
  budget.cycles = 100;
  EXPECT_THROW(acc.wait_done(budget), std::runtime_error);
  budget.cycles = 5000;
  acc.wait_done(budget);
  EXPECT_EQ(acc.result().cycles, 3000u);
  EXPECT_EQ(core.runs, 3);
  EXPECT_EQ(b.start_pulses, 3);
  EXPECT_EQ(b.start_long, 0);
}

TEST(RegfileRtl, DriverSeesIrqOnDone) {
  Bench b;
  FakeCore core;
  core.attach(b);
  b.wr(spec::kRegIrqEnable, spec::kRegIrqEnableDoneMask);
  eslam::driver::Accelerator acc(b.bus);
  acc.start();
  EXPECT_EQ(b.top().irq_o, 0);
  b.sim.run_until([&] { return b.top().irq_o != 0; }, 1000);
  EXPECT_EQ(b.rd(spec::kRegStatus), spec::kRegStatusDoneMask);
}

}  // namespace
