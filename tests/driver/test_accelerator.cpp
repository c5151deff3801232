// The register-level driver against a fake device: an in-memory Bus that keeps
// the generated register map's semantics (reset values, masks, RO / RW / W1C /
// WO, SLVERR for unmapped or misaligned offsets) and a scripted core behind
// START. The same driver runs on the verilated register file in
// tests/rtl/test_regfile.cpp.
#include <gtest/gtest.h>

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
using eslam::driver::Accelerator;
using eslam::driver::ExtractionConfig;
using eslam::driver::WaitBudget;

// What the fake core does after START.
struct FakeRun {
  uint32_t polls = 3;  // wait_until steps until it finishes
  uint32_t feature_count = 0;
  uint32_t cycles = 0;
  uint32_t errors = 0;     // ERROR_FLAGS bits raised at the end
  bool pulse_done = true;  // false: aborts with BUSY low and no DONE
  bool hang = false;       // never finishes
};

class FakeDevice : public eslam::driver::Bus {
 public:
  FakeDevice() {
    for (const auto& r : t::kRegisters) regs_[r.offset] = r.reset & r.mask;
  }

  uint32_t read32(uint32_t offset) override {
    const t::RegisterInfo& r = find(offset, "read");
    if (r.access == t::RegAccess::kWritePulse) return 0;
    if (offset == t::kRegStatus)
      return (busy_ ? t::kRegStatusBusyMask : 0u) | (done_ ? t::kRegStatusDoneMask : 0u) |
             (regs_[t::kRegErrorFlags] ? t::kRegStatusErrorMask : 0u);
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
        if (value & t::kRegCtrlStartMask) start();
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
  void next_run(const FakeRun& run) { run_ = run; }
  bool absent = false;  // every access fails like an unmapped bus
  int starts = 0;
  std::vector<std::pair<uint32_t, uint32_t>> writes;

 private:
  const t::RegisterInfo& find(uint32_t offset, const char* what) {
    if (!absent && offset % 4 == 0)
      for (const auto& r : t::kRegisters)
        if (r.offset == offset) return r;
    throw std::runtime_error(std::string("FakeDevice: ") + what + " of offset " +
                             std::to_string(offset) + " answered SLVERR");
  }

  void start() {
    if (busy_) {
      regs_[t::kRegErrorFlags] |= t::kRegErrorFlagsStartWhileBusyMask;
      regs_[t::kRegIrqStatus] |= t::kRegIrqStatusErrorMask;
      return;
    }
    ++starts;
    busy_ = true;
    done_ = false;
    regs_[t::kRegErrorFlags] = 0;
    elapsed_ = 0;
  }

  void step() {
    if (!busy_ || run_.hang || ++elapsed_ < run_.polls) return;
    busy_ = false;
    regs_[t::kRegFeatureCount] = run_.feature_count;
    regs_[t::kRegCycles] = run_.cycles;
    regs_[t::kRegErrorFlags] |= run_.errors;
    if (run_.errors) regs_[t::kRegIrqStatus] |= t::kRegIrqStatusErrorMask;
    if (run_.pulse_done) {
      done_ = true;
      regs_[t::kRegIrqStatus] |= t::kRegIrqStatusDoneMask;
    }
  }

  std::map<uint32_t, uint32_t> regs_;
  FakeRun run_;
  bool busy_ = false, done_ = false;
  uint32_t elapsed_ = 0;
};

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
  EXPECT_EQ(dev.reg(t::kRegImageBase), c.image_base);
  EXPECT_EQ(dev.reg(t::kRegImageStride), c.image_stride);
  EXPECT_EQ(dev.reg(t::kRegImageWidth), c.image_width);
  EXPECT_EQ(dev.reg(t::kRegImageHeight), c.image_height);
  EXPECT_EQ(dev.reg(t::kRegScratchBase), c.scratch_base);
  EXPECT_EQ(dev.reg(t::kRegScratchSize), c.scratch_size);
  EXPECT_EQ(dev.reg(t::kRegResultBase), c.result_base);
  EXPECT_EQ(dev.reg(t::kRegResultSize), c.result_size);
  EXPECT_EQ(dev.reg(t::kRegFastThreshold), (9u << 8) | 25u);
  EXPECT_EQ(dev.reg(t::kRegMaxFeatures), 500u);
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
  FakeRun hang;
  hang.hang = true;
  dev.next_run(hang);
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
  FakeRun hang;
  hang.hang = true;
  dev.next_run(hang);
  Accelerator acc(dev);
  acc.start();
  WaitBudget b;
  b.cycles = 77;
  const std::string m = error_of([&] { acc.wait_done(b); });
  EXPECT_NE(m.find("77 cycles"), std::string::npos) << m;
  EXPECT_NE(m.find("BUSY"), std::string::npos) << m;
}

TEST(Accelerator, WaitDoneEndsOnAnAbortWithoutDone) {
  FakeDevice dev;
  FakeRun abort;
  abort.errors = t::kRegErrorFlagsBadSizeMask;
  abort.pulse_done = false;
  dev.next_run(abort);
  Accelerator acc(dev);
  acc.start();
  WaitBudget b;
  b.cycles = 100;
  EXPECT_NO_THROW(acc.wait_done(b));
  EXPECT_NE(error_of([&] { acc.result(); }).find("BAD_SIZE"), std::string::npos);
}

TEST(Accelerator, EveryErrorFlagHasItsOwnMessage) {
  std::vector<const t::RegisterField*> flags;
  for (const auto& f : t::kRegisterFields)
    if (std::string(f.reg) == "ERROR_FLAGS") flags.push_back(&f);
  ASSERT_EQ(flags.size(), 9u);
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
  run.feature_count = 10;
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
  // A device whose IMAGE_STRIDE is narrower than the driver's map.
  class NarrowDevice : public FakeDevice {
   public:
    void write32(uint32_t offset, uint32_t value) override {
      FakeDevice::write32(offset, offset == t::kRegImageStride ? value & 0xFF : value);
    }
  } dev;
  Accelerator acc(dev);
  const std::string m = error_of([&] { acc.configure(vga_config()); });
  EXPECT_NE(m.find("IMAGE_STRIDE reads back 0x00000080 after writing 0x00000280"),
            std::string::npos)
      << m;
}

}  // namespace
