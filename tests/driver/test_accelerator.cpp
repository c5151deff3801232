// The register-level driver against a fake device: an in-memory Bus that keeps
// the generated register map's semantics (reset values, masks, RO / RW / W1C /
// WO, SLVERR for unmapped or misaligned offsets) and scripted cores behind
// CTRL.START (the extractor) and MATCH_CTRL.START (the matcher, which with
// QUERY_SOURCE 0 also starts an extraction and matches only after it, as
// rtl/eslam_regfile.sv describes). The same driver runs on the verilated
// register file in tests/rtl/test_regfile.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/tables.h"
#include "driver/accelerator.h"
#include "driver/bus.h"
#include "support/errors.h"

namespace {

namespace t = eslam::tables;
using namespace eslam::driver;  // Accelerator, ExtractionConfig, MatchConfig, QuerySource

// What a fake engine does after its START: the extractor after CTRL.START,
// the matcher after MATCH_CTRL.START (following the extractor: once the
// extraction has finished).
struct FakeJob {
  uint32_t polls = 3;      // wait_until steps until it finishes
  uint32_t count = 0;      // FEATURE_COUNT / MATCH_COUNT at the end
  uint32_t cycles = 0;     // CYCLES / MATCH_CYCLES at the end
  uint32_t errors = 0;     // ERROR_FLAGS / MATCH_ERROR_FLAGS bits raised at the end
  bool pulse_done = true;  // false: aborts with BUSY low and no DONE
  bool hang = false;       // never finishes
};
using FakeRun = FakeJob;
using FakeMatch = FakeJob;

// A job that never finishes.
FakeJob hanging() {
  FakeJob j;
  j.hang = true;
  return j;
}

// A job that ends raising `errors` with BUSY low and no DONE.
FakeJob aborting(uint32_t errors) {
  FakeJob j;
  j.errors = errors;
  j.pulse_done = false;
  return j;
}

// A wait budget of `n` simulated cycles.
WaitBudget budget_of(uint64_t n) {
  WaitBudget b;
  b.cycles = n;
  return b;
}

class FakeDevice : public eslam::driver::Bus {
 public:
  FakeDevice() {
    for (const auto& r : t::kRegisters) regs_[r.offset] = r.reset & r.mask;
  }

  uint32_t read32(uint32_t offset) override {
    const t::RegisterInfo& r = find(offset, "read");
    if (r.access == t::RegAccess::kWritePulse) return 0;
    for (const Engine* e : {&ext_, &match_})
      if (offset == e->status)
        return (e->busy ? e->status_busy : 0u) | (e->done ? e->status_done : 0u) |
               (regs_[e->error_flags] ? e->status_error : 0u);
    return regs_[offset];
  }

  void write32(uint32_t offset, uint32_t value) override {
    const t::RegisterInfo& r = find(offset, "write");
    writes.push_back({offset, value});
    switch (r.access) {
      case t::RegAccess::kReadOnly:
        break;
      case t::RegAccess::kReadWrite:
        regs_[offset] = value & r.mask;
        break;
      case t::RegAccess::kWriteOneToClear:
        regs_[offset] &= ~value;
        break;
      case t::RegAccess::kWritePulse:
        if (offset == t::kRegCtrl && (value & t::kRegCtrlStartMask)) start();
        if (offset == t::kRegMatchCtrl && (value & t::kRegMatchCtrlStartMask)) start_match();
        break;
    }
  }

  bool wait_until(const std::function<bool()>& done, const WaitBudget& budget) override {
    for (uint64_t i = 0; i < budget.cycles; ++i) {
      if (done()) return true;
      step();
    }
    return done();
  }

  // Test controls.
  void set(uint32_t offset, uint32_t value) { regs_[offset] = value; }  // behind the bus
  uint32_t reg(uint32_t offset) { return regs_.at(offset); }
  void next_run(const FakeRun& run) { ext_.job = run; }
  void next_match(const FakeMatch& match) { match_.job = match; }
  bool absent = false;  // every access fails like an unmapped bus
  int starts = 0;        // extractions started (by CTRL or a following MATCH_CTRL)
  int match_starts = 0;  // matching runs started
  std::vector<std::pair<uint32_t, uint32_t>> writes;

 private:
  // One engine: its registers and IRQ_STATUS bits, its job and its state.
  struct Engine {
    uint32_t status, status_busy, status_done, status_error;  // STATUS register and bits
    uint32_t error_flags, start_while_busy;                   // ERROR_FLAGS register and bit
    uint32_t count, cycles;                                   // registers set at the end
    uint32_t irq_done, irq_error;                             // IRQ_STATUS bits
    FakeJob job{};
    bool busy = false, done = false;
    uint32_t elapsed = 0;
  };

  const t::RegisterInfo& find(uint32_t offset, const char* what) {
    if (!absent && offset % 4 == 0)
      for (const auto& r : t::kRegisters)
        if (r.offset == offset) return r;
    throw std::runtime_error(std::string("FakeDevice: ") + what + " of offset " +
                             std::to_string(offset) + " answered SLVERR");
  }

  // A START of `e`: ignored and flagged (START_WHILE_BUSY) when `busy`, else
  // its job runs from now on; whether it started.
  bool start(Engine& e, bool busy) {
    if (busy) {
      regs_[e.error_flags] |= e.start_while_busy;
      regs_[t::kRegIrqStatus] |= e.irq_error;
      return false;
    }
    e.busy = true;
    e.done = false;
    regs_[e.error_flags] = 0;
    e.elapsed = 0;
    return true;
  }

  void start() {
    if (start(ext_, ext_.busy)) ++starts;
  }

  // MATCH_CTRL.START: ignored (START_WHILE_BUSY) while the matcher, or with
  // QUERY_SOURCE 0 the extractor, is busy; with QUERY_SOURCE 0 it starts an
  // extraction too.
  void start_match() {
    const bool follow = !(regs_[t::kRegQuerySource] & t::kRegQuerySourceMemoryMask);
    if (!start(match_, match_.busy || (follow && ext_.busy))) return;
    ++match_starts;
    m_follow_ = follow;
    if (follow) start();
  }

  void step() {
    advance(ext_, false, 0);
    // Following: matching after the extraction, failed if the extraction did.
    advance(match_, m_follow_ && ext_.busy,
            m_follow_ && regs_[t::kRegErrorFlags] ? t::kRegMatchErrorFlagsExtractionFailedMask : 0);
  }

  // One wait step of `e` (none while `held`): after job.polls of them the job
  // ends with its counts, its error bits and `more_errors`.
  void advance(Engine& e, bool held, uint32_t more_errors) {
    if (!e.busy || e.job.hang || held || ++e.elapsed < e.job.polls) return;
    e.busy = false;
    regs_[e.count] = e.job.count;
    regs_[e.cycles] = e.job.cycles;
    const uint32_t errors = e.job.errors | more_errors;
    regs_[e.error_flags] |= errors;
    if (errors) regs_[t::kRegIrqStatus] |= e.irq_error;
    if (e.job.pulse_done) {
      e.done = true;
      regs_[t::kRegIrqStatus] |= e.irq_done;
    }
  }

  std::map<uint32_t, uint32_t> regs_;
  Engine ext_{t::kRegStatus, t::kRegStatusBusyMask, t::kRegStatusDoneMask, t::kRegStatusErrorMask,
              t::kRegErrorFlags, t::kRegErrorFlagsStartWhileBusyMask,
              t::kRegFeatureCount, t::kRegCycles,
              t::kRegIrqStatusDoneMask, t::kRegIrqStatusErrorMask};
  Engine match_{t::kRegMatchStatus, t::kRegMatchStatusBusyMask, t::kRegMatchStatusDoneMask,
                t::kRegMatchStatusErrorMask,
                t::kRegMatchErrorFlags, t::kRegMatchErrorFlagsStartWhileBusyMask,
                t::kRegMatchCount, t::kRegMatchCycles,
                t::kRegIrqStatusMatchDoneMask, t::kRegIrqStatusMatchErrorMask};
  bool m_follow_ = false;
};

// A device whose register at `offset` keeps only the bits of `mask`: one
// narrower than the driver's register map.
class NarrowDevice : public FakeDevice {
 public:
  NarrowDevice(uint32_t offset, uint32_t mask) : offset_(offset), mask_(mask) {}
  void write32(uint32_t offset, uint32_t value) override {
    FakeDevice::write32(offset, offset == offset_ ? value & mask_ : value);
  }

 private:
  uint32_t offset_, mask_;
};

// The name of the register at `offset`.
std::string register_name(uint32_t offset) {
  for (const auto& r : t::kRegisters)
    if (r.offset == offset) return r.name;
  return "offset " + std::to_string(offset);
}

// Every {register offset, value} holds that value on `dev`.
void expect_registers(FakeDevice& dev,
                      std::initializer_list<std::pair<uint32_t, uint32_t>> registers) {
  for (const auto& [offset, value] : registers)
    EXPECT_EQ(dev.reg(offset), value) << register_name(offset);
}

ExtractionConfig vga_config() {
  ExtractionConfig c;
  c.image_base = 0x1000'0000;
  c.image_stride = 640;
  c.image_width = 640;
  c.image_height = 480;
  c.scratch_base = 0x1100'0000;
  c.scratch_size = 1 << 20;
  c.result_base = 0x1200'0000;
  c.result_size = t::kMaxFeatures * t::kFeatureRecordBytes;
  c.fast_threshold = 25;
  c.fast_threshold_low = 9;
  c.max_features = 500;
  return c;
}

using eslam::test::error_of;

TEST(Accelerator, AcceptsTheDevice) {
  FakeDevice dev;
  Accelerator acc(dev);
  EXPECT_NO_THROW(acc.check_device());
}

TEST(Accelerator, RejectsAWrongId) {
  FakeDevice dev;
  dev.set(t::kRegId, 0xDEADBEEFu);
  Accelerator acc(dev);
  const std::string m = error_of([&] { acc.check_device(); });
  EXPECT_NE(m.find("0xDEADBEEF"), std::string::npos) << m;
  EXPECT_NE(m.find("ESLM"), std::string::npos) << m;
}

TEST(Accelerator, RejectsAnotherMajorOrAnOlderMinor) {
  FakeDevice dev;
  Accelerator acc(dev);
  const uint32_t minor = t::kRegVersionReset & t::kRegVersionMinorMask;
  dev.set(t::kRegVersion, t::kRegVersionReset + (1u << t::kRegVersionMajorLsb));
  const std::string m = error_of([&] { acc.check_device(); });
  EXPECT_NE(m.find("version 2." + std::to_string(minor)), std::string::npos) << m;
  ASSERT_GT(minor, 0u);  // 1.0 had no matcher: a driver that programs one refuses it
  dev.set(t::kRegVersion, t::kRegVersionReset - 1);
  EXPECT_NE(error_of([&] { acc.check_device(); }).find("version 1." + std::to_string(minor - 1)),
            std::string::npos);
  dev.set(t::kRegVersion, t::kRegVersionReset + 1);  // a newer minor is compatible
  EXPECT_NO_THROW(acc.check_device());
}

TEST(Accelerator, ReportsAnAbsentDevice) {
  FakeDevice dev;
  dev.absent = true;
  Accelerator acc(dev);
  const std::string m = error_of([&] { acc.check_device(); });
  EXPECT_NE(m.find("no eSLAM accelerator answers"), std::string::npos) << m;
  EXPECT_NE(m.find("offset 0"), std::string::npos) << m;  // the bus's message is kept
  EXPECT_NE(m.find("base address"), std::string::npos) << m;
}

TEST(Accelerator, ConfigureWritesEveryRegister) {
  FakeDevice dev;
  Accelerator acc(dev);
  const ExtractionConfig c = vga_config();
  acc.configure(c);
  expect_registers(dev, {{t::kRegImageBase, c.image_base}, {t::kRegImageStride, c.image_stride},
                         {t::kRegImageWidth, c.image_width}, {t::kRegImageHeight, c.image_height},
                         {t::kRegScratchBase, c.scratch_base}, {t::kRegScratchSize, c.scratch_size},
                         {t::kRegResultBase, c.result_base}, {t::kRegResultSize, c.result_size},
                         {t::kRegFastThreshold, (9u << 8) | 25u}, {t::kRegMaxFeatures, 500u}});
  EXPECT_EQ(dev.starts, 0);
}

TEST(Accelerator, DefaultThresholdsAreTheResetValues) {
  FakeDevice dev;
  Accelerator acc(dev);
  const uint32_t reset = dev.reg(t::kRegFastThreshold);
  acc.configure(ExtractionConfig{});
  EXPECT_EQ(dev.reg(t::kRegFastThreshold), reset);
  EXPECT_EQ(dev.reg(t::kRegMaxFeatures), t::kRegMaxFeaturesReset);
}

TEST(Accelerator, RefusesValuesTheRegistersWouldTruncate) {
  struct Case {
    const char* what;
    void (*set)(ExtractionConfig&);
  };
  const Case cases[] = {
      {"image_width", [](ExtractionConfig& c) { c.image_width = 4096 + 640; }},
      {"image_height", [](ExtractionConfig& c) { c.image_height = 1u << 12; }},
      {"image_stride", [](ExtractionConfig& c) { c.image_stride = 1u << 16; }},
      {"fast_threshold", [](ExtractionConfig& c) { c.fast_threshold = 256; }},
      {"fast_threshold_low", [](ExtractionConfig& c) { c.fast_threshold_low = 300; }},
      {"max_features", [](ExtractionConfig& c) { c.max_features = 5000; }},
  };
  for (const Case& k : cases) {
    FakeDevice dev;
    Accelerator acc(dev);
    ExtractionConfig c = vga_config();
    k.set(c);
    const std::string m = error_of([&] { acc.configure(c); });
    EXPECT_NE(m.find(std::string("ExtractionConfig.") + k.what), std::string::npos) << m;
    EXPECT_TRUE(dev.writes.empty()) << k.what << ": wrote before checking";
  }
}

TEST(Accelerator, RunStartsAfterTheConfigurationAndReturnsTheCounts) {
  FakeDevice dev;
  dev.next_run({5, 321, 123456, 0, true, false});
  dev.set(t::kRegIrqStatus, t::kRegIrqStatusMask);  // a stale event
  Accelerator acc(dev);
  acc.check_device();
  const auto r = acc.run(vga_config(), WaitBudget{});
  EXPECT_EQ(r.feature_count, 321u);
  EXPECT_EQ(r.cycles, 123456u);
  EXPECT_EQ(dev.starts, 1);
  ASSERT_GE(dev.writes.size(), 2u);
  EXPECT_EQ(dev.writes.back(), std::make_pair(t::kRegCtrl, t::kRegCtrlStartMask));
  EXPECT_EQ(dev.writes[dev.writes.size() - 2],
            std::make_pair(t::kRegIrqStatus, t::kRegIrqStatusMask));
  EXPECT_EQ(dev.reg(t::kRegIrqStatus), t::kRegIrqStatusDoneMask);  // only this run's event
}

TEST(Accelerator, StartWhileBusyThrowsWithoutTouchingTheDevice) {
  FakeDevice dev;
  dev.next_run(hanging());
  Accelerator acc(dev);
  acc.configure(vga_config());
  acc.start();
  const size_t writes = dev.writes.size();
  const std::string m = error_of([&] { acc.start(); });
  EXPECT_NE(m.find("busy"), std::string::npos) << m;
  EXPECT_EQ(dev.writes.size(), writes);
  EXPECT_EQ(dev.reg(t::kRegErrorFlags), 0u);
}

TEST(Accelerator, WaitDoneTimesOutNamingTheBudget) {
  FakeDevice dev;
  dev.next_run(hanging());
  Accelerator acc(dev);
  acc.start();
  const WaitBudget b = budget_of(77);
  const std::string m = error_of([&] { acc.wait_done(b); });
  EXPECT_NE(m.find("77 cycles"), std::string::npos) << m;
  EXPECT_NE(m.find("BUSY"), std::string::npos) << m;
}

TEST(Accelerator, WaitDoneEndsOnAnAbortWithoutDone) {
  FakeDevice dev;
  dev.next_run(aborting(t::kRegErrorFlagsBadSizeMask));
  Accelerator acc(dev);
  acc.start();
  const WaitBudget b = budget_of(100);
  EXPECT_NO_THROW(acc.wait_done(b));
  EXPECT_NE(error_of([&] { acc.result(); }).find("BAD_SIZE"), std::string::npos);
}

TEST(Accelerator, EveryErrorFlagHasItsOwnMessage) {
  std::vector<const t::RegisterField*> flags;
  for (const auto& f : t::kRegisterFields)
    if (std::string(f.reg) == "ERROR_FLAGS") flags.push_back(&f);
  ASSERT_EQ(flags.size(), 10u);
  std::vector<std::string> seen;
  for (const auto* f : flags) {
    FakeDevice dev;
    FakeRun run;
    run.errors = f->mask;
    dev.next_run(run);
    Accelerator acc(dev);
    const std::string m = error_of([&] { acc.run(vga_config(), WaitBudget{}); });
    EXPECT_NE(m.find(std::string("ERROR_FLAGS.") + f->name + ": "), std::string::npos) << m;
    for (const auto* g : flags) {
      if (g == f) continue;
      EXPECT_EQ(m.find(std::string("ERROR_FLAGS.") + g->name + ":"), std::string::npos) << m;
    }
    EXPECT_EQ(m.find("no advice"), std::string::npos) << m;
    for (const auto& s : seen) EXPECT_NE(s, m);
    seen.push_back(m);
  }
}

TEST(Accelerator, ErrorMessagesNameTheValues) {
  FakeDevice dev;
  FakeRun run;
  run.errors = t::kRegErrorFlagsBadSizeMask | t::kRegErrorFlagsBadThresholdMask |
               t::kRegErrorFlagsResultTruncatedMask | t::kRegErrorFlagsBadAlignMask;
  run.count = 10;
  dev.next_run(run);
  Accelerator acc(dev);
  ExtractionConfig c = vga_config();
  c.image_width = 2000;
  c.image_base = 0x1000'0004;
  c.fast_threshold = 5;
  c.fast_threshold_low = 30;
  c.result_size = 480;
  const std::string m = error_of([&] { acc.run(c, WaitBudget{}); });
  EXPECT_NE(m.find("image 2000x480"), std::string::npos) << m;
  EXPECT_NE(m.find("IMAGE_BASE 0x10000004"), std::string::npos) << m;
  EXPECT_NE(m.find("multiples of 8"), std::string::npos) << m;
  EXPECT_NE(m.find("threshold 30 is above the main one 5"), std::string::npos) << m;
  EXPECT_NE(m.find("held only 10 records"), std::string::npos) << m;
  EXPECT_NE(m.find(std::to_string(500 * t::kFeatureRecordBytes) + " bytes"), std::string::npos)
      << m;
}

TEST(Accelerator, ExplainsUnknownFlags) {
  FakeDevice dev;
  Accelerator acc(dev);
  EXPECT_EQ(acc.explain_errors(0), "");
  EXPECT_NE(acc.explain_errors(1u << 20).find("unknown ERROR_FLAGS bits 0x00100000"),
            std::string::npos);
}

TEST(Accelerator, ConfigureDetectsARegisterThatDoesNotHoldItsValue) {
  NarrowDevice dev(t::kRegImageStride, 0xFF);  // IMAGE_STRIDE 8 bits wide instead of 16
  Accelerator acc(dev);
  const std::string m = error_of([&] { acc.configure(vga_config()); });
  EXPECT_NE(m.find("IMAGE_STRIDE reads back 0x00000080 after writing 0x00000280"),
            std::string::npos)
      << m;
}

// ---------------------------------------------------------------- the matcher's driver API

MatchConfig memory_match() {
  MatchConfig c;
  c.source = QuerySource::kMemory;
  c.map_base = 0x2000'0000;
  c.map_stride = t::kDescriptorBytes;
  c.map_count = 700;
  c.query_base = 0x2100'0010;
  c.query_stride = t::kFeatureRecordBytes;
  c.query_count = 500;
  c.result_base = 0x2200'0000;
  c.result_size = 500 * t::kMatchRecordBytes;
  return c;
}

MatchConfig following_match() {
  MatchConfig c = memory_match();
  c.source = QuerySource::kExtractor;
  return c;
}

std::vector<const t::RegisterField*> match_error_flags() {
  std::vector<const t::RegisterField*> flags;
  for (const auto& f : t::kRegisterFields)
    if (std::string(f.reg) == "MATCH_ERROR_FLAGS") flags.push_back(&f);
  return flags;
}

// Programs memory_match() and starts it.
void start_memory_match(Accelerator& acc) {
  acc.configure_match(memory_match());
  acc.start_match();
}

size_t count_of(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(MatchDriver, ConfigureMatchWritesEveryRegister) {
  FakeDevice dev;
  Accelerator acc(dev);
  const MatchConfig c = memory_match();
  acc.configure_match(c);
  expect_registers(dev, {{t::kRegQuerySource, t::kRegQuerySourceMemoryMask},
                         {t::kRegMapBase, c.map_base}, {t::kRegMapStride, c.map_stride},
                         {t::kRegMapCount, c.map_count}, {t::kRegQueryBase, c.query_base},
                         {t::kRegQueryStride, c.query_stride}, {t::kRegQueryCount, c.query_count},
                         {t::kRegMatchResultBase, c.result_base},
                         {t::kRegMatchResultSize, c.result_size}});
  EXPECT_EQ(dev.starts, 0);
  EXPECT_EQ(dev.match_starts, 0);
  for (const auto& w : dev.writes)
    EXPECT_NE(w.first, t::kRegMatchCtrl) << "configure_match must not start";

  // Following the extractor: QUERY_SOURCE 0, and QUERY_COUNT (which the
  // extractor's feature count replaces) 0 whatever the config says.
  MatchConfig f = following_match();
  f.query_count = 5000;
  acc.configure_match(f);
  EXPECT_EQ(dev.reg(t::kRegQuerySource), 0u);
  EXPECT_EQ(dev.reg(t::kRegQueryCount), 0u);
  EXPECT_EQ(dev.reg(t::kRegMapCount), f.map_count);
  EXPECT_EQ(dev.match_starts, 0);
}

TEST(MatchDriver, ConfigureMatchRefusesEachValueOutOfRangeBeforeAnyWrite) {
  struct Case {
    const char* field;     // MatchConfig member
    const char* register_; // what the message must name besides it
    const char* value;
    void (*set)(MatchConfig&);
  };
  const Case cases[] = {
      {"map_stride", "MAP_STRIDE", "65536", [](MatchConfig& c) { c.map_stride = 1u << 16; }},
      {"map_count", "MAP_COUNT", "16777216", [](MatchConfig& c) { c.map_count = 1u << 24; }},
      {"query_stride", "QUERY_STRIDE", "65536", [](MatchConfig& c) { c.query_stride = 1u << 16; }},
      {"query_count", "query cache of 1024", "1025", [](MatchConfig& c) { c.query_count = 1025; }},
      {"query_count", "query cache of 1024", "4096", [](MatchConfig& c) { c.query_count = 4096; }},
      {"query_count", "query cache of 1024", "4294967295",
       [](MatchConfig& c) { c.query_count = 0xFFFF'FFFFu; }},
  };
  for (const QuerySource source : {QuerySource::kMemory, QuerySource::kExtractor}) {
    for (const Case& k : cases) {
      // QUERY_COUNT is not used (nor written) when following the extractor.
      if (source == QuerySource::kExtractor && std::string(k.field) == "query_count") continue;
      SCOPED_TRACE(std::string(k.field) + " = " + k.value);
      FakeDevice dev;
      Accelerator acc(dev);
      MatchConfig c = memory_match();
      c.source = source;
      k.set(c);
      const std::string m = error_of([&] { acc.configure_match(c); });
      EXPECT_NE(m.find(std::string("MatchConfig.") + k.field + " = " + k.value), std::string::npos)
          << m;
      EXPECT_NE(m.find(k.register_), std::string::npos) << m;
      EXPECT_TRUE(dev.writes.empty()) << "wrote before checking";
      EXPECT_EQ(dev.match_starts, 0);
    }
  }
}

TEST(MatchDriver, ConfigureMatchAcceptsTheLimits) {
  FakeDevice dev;
  Accelerator acc(dev);
  MatchConfig c = memory_match();
  c.map_stride = 0xFFFF;
  c.map_count = 0xFF'FFFF;
  c.query_stride = 0xFFFF;
  c.query_count = t::kMaxFeatures;
  EXPECT_NO_THROW(acc.configure_match(c));
  EXPECT_EQ(dev.reg(t::kRegMapCount), 0xFF'FFFFu);
  EXPECT_EQ(dev.reg(t::kRegQueryCount), static_cast<uint32_t>(t::kMaxFeatures));
  c.query_count = 0;
  c.map_count = 0;  // an empty map gives no-match records: the device's business
  EXPECT_NO_THROW(acc.configure_match(c));
  EXPECT_EQ(dev.reg(t::kRegQueryCount), 0u);
}

TEST(MatchDriver, ConfigureMatchDetectsARegisterThatDoesNotHoldItsValue) {
  NarrowDevice dev(t::kRegMapCount, 0xFFFF);  // MAP_COUNT 16 bits wide instead of 24
  Accelerator acc(dev);
  MatchConfig c = memory_match();
  c.map_count = 0x12345;
  const std::string m = error_of([&] { acc.configure_match(c); });
  EXPECT_NE(m.find("MAP_COUNT reads back 0x00002345 after writing 0x00012345"), std::string::npos)
      << m;
}

// What the message of each MATCH_ERROR_FLAGS bit must say (besides its
// name) for memory_match() and, for EXTRACTION_FAILED, an extraction of a
// 2000x480 image that failed with BAD_SIZE. A new flag needs an entry here.
std::map<std::string, std::vector<std::string>> expected_match_messages() {
  return {
      {"BAD_ALIGN",
       {"MAP_BASE 0x20000000, MAP_STRIDE 32, QUERY_BASE 0x21000010, QUERY_STRIDE 48, "
        "MATCH_RESULT_BASE 0x22000000 and MATCH_RESULT_SIZE 4000 must be multiples of 8",
        "the strides at least 32"}},
      {"BAD_QUERY_COUNT", {"QUERY_COUNT 1500 is above 1024", "match the queries in parts"}},
      {"AXI_READ_ERROR",
       {"a descriptor read answered SLVERR/DECERR",
        "the map (0x20000000, 700 x 32 bytes) and the queries (0x21000010)"}},
      {"AXI_WRITE_ERROR",
       {"a match record write answered SLVERR/DECERR", "the result buffer (0x22000000, 4000 bytes)"}},
      {"RESULT_TRUNCATED",
       {"MATCH_RESULT_SIZE 4000 bytes held only 123 records of 8 bytes", "give 8 bytes per query"}},
      {"EXTRACTION_FAILED",
       {"the extraction whose features were to be matched failed (ERROR_FLAGS.BAD_SIZE: image "
        "2000x480 is outside 64..1280 x 64..1024"}},
      {"START_WHILE_BUSY",
       {"MATCH_CTRL.START was written while the matcher (or the extractor feeding it) was busy",
        "wait for MATCH_STATUS.DONE"}},
      {"BAD_RANGE",
       {"MATCH_RESULT_BASE 0x22000000 + MATCH_RESULT_SIZE 4000 must end at or below 2^32",
        "place the buffers lower in memory"}},
      {"BAD_GRID", {"MATCH_GUIDE 0x00000000 gives CELL_SHIFT 0, CELLS_X 0, CELLS_Y 0",
                    "use larger cells"}},
      {"BAD_MAP", {"the guided map (MAP_COUNT 700, at most 1024) was refused",
                   "eslam::sort_guided_map"}},
      {"BAD_QUERY_LEVEL", {"a query record at QUERY_BASE 0x21000010 has a level above 3",
                           "feature records"}},
  };
}

// One matching run through the driver on a fake whose matcher raises
// `flags` (EXTRACTION_FAILED: the run follows an extraction that fails with
// BAD_SIZE, and the fake matcher raises it itself); the message of
// match_result(). QUERY_COUNT reads 1500 for BAD_QUERY_COUNT (a value the
// driver refuses to write: set behind the bus).
std::string match_failure(uint32_t flags) {
  FakeDevice dev;
  Accelerator acc(dev);
  ExtractionConfig e = vga_config();
  e.image_width = 2000;
  acc.configure(e);
  const bool follow = flags & t::kRegMatchErrorFlagsExtractionFailedMask;
  if (follow) {
    FakeRun run;
    run.errors = t::kRegErrorFlagsBadSizeMask;
    dev.next_run(run);
  }
  FakeMatch match;
  match.count = 123;
  match.errors = flags & ~t::kRegMatchErrorFlagsExtractionFailedMask;
  dev.next_match(match);
  acc.configure_match(follow ? following_match() : memory_match());
  if (flags & t::kRegMatchErrorFlagsBadQueryCountMask) dev.set(t::kRegQueryCount, 1500);
  acc.start_match();
  acc.wait_match_done(WaitBudget{});
  EXPECT_EQ(dev.reg(t::kRegMatchErrorFlags), flags);
  return error_of([&] { acc.match_result(); });
}

TEST(MatchDriver, EveryMatchErrorFlagHasItsOwnMessage) {
  const auto flags = match_error_flags();
  ASSERT_EQ(flags.size(), 11u);
  const auto expected = expected_match_messages();
  ASSERT_EQ(expected.size(), flags.size());
  std::vector<std::string> seen;
  for (const auto* f : flags) {
    SCOPED_TRACE(f->name);
    ASSERT_EQ(expected.count(f->name), 1u) << "no expected message for " << f->name;
    const std::string m = match_failure(f->mask);
    EXPECT_EQ(m.rfind(std::string("eSLAM matching failed: MATCH_ERROR_FLAGS.") + f->name + ": ", 0),
              0u)
        << m;
    for (const std::string& part : expected.at(f->name)) EXPECT_NE(m.find(part), std::string::npos) << m;
    for (const auto* g : flags) {
      if (g == f) continue;
      EXPECT_EQ(m.find(std::string("MATCH_ERROR_FLAGS.") + g->name + ":"), std::string::npos) << m;
      for (const std::string& part : expected.at(g->name))
        EXPECT_EQ(m.find(part), std::string::npos) << "the message of " << g->name << " in " << m;
    }
    EXPECT_EQ(m.find("no advice"), std::string::npos) << m;
    EXPECT_EQ(m.find("unknown"), std::string::npos) << m;
    for (const auto& s : seen) EXPECT_NE(s, m);
    seen.push_back(m);
  }
}

TEST(MatchDriver, AllMatchErrorFlagsTogetherGiveEveryMessageInBitOrder) {
  const auto flags = match_error_flags();
  const auto expected = expected_match_messages();
  const std::string m = match_failure(t::kRegMatchErrorFlagsMask);
  size_t last = 0;
  for (const auto* f : flags) {
    const std::string head = std::string("MATCH_ERROR_FLAGS.") + f->name + ": ";
    EXPECT_EQ(count_of(m, head), 1u) << head << " in " << m;
    const size_t at = m.find(head);
    EXPECT_GE(at, last) << f->name << " out of bit order in " << m;
    last = at;
    for (const std::string& part : expected.at(f->name)) EXPECT_NE(m.find(part), std::string::npos) << m;
  }
  EXPECT_EQ(count_of(m, "; MATCH_ERROR_FLAGS."), flags.size() - 1) << m;
}

TEST(MatchDriver, AnyCombinationIsTheSingleMessagesJoined) {
  // explain_match_errors on one device state: every subset of the flags is
  // the messages of its bits, in bit order, joined by "; ".
  FakeDevice dev;
  Accelerator acc(dev);
  ExtractionConfig e = vga_config();
  e.image_width = 2000;
  acc.configure(e);
  acc.configure_match(memory_match());
  dev.set(t::kRegErrorFlags, t::kRegErrorFlagsBadSizeMask);
  dev.set(t::kRegMatchCount, 123);
  EXPECT_EQ(acc.explain_match_errors(0), "");
  const auto flags = match_error_flags();
  std::map<uint32_t, std::string> single;
  for (const auto* f : flags) single[f->mask] = acc.explain_match_errors(f->mask);
  for (uint32_t set = 1; set <= t::kRegMatchErrorFlagsMask; ++set) {
    std::string want;
    for (const auto* f : flags)
      if (set & f->mask) want += (want.empty() ? "" : "; ") + single[f->mask];
    ASSERT_EQ(acc.explain_match_errors(set), want) << "flags " << set;
  }
  // Bits the driver does not know are reported as such, after the known ones.
  EXPECT_EQ(acc.explain_match_errors(0x1000u),
            "unknown MATCH_ERROR_FLAGS bits 0x00001000; the device is newer than this driver: "
            "rebuild it from the same tree");
  const std::string both = acc.explain_match_errors(0x800u | t::kRegMatchErrorFlagsBadAlignMask);
  EXPECT_EQ(both.rfind(single[t::kRegMatchErrorFlagsBadAlignMask] +
                           "; unknown MATCH_ERROR_FLAGS bits 0x00000800",
                       0),
            0u)
      << both;
}

TEST(MatchDriver, RunMatchProgramsThenStartsAndReturnsTheCounts) {
  FakeDevice dev;
  FakeMatch match;
  match.polls = 4;
  match.count = 500;
  match.cycles = 140294;
  dev.next_match(match);
  dev.set(t::kRegIrqStatus, t::kRegIrqStatusMask);  // stale events of both engines
  Accelerator acc(dev);
  const auto r = acc.run_match(memory_match(), WaitBudget{});
  EXPECT_EQ(r.match_count, 500u);
  EXPECT_EQ(r.cycles, 140294u);
  EXPECT_EQ(dev.match_starts, 1);
  EXPECT_EQ(dev.starts, 0) << "a match from memory started an extraction";
  ASSERT_GE(dev.writes.size(), 2u);
  EXPECT_EQ(dev.writes.back(), std::make_pair(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask));
  // Only the matcher's events are cleared: the extractor's belong to it.
  EXPECT_EQ(dev.writes[dev.writes.size() - 2],
            std::make_pair(t::kRegIrqStatus,
                           t::kRegIrqStatusMatchDoneMask | t::kRegIrqStatusMatchErrorMask));
  EXPECT_EQ(dev.reg(t::kRegIrqStatus),
            t::kRegIrqStatusDoneMask | t::kRegIrqStatusErrorMask | t::kRegIrqStatusMatchDoneMask);
  // Every configuration register was written before the start.
  for (uint32_t reg : {t::kRegQuerySource, t::kRegMapBase, t::kRegMapStride, t::kRegMapCount,
                       t::kRegQueryBase, t::kRegQueryStride, t::kRegQueryCount,
                       t::kRegMatchResultBase, t::kRegMatchResultSize}) {
    const auto w = std::find_if(dev.writes.begin(), dev.writes.end(),
                                [&](const auto& x) { return x.first == reg; });
    EXPECT_LT(w - dev.writes.begin(), static_cast<long>(dev.writes.size()) - 2) << reg;
  }
}

TEST(MatchDriver, RunMatchFollowingTheExtractorRunsBoth) {
  FakeDevice dev;
  dev.next_run({10, 321, 789171, 0, true, false});
  FakeMatch match;
  match.polls = 5;
  match.count = 321;
  match.cycles = 920000;
  dev.next_match(match);
  dev.set(t::kRegIrqStatus, t::kRegIrqStatusMask);
  Accelerator acc(dev);
  acc.configure(vga_config());
  acc.configure_match(following_match());
  acc.start_match();
  EXPECT_EQ(dev.starts, 1);  // one MATCH_CTRL write started the extraction too
  EXPECT_EQ(dev.match_starts, 1);
  EXPECT_EQ(dev.writes.back(), std::make_pair(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask));
  EXPECT_EQ(dev.writes[dev.writes.size() - 2],
            std::make_pair(t::kRegIrqStatus, t::kRegIrqStatusMask));  // both engines' events
  // 10 steps of extraction, then 5 of matching: a budget of 12 is too short,
  // wait_match_done covers the extraction.
  const WaitBudget shortb = budget_of(12);
  EXPECT_NE(error_of([&] { acc.wait_match_done(shortb); }).find("did not finish within 12 cycles"),
            std::string::npos);
  acc.wait_match_done(WaitBudget{});
  EXPECT_EQ(dev.read32(t::kRegStatus) & t::kRegStatusDoneMask, t::kRegStatusDoneMask);
  EXPECT_EQ(acc.result().feature_count, 321u);
  const auto r = acc.match_result();
  EXPECT_EQ(r.match_count, 321u);
  EXPECT_EQ(r.cycles, 920000u);
  EXPECT_EQ(dev.reg(t::kRegIrqStatus), t::kRegIrqStatusDoneMask | t::kRegIrqStatusMatchDoneMask);
}

TEST(MatchDriver, StartMatchWhileTheMatcherIsBusyThrowsWithoutTouchingTheDevice) {
  for (const MatchConfig& c : {memory_match(), following_match()}) {
    FakeDevice dev;
    dev.next_match(hanging());
    Accelerator acc(dev);
    acc.configure_match(c);
    acc.start_match();
    // Following: let the extraction end, so only the matcher is busy.
    if (c.source == QuerySource::kExtractor) acc.wait_done(WaitBudget{});
    const size_t writes = dev.writes.size();
    const std::string m = error_of([&] { acc.start_match(); });
    EXPECT_NE(m.find("the eSLAM matcher is busy (MATCH_STATUS 0x00000001)"), std::string::npos) << m;
    EXPECT_NE(m.find("wait_match_done"), std::string::npos) << m;
    EXPECT_EQ(dev.writes.size(), writes) << "wrote while refusing";
    EXPECT_EQ(dev.reg(t::kRegMatchErrorFlags), 0u) << "the device saw a START while busy";
    EXPECT_EQ(dev.match_starts, 1);
  }
}

TEST(MatchDriver, StartMatchFollowingAnExtractorThatIsBusyThrowsWithoutTouchingTheDevice) {
  FakeDevice dev;
  dev.next_run(hanging());
  Accelerator acc(dev);
  acc.configure(vga_config());
  acc.start();  // an extraction of its own, still running
  acc.configure_match(following_match());
  const size_t writes = dev.writes.size();
  const std::string m = error_of([&] { acc.start_match(); });
  EXPECT_NE(m.find("eSLAM's extractor is busy (STATUS 0x00000001)"), std::string::npos) << m;
  EXPECT_NE(m.find("wait_done()"), std::string::npos) << m;
  EXPECT_EQ(dev.writes.size(), writes) << "wrote while refusing";
  EXPECT_EQ(dev.reg(t::kRegMatchErrorFlags), 0u);
  EXPECT_EQ(dev.reg(t::kRegErrorFlags), 0u);
  EXPECT_EQ(dev.match_starts, 0);
  EXPECT_EQ(dev.starts, 1);
}

TEST(MatchDriver, StartMatchFollowsAnExtractionOnceItHasFinished) {
  FakeDevice dev;
  dev.next_run({3, 50, 1000, 0, true, false});
  Accelerator acc(dev);
  acc.configure(vga_config());
  acc.start();
  acc.configure_match(following_match());
  EXPECT_NE(error_of([&] { acc.start_match(); }), "");
  acc.wait_done(WaitBudget{});
  EXPECT_NO_THROW(acc.start_match());
  EXPECT_EQ(dev.starts, 2);
  EXPECT_EQ(dev.match_starts, 1);
  EXPECT_NO_THROW(acc.wait_match_done(WaitBudget{}));
  EXPECT_NO_THROW(acc.match_result());
}

TEST(MatchDriver, StartMatchFromMemoryRunsBesideABusyExtractor) {
  // The two engines share nothing but the register file (eslam_regfile.sv): a
  // matching-only run may start while an extraction runs, and does not
  // disturb it.
  FakeDevice dev;
  dev.next_run(hanging());
  FakeMatch match;
  match.count = 500;
  dev.next_match(match);
  Accelerator acc(dev);
  acc.configure(vga_config());
  acc.start();
  const auto r = acc.run_match(memory_match(), WaitBudget{});
  EXPECT_EQ(r.match_count, 500u);
  EXPECT_EQ(dev.match_starts, 1);
  EXPECT_EQ(dev.starts, 1);
  EXPECT_EQ(dev.read32(t::kRegStatus) & t::kRegStatusBusyMask, t::kRegStatusBusyMask);
  EXPECT_EQ(dev.reg(t::kRegErrorFlags), 0u);
}

TEST(MatchDriver, WaitMatchDoneTimesOutNamingTheBudget) {
  FakeDevice dev;
  dev.next_match(hanging());
  Accelerator acc(dev);
  start_memory_match(acc);
  const WaitBudget b = budget_of(77);
  const std::string m = error_of([&] { acc.wait_match_done(b); });
  EXPECT_NE(m.find("matcher did not finish within 77 cycles"), std::string::npos) << m;
  EXPECT_NE(m.find("MATCH_STATUS 0x00000001, BUSY)"), std::string::npos) << m;
  EXPECT_NE(m.find("large maps"), std::string::npos) << m;

  // Never started: not BUSY, no DONE.
  FakeDevice idle;
  Accelerator acc2(idle);
  const std::string n = error_of([&] { acc2.wait_match_done(b); });
  EXPECT_NE(n.find("MATCH_STATUS 0x00000000, not BUSY, START lost?"), std::string::npos) << n;
}

TEST(MatchDriver, WaitMatchDoneEndsOnAnAbortWithoutDone) {
  FakeDevice dev;
  dev.next_match(aborting(t::kRegMatchErrorFlagsBadAlignMask));
  Accelerator acc(dev);
  start_memory_match(acc);
  const WaitBudget b = budget_of(100);
  EXPECT_NO_THROW(acc.wait_match_done(b));
  EXPECT_EQ(dev.read32(t::kRegMatchStatus), t::kRegMatchStatusErrorMask);
  const std::string m = error_of([&] { acc.match_result(); });
  EXPECT_EQ(m.rfind("eSLAM matching failed: MATCH_ERROR_FLAGS.BAD_ALIGN: ", 0), 0u) << m;
}

TEST(MatchDriver, MatchResultThrowsOnAnyFlagEvenWithRecordsWritten) {
  FakeDevice dev;
  FakeMatch match;
  match.count = 123;
  match.errors = t::kRegMatchErrorFlagsResultTruncatedMask;
  dev.next_match(match);
  Accelerator acc(dev);
  start_memory_match(acc);
  acc.wait_match_done(WaitBudget{});
  EXPECT_EQ(dev.read32(t::kRegMatchStatus),
            t::kRegMatchStatusDoneMask | t::kRegMatchStatusErrorMask);
  EXPECT_NE(error_of([&] { acc.match_result(); }).find("held only 123 records"), std::string::npos);
  // A clean run afterwards reads its counts.
  match.errors = 0;
  match.cycles = 99;
  dev.next_match(match);
  acc.start_match();
  acc.wait_match_done(WaitBudget{});
  const auto r = acc.match_result();
  EXPECT_EQ(r.match_count, 123u);
  EXPECT_EQ(r.cycles, 99u);
}

// --- interrupts: the driver owns IRQ_ENABLE ----------------------------------------
// irq_o = |(IRQ_STATUS & IRQ_ENABLE) is a level, and an engine's event stays in
// IRQ_STATUS until its next start. On the board (UioBus) every wait re-enables
// the UIO interrupt and sleeps on it: an enabled source that is already set,
// or that the other engine sets, and that does not end the wait, makes each
// re-enable fire at once, a busy loop. IrqWatch wraps the fake device and
// records, at every step of every wait, what IRQ_ENABLE holds and whether the
// interrupt is up while the wait goes on.

class IrqWatch : public eslam::driver::Bus {
 public:
  explicit IrqWatch(FakeDevice& dev) : dev_(dev) {}
  uint32_t read32(uint32_t offset) override { return dev_.read32(offset); }
  void write32(uint32_t offset, uint32_t value) override { dev_.write32(offset, value); }
  bool wait_until(const std::function<bool()>& done, const WaitBudget& budget) override {
    enables.push_back(dev_.reg(t::kRegIrqEnable));
    return dev_.wait_until(
        [&] {
          const bool up = (dev_.reg(t::kRegIrqStatus) & dev_.reg(t::kRegIrqEnable)) != 0;
          const bool finished = done();
          if (up && !finished) ++storms;  // the interrupt is up, the wait goes on
          if (finished && !up) ++unannounced;
          return finished;
        },
        budget);
  }

  std::vector<uint32_t> enables;  // IRQ_ENABLE at the start of each wait
  int storms = 0;                 // steps with the interrupt up before the end
  int unannounced = 0;            // waits that ended with no interrupt up

 private:
  FakeDevice& dev_;
};

constexpr uint32_t kExtractionIrqs = t::kRegIrqEnableDoneMask | t::kRegIrqEnableErrorMask;
constexpr uint32_t kMatchIrqs = t::kRegIrqEnableMatchDoneMask | t::kRegIrqEnableMatchErrorMask;

// Each test: the fake device behind an IrqWatch, the driver on the watch.
class Interrupts : public ::testing::Test {
 protected:
  // No step of a wait had the interrupt up before its end (else `storm`
  // names the likely cause), and every wait ended with it up (else `silent`).
  void expect_clean_waits(const std::string& storm = "", const std::string& silent = "") {
    EXPECT_EQ(bus.storms, 0) << storm;
    EXPECT_EQ(bus.unannounced, 0) << silent;
  }
  // The IRQ_STATUS event(s) of `mask` are set.
  bool event_set(uint32_t mask) { return (dev.reg(t::kRegIrqStatus) & mask) == mask; }

  FakeDevice dev;
  IrqWatch bus{dev};
  Accelerator acc{bus};
};

TEST_F(Interrupts, AnExtractionWaitEnablesDoneAndError) {
  dev.next_run({5, 10, 1000, 0, true, false});
  acc.run(vga_config(), WaitBudget{});
  EXPECT_EQ(bus.enables, std::vector<uint32_t>{kExtractionIrqs});
  expect_clean_waits("", "the finished run raised no interrupt");
  // An aborted run (ERROR, no DONE) interrupts too.
  dev.next_run({5, 0, 0, t::kRegErrorFlagsAxiReadErrorMask, false, false});
  acc.configure(vga_config());
  acc.start();
  acc.wait_done(WaitBudget{});
  expect_clean_waits();
}

TEST_F(Interrupts, AMemoryMatchAfterAnExtractionEnablesOnlyTheMatcher) {
  // The case of the board front end: extract, then match from memory. The
  // extraction's DONE stays set through the match.
  dev.next_run({5, 10, 1000, 0, true, false});
  const FakeMatch match{6, 10};
  dev.next_match(match);
  acc.run(vga_config(), WaitBudget{});
  acc.run_match(memory_match(), WaitBudget{});
  ASSERT_EQ(bus.enables.size(), 2u);
  EXPECT_EQ(bus.enables[1], kMatchIrqs);
  EXPECT_TRUE(event_set(t::kRegIrqStatusDoneMask))
      << "the scenario needs the extraction's event still set";
  expect_clean_waits("the extraction's DONE held the interrupt up during the match");
}

TEST_F(Interrupts, AMatchFollowingTheExtractorEnablesOnlyTheMatcher) {
  // The extraction finishes (and sets DONE) in the middle of this wait.
  dev.next_run({4, 10, 1000, 0, true, false});
  const FakeMatch match{6, 10};
  dev.next_match(match);
  acc.configure(vga_config());
  acc.run_match(following_match(), WaitBudget{});
  EXPECT_EQ(bus.enables, std::vector<uint32_t>{kMatchIrqs});
  EXPECT_TRUE(event_set(t::kRegIrqStatusDoneMask));
  expect_clean_waits("the extraction's DONE interrupted the wait for the match");
  // A failed extraction ends the matching run with a MATCH_ERROR interrupt.
  dev.next_run({4, 0, 0, t::kRegErrorFlagsAxiReadErrorMask, false, false});
  dev.next_match(match);
  acc.start_match();
  acc.wait_match_done(WaitBudget{});
  expect_clean_waits();
}

TEST_F(Interrupts, AWaitRestoresItsSourcesAfterAnotherStart) {
  // An extraction, and beside it a matching-only run started and waited for:
  // the extraction's wait comes last and must not sleep on the matcher's
  // (finished, still set) event.
  dev.next_run({20, 10, 1000, 0, true, false});
  dev.next_match({3});
  acc.configure(vga_config());
  acc.start();
  acc.run_match(memory_match(), WaitBudget{});
  acc.wait_done(WaitBudget{});
  EXPECT_EQ(bus.enables, (std::vector<uint32_t>{kMatchIrqs, kExtractionIrqs}));
  EXPECT_TRUE(event_set(t::kRegIrqStatusMatchDoneMask));
  expect_clean_waits("the matcher's DONE held the interrupt up during the extraction");
}

}  // namespace
