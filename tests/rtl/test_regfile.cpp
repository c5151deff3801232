// eslam_regfile through the AXI4-Lite master (sim/axi_lite_master.h) against
// the generated register map (sw/common/tables.h): reset values, RW read-back
// with masks and strobes, RO and W1C semantics, the START pulse, the status
// inputs, ERROR_FLAGS, irq_o, SLVERR, AW / W in both orders under late
// B / R ready. Then the driver (sw/driver) runs its whole sequence over SimBus
// with the core faked in the test.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "Veslam_regfile.h"
#include "common/tables.h"
#include "driver/accelerator.h"
#include "sim/axi_lite_master.h"
#include "sim/sim_ctrl.h"

namespace {

namespace t = eslam::tables;
using eslam::sim::AxiLiteResp;
using eslam::sim::WriteOrder;
using Model = Veslam_regfile;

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
      case t::kRegImageBase:
        v = m.image_base_o;
        return true;
      case t::kRegImageStride:
        v = m.image_stride_o;
        return true;
      case t::kRegImageWidth:
        v = m.image_width_o;
        return true;
      case t::kRegImageHeight:
        v = m.image_height_o;
        return true;
      case t::kRegScratchBase:
        v = m.scratch_base_o;
        return true;
      case t::kRegScratchSize:
        v = m.scratch_size_o;
        return true;
      case t::kRegResultBase:
        v = m.result_base_o;
        return true;
      case t::kRegResultSize:
        v = m.result_size_o;
        return true;
      case t::kRegFastThreshold:
        v = (uint32_t{m.fast_threshold_o} << t::kRegFastThresholdMainLsb) |
            (uint32_t{m.fast_threshold_low_o} << t::kRegFastThresholdFallbackLsb);
        return true;
      case t::kRegMaxFeatures:
        v = m.max_features_o;
        return true;
      case t::kRegMapBase:
        v = m.map_base_o;
        return true;
      case t::kRegMapStride:
        v = m.map_stride_o;
        return true;
      case t::kRegMapCount:
        v = m.map_count_o;
        return true;
      case t::kRegQueryBase:
        v = m.query_base_o;
        return true;
      case t::kRegQueryStride:
        v = m.query_stride_o;
        return true;
      case t::kRegQueryCount:
        v = m.query_count_o;
        return true;
      case t::kRegMatchResultBase:
        v = m.match_result_base_o;
        return true;
      case t::kRegMatchResultSize:
        v = m.match_result_size_o;
        return true;
      default:
        return false;
    }
  }

  // Every register's value (all are readable).
  std::map<uint32_t, uint32_t> snapshot() {
    std::map<uint32_t, uint32_t> s;
    for (const auto& r : t::kRegisters) s[r.offset] = rd(r.offset);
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
    c.addr_bits = t::kRegAddrBits;
    return c;
  }
  bool start_prev = false;
};

std::vector<const t::RegisterInfo*> registers_of(t::RegAccess a) {
  std::vector<const t::RegisterInfo*> out;
  for (const auto& r : t::kRegisters)
    if (r.access == a) out.push_back(&r);
  return out;
}

uint32_t strobe_mask(unsigned strb) {
  uint32_t m = 0;
  for (int i = 0; i < 4; ++i)
    if (strb & (1u << i)) m |= 0xFFu << (8 * i);
  return m;
}

TEST(RegfileRtl, ResetValues) {
  Bench b;
  for (const auto& r : t::kRegisters) EXPECT_EQ(b.rd(r.offset), r.reset & r.mask) << r.name;
  EXPECT_EQ(b.rd(t::kRegId), 0x45534C4Du);
  EXPECT_EQ(b.rd(t::kRegFastThreshold),
            (uint32_t{t::kFastThresholdLowDefault} << 8) | uint32_t{t::kFastThresholdDefault});
  EXPECT_EQ(b.top().fast_threshold_o, t::kFastThresholdDefault);
  EXPECT_EQ(b.top().fast_threshold_low_o, t::kFastThresholdLowDefault);
  EXPECT_EQ(b.top().max_features_o, t::kMaxFeatures);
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
        for (const auto* r : registers_of(t::RegAccess::kReadWrite)) {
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
  for (const auto* r : registers_of(t::RegAccess::kReadWrite)) {
    b.wr(r->offset, 0xFFFFFFFFu);
    EXPECT_EQ(b.rd(r->offset), r->mask) << r->name;
    b.wr(r->offset, 0);
    EXPECT_EQ(b.rd(r->offset), 0u) << r->name;
  }
  // IMAGE_WIDTH keeps 12 bits, so an out-of-range 2047 or 4095 reaches the core's check.
  b.wr(t::kRegImageWidth, 2047);
  EXPECT_EQ(b.top().image_width_o, 2047);
  b.wr(t::kRegImageWidth, 4095);
  EXPECT_EQ(b.top().image_width_o, 4095);
}

TEST(RegfileRtl, ByteStrobesReplaceOnlyTheirBytes) {
  Bench b;
  std::mt19937 rng(7);
  for (const auto* r : registers_of(t::RegAccess::kReadWrite)) {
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
  b.axi().write(t::kRegCtrl, t::kRegCtrlStartMask, 0xE);
  b.sim.tick();
  EXPECT_EQ(b.start_pulses, 0);
  b.pulse_done();
  b.axi().write(t::kRegIrqStatus, t::kRegIrqStatusMask, 0xE);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusDoneMask);
}

TEST(RegfileRtl, ReadOnlyRegistersIgnoreWrites) {
  Bench b;
  b.top().busy_i = 1;
  b.top().feature_count_i = 0x2A5;
  b.top().cycles_i = 0x89ABCDEFu;
  b.pulse_errors(t::kRegErrorFlagsBadNMask);
  b.pulse_done();
  const auto before = b.snapshot();
  for (const auto* r : registers_of(t::RegAccess::kReadOnly)) {
    EXPECT_EQ(b.axi().write(r->offset, 0xFFFFFFFFu), AxiLiteResp::kOkay) << r->name;
    EXPECT_EQ(b.axi().write(r->offset, 0), AxiLiteResp::kOkay) << r->name;
  }
  EXPECT_EQ(b.snapshot(), before);
  EXPECT_EQ(before.at(t::kRegFeatureCount), 0x2A5u);
  EXPECT_EQ(before.at(t::kRegCycles), 0x89ABCDEFu);
  EXPECT_EQ(before.at(t::kRegStatus),
            t::kRegStatusBusyMask | t::kRegStatusDoneMask | t::kRegStatusErrorMask);
}

TEST(RegfileRtl, StatusFollowsTheCore) {
  Bench b;
  std::mt19937 rng(11);
  for (int i = 0; i < 20; ++i) {
    const bool busy = rng() & 1;
    const uint32_t count = rng() & t::kRegFeatureCountMask;
    const uint32_t cycles = rng();
    b.top().busy_i = busy;
    b.top().feature_count_i = static_cast<uint16_t>(count);
    b.top().cycles_i = cycles;
    EXPECT_EQ(b.rd(t::kRegStatus) & t::kRegStatusBusyMask, busy ? t::kRegStatusBusyMask : 0u);
    EXPECT_EQ(b.rd(t::kRegFeatureCount), count);
    EXPECT_EQ(b.rd(t::kRegCycles), cycles);
  }
}

TEST(RegfileRtl, StartIsOneCyclePulseAndClearsDoneAndErrors) {
  Bench b;
  b.pulse_done();
  b.pulse_errors(t::kRegErrorFlagsAxiReadErrorMask);
  EXPECT_EQ(b.rd(t::kRegStatus), t::kRegStatusDoneMask | t::kRegStatusErrorMask);
  EXPECT_EQ(b.rd(t::kRegCtrl), 0u);  // WO reads 0
  b.wr(t::kRegCtrl, 0);              // a 0 does nothing
  b.sim.tick();
  EXPECT_EQ(b.start_pulses, 0);
  for (int run = 1; run <= 3; ++run) {
    b.wr(t::kRegCtrl, 0xFFFFFFFFu);
    for (int i = 0; i < 5; ++i) b.sim.tick();
    EXPECT_EQ(b.start_pulses, run);
  }
  EXPECT_EQ(b.start_long, 0);
  EXPECT_EQ(b.rd(t::kRegStatus), 0u);
  EXPECT_EQ(b.rd(t::kRegErrorFlags), 0u);
  EXPECT_EQ(b.rd(t::kRegCtrl), 0u);
  // Events stay until software clears them.
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusDoneMask | t::kRegIrqStatusErrorMask);
}

TEST(RegfileRtl, StartWhileBusyIsIgnoredAndFlagged) {
  Bench b;
  b.pulse_done();
  b.top().busy_i = 1;
  b.wr(t::kRegCtrl, t::kRegCtrlStartMask);
  for (int i = 0; i < 5; ++i) b.sim.tick();
  EXPECT_EQ(b.start_pulses, 0);
  EXPECT_EQ(b.rd(t::kRegErrorFlags), t::kRegErrorFlagsStartWhileBusyMask);
  EXPECT_EQ(b.rd(t::kRegStatus),
            t::kRegStatusBusyMask | t::kRegStatusDoneMask | t::kRegStatusErrorMask);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusDoneMask | t::kRegIrqStatusErrorMask);
  b.top().busy_i = 0;
  b.wr(t::kRegCtrl, t::kRegCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.start_pulses, 1);
  EXPECT_EQ(b.rd(t::kRegErrorFlags), 0u);
}

// MATCH_CTRL.START: a matching-only run (QUERY_SOURCE 1) pulses the matcher
// alone; with QUERY_SOURCE 0 the extractor starts in the same cycle. Busy
// engines make it ignored and flagged in MATCH_ERROR_FLAGS only.
TEST(RegfileRtl, MatchStartFollowsTheQuerySource) {
  Bench b;
  b.wr(t::kRegQuerySource, t::kRegQuerySourceMemoryMask);
  b.wr(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
  for (int i = 0; i < 5; ++i) b.sim.tick();
  EXPECT_EQ(b.match_pulses, 1);
  EXPECT_EQ(b.follow_pulses, 0);
  EXPECT_EQ(b.start_pulses, 0);
  b.top().busy_i = 1;  // an extraction runs: a memory-fed match may still start
  b.wr(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.match_pulses, 2);
  EXPECT_EQ(b.rd(t::kRegMatchErrorFlags), 0u);
  // Following the extractor while it is busy: ignored, flagged.
  b.wr(t::kRegQuerySource, 0);
  b.wr(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.match_pulses, 2);
  EXPECT_EQ(b.rd(t::kRegMatchErrorFlags), t::kRegMatchErrorFlagsStartWhileBusyMask);
  EXPECT_EQ(b.rd(t::kRegErrorFlags), 0u);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusMatchErrorMask);
  b.top().busy_i = 0;
  b.pulse_done();
  b.wr(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.match_pulses, 3);
  EXPECT_EQ(b.follow_pulses, 1);
  EXPECT_EQ(b.start_pulses, 1);  // the extraction with it
  EXPECT_EQ(b.rd(t::kRegMatchErrorFlags), 0u);
  EXPECT_EQ(b.rd(t::kRegStatus) & t::kRegStatusDoneMask, 0u);  // cleared as by START
  // The matcher busy: ignored and flagged.
  b.top().match_busy_i = 1;
  b.wr(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
  b.sim.tick();
  EXPECT_EQ(b.match_pulses, 3);
  EXPECT_EQ(b.rd(t::kRegMatchStatus),
            t::kRegMatchStatusBusyMask | t::kRegMatchStatusErrorMask);
  b.top().match_busy_i = 0;
  // Done and errors of the matcher, its interrupt bits.
  b.wr(t::kRegIrqStatus, t::kRegIrqStatusMask);
  b.wr(t::kRegIrqEnable, t::kRegIrqEnableMatchDoneMask);
  b.top().match_done_pulse_i = 1;
  b.top().match_error_flags_i = t::kRegMatchErrorFlagsAxiReadErrorMask;
  b.top().match_count_i = 17;
  b.sim.tick();
  b.top().match_done_pulse_i = 0;
  b.top().match_error_flags_i = 0;
  EXPECT_EQ(b.top().irq_o, 1);
  EXPECT_EQ(b.rd(t::kRegMatchStatus), t::kRegMatchStatusDoneMask | t::kRegMatchStatusErrorMask);
  EXPECT_EQ(b.rd(t::kRegMatchErrorFlags),
            t::kRegMatchErrorFlagsAxiReadErrorMask | t::kRegMatchErrorFlagsStartWhileBusyMask);
  EXPECT_EQ(b.rd(t::kRegMatchCount), 17u);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusMatchDoneMask | t::kRegIrqStatusMatchErrorMask);
  EXPECT_EQ(b.rd(t::kRegStatus) & t::kRegStatusErrorMask, 0u);  // the extractor's untouched
}

TEST(RegfileRtl, ErrorFlagsAccumulateUntilStart) {
  Bench b;
  uint32_t want = 0;
  for (const auto& f : t::kRegisterFields) {
    if (std::string(f.reg) != "ERROR_FLAGS") continue;
    b.wr(t::kRegIrqStatus, t::kRegIrqStatusMask);
    EXPECT_EQ(b.rd(t::kRegIrqStatus), 0u);
    b.pulse_errors(f.mask);
    want |= f.mask;
    EXPECT_EQ(b.rd(t::kRegErrorFlags), want) << f.name;
    EXPECT_EQ(b.rd(t::kRegStatus), t::kRegStatusErrorMask) << f.name;
    EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusErrorMask) << f.name;
  }
  EXPECT_EQ(want, t::kRegErrorFlagsMask);
  b.wr(t::kRegCtrl, t::kRegCtrlStartMask);
  EXPECT_EQ(b.rd(t::kRegErrorFlags), 0u);
  EXPECT_EQ(b.rd(t::kRegStatus), 0u);
}

TEST(RegfileRtl, WriteOneToClear) {
  Bench b;
  b.pulse_done();
  b.pulse_errors(t::kRegErrorFlagsBadSizeMask);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusDoneMask | t::kRegIrqStatusErrorMask);
  b.wr(t::kRegIrqStatus, 0);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusDoneMask | t::kRegIrqStatusErrorMask);
  b.wr(t::kRegIrqStatus, t::kRegIrqStatusDoneMask);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusErrorMask);
  b.wr(t::kRegIrqStatus, 0xFFFFFFFFu);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), 0u);
  // ERROR_FLAGS and STATUS.DONE are not touched by the W1C.
  EXPECT_EQ(b.rd(t::kRegErrorFlags), t::kRegErrorFlagsBadSizeMask);
  EXPECT_EQ(b.rd(t::kRegStatus), t::kRegStatusDoneMask | t::kRegStatusErrorMask);
}

TEST(RegfileRtl, AnEventInTheCycleOfItsClearWins) {
  Bench b;
  b.pulse_done();
  // Pulse done in the cycle after the AW handshake, when the write is applied.
  bool armed = true, fire = false;
  b.sim.on_sample([&] {
    auto& m = b.top();
    if (armed && m.s_axi_awvalid && m.s_axi_awready && m.s_axi_awaddr == t::kRegIrqStatus) {
      fire = true;
      armed = false;
    }
  });
  b.sim.on_drive([&] {
    b.top().done_pulse_i = fire;
    fire = false;
  });
  b.wr(t::kRegIrqStatus, t::kRegIrqStatusDoneMask);
  EXPECT_FALSE(armed);
  EXPECT_EQ(b.rd(t::kRegIrqStatus), t::kRegIrqStatusDoneMask);
  b.wr(t::kRegIrqStatus, t::kRegIrqStatusDoneMask);  // a clear alone still works
  EXPECT_EQ(b.rd(t::kRegIrqStatus), 0u);
}

TEST(RegfileRtl, IrqIsEnableAndStatus) {
  Bench b;
  for (uint32_t en = 0; en < 4; ++en) {
    for (uint32_t st = 0; st < 4; ++st) {
      SCOPED_TRACE("enable " + std::to_string(en) + " status " + std::to_string(st));
      b.wr(t::kRegIrqEnable, 0);
      b.wr(t::kRegIrqStatus, t::kRegIrqStatusMask);
      EXPECT_EQ(b.top().irq_o, 0);
      b.wr(t::kRegIrqEnable, en);
      if (st & t::kRegIrqStatusDoneMask) b.pulse_done();
      if (st & t::kRegIrqStatusErrorMask) b.pulse_errors(t::kRegErrorFlagsBadAlignMask);
      EXPECT_EQ(b.rd(t::kRegIrqStatus), st);
      EXPECT_EQ(b.top().irq_o, (en & st) ? 1 : 0);
    }
  }
  // irq_o rises with IRQ_STATUS: right after the edge that takes the event.
  b.wr(t::kRegIrqEnable, t::kRegIrqEnableDoneMask);
  b.wr(t::kRegIrqStatus, t::kRegIrqStatusMask);
  EXPECT_EQ(b.top().irq_o, 0);
  b.pulse_done();
  EXPECT_EQ(b.top().irq_o, 1);
  b.wr(t::kRegIrqStatus, t::kRegIrqStatusDoneMask);
  EXPECT_EQ(b.top().irq_o, 0);
}

TEST(RegfileRtl, UnmappedAndMisalignedAnswerSlverrAndChangeNothing) {
  Bench b;
  std::mt19937 rng(5);
  for (const auto* r : registers_of(t::RegAccess::kReadWrite)) b.wr(r->offset, rng());
  b.pulse_done();
  const auto before = b.snapshot();
  std::vector<uint32_t> bad = {0x01C, 0x050, 0x054, 0x07C, 0x09C, 0x0AC,
                               0x0C0, 0x0FC, 0x100, 0x800, 0xFFC};
  for (const auto& r : t::kRegisters)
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
      for (const auto* r : registers_of(t::RegAccess::kReadWrite)) {
        const uint32_t v = rng();
        ASSERT_EQ(b.axi().write(r->offset, v, 0xF, order, gap), AxiLiteResp::kOkay);
        EXPECT_EQ(b.rd(r->offset), v & r->mask) << r->name;
      }
      const int pulses = b.start_pulses;
      EXPECT_EQ(b.axi().write(t::kRegCtrl, 1, 0xF, order, gap), AxiLiteResp::kOkay);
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
      for (const auto* r : registers_of(t::RegAccess::kReadWrite)) {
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
  c.result_size = 1024 * t::kFeatureRecordBytes;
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
  EXPECT_EQ(core.latched.at(t::kRegImageBase), c.image_base);
  EXPECT_EQ(core.latched.at(t::kRegImageStride), c.image_stride);
  EXPECT_EQ(core.latched.at(t::kRegImageWidth), c.image_width);
  EXPECT_EQ(core.latched.at(t::kRegImageHeight), c.image_height);
  EXPECT_EQ(core.latched.at(t::kRegScratchBase), c.scratch_base);
  EXPECT_EQ(core.latched.at(t::kRegScratchSize), c.scratch_size);
  EXPECT_EQ(core.latched.at(t::kRegResultBase), c.result_base);
  EXPECT_EQ(core.latched.at(t::kRegResultSize), c.result_size);
  EXPECT_EQ(core.latched.at(t::kRegFastThreshold), (8u << 8) | 31u);
  EXPECT_EQ(core.latched.at(t::kRegMaxFeatures), 700u);

  // A failing run: the flag comes back as the driver's message.
  core.errors = t::kRegErrorFlagsBadSizeMask;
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
  b.wr(t::kRegIrqEnable, t::kRegIrqEnableDoneMask);
  eslam::driver::Accelerator acc(b.bus);
  acc.start();
  EXPECT_EQ(b.top().irq_o, 0);
  b.sim.run_until([&] { return b.top().irq_o != 0; }, 1000);
  EXPECT_EQ(b.rd(t::kRegStatus), t::kRegStatusDoneMask);
}

}  // namespace
