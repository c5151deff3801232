// eslam_axi_record_writer against the AxiMem model (sim/axi_mem.h): a stream
// of (slot, record) pairs, slots repeated as the heap repeats them, leaves in
// memory the last record of every slot at base + 48 slot, byte for byte as
// pack_feature (docs/spec.md, 10), and nothing else changed (the whole region
// is compared); records crossing a 4 KiB boundary (two bursts), records past
// the buffer dropped with overflow_o, slots_o; under B latencies 1 / 20 / 200
// and random stalls on every channel and on the producer. A B error and an
// abort end the job with every burst answered; the throughput.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Veslam_axi_record_writer.h"
#include "feature/feature.h"
#include "io/records.h"
#include "sim/axi_mem.h"
#include "sim/sim_ctrl.h"
#include "support/images.h"
#include "tests/rtl/axi_bench.h"
#include "tests/rtl/flat_axi.h"

namespace {

using namespace eslam::sim;   // AxiMem, AxiMemConfig, AxiResp
using namespace eslam::test;  // AxiSetting, random_bytes
using Top = eslam::test::FlatAxiMaster<Veslam_axi_record_writer>;
using eslam::FeatureRecord;

constexpr uint64_t kRegion = 0x20000000;
constexpr uint64_t kRegionSize = 1 << 17;
constexpr int kRecBytes = 48;

struct Rec {
  uint32_t slot;
  FeatureRecord bytes;
};

// `n` records to slots below `slots` (each slot first in order, as the heap
// fills, then repeats at random, as it replaces), fields within their bits.
std::vector<Rec> random_records(size_t n, uint32_t slots, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Rec> out;
  for (size_t i = 0; i < n; ++i) {
    eslam::Feature f;
    f.level = static_cast<int>(rng() % 4);
    f.x = static_cast<int>(rng() % 2048);
    f.y = static_cast<int>(rng() % 2048);
    f.score = static_cast<int32_t>(rng());
    f.strong = rng() % 2;
    f.orientation = static_cast<int>(rng() % 32);
    for (auto& b : f.descriptor) b = static_cast<uint8_t>(rng());
    const uint32_t slot = i < slots ? static_cast<uint32_t>(i) : rng() % slots;
    out.push_back({slot, eslam::pack_feature(f)});
  }
  return out;
}

void put_record(VlWide<12>& port, const FeatureRecord& r) {
  for (int w = 0; w < 12; ++w)
    port[w] = uint32_t{r[4 * w]} | uint32_t{r[4 * w + 1]} << 8 | uint32_t{r[4 * w + 2]} << 16 |
              uint32_t{r[4 * w + 3]} << 24;
}

struct Job {
  uint64_t base;
  uint32_t size;   // bytes
  uint32_t slots;  // slots in use
  size_t records;  // records sent
};

std::string describe(const Job& j) {
  std::ostringstream s;
  s << j.records << " records to " << j.slots << " slots, " << j.size << " bytes at 0x" << std::hex
    << j.base;
  return s.str();
}

class Bench : public AxiMasterBench<Top> {
 public:
  Bench(const AxiMemConfig& cfg, double p_valid, uint32_t seed)
      : AxiMasterBench(cfg, kRegion, kRegionSize, seed),
        rng_(seed * 7919u + 29u),
        valid_(p_valid),
        seed_(seed) {
    mem_.connect(eslam::sim::axi_write_port(sim_.top()));
    mem_.attach(sim_);
    sim_.on_sample([this] {
      Top& t = sim_.top();
      if (t.in_valid_i && t.in_ready_o) {
        ++next_;
        have_ = false;
      }
    });
    sim_.on_drive([this] {
      Top& t = sim_.top();
      if (!have_ && next_ < recs_.size() && valid_(rng_)) have_ = true;
      t.in_valid_i = have_;
      if (have_) {
        put_record(t.in_rec_i, recs_[next_].bytes);
        t.in_slot_i = recs_[next_].slot;
      }
      t.abort_i = abort_at_ != 0 && sim_.cycle() >= abort_at_;
    });
    sim_.reset();
  }

  // Starts a job (start_i one cycle), feeds every record, runs until idle
  // after the last was taken; returns the cycles since start_i.
  uint64_t run(const Job& j, uint64_t max_cycles, uint64_t abort_after = 0) {
    recs_ = random_records(j.records, j.slots, seed_ * 31 + uint32_t(j.records) + uint32_t(j.base));
    next_ = 0;
    have_ = false;
    before_ = mem_.read(kRegion, kRegionSize);
    Top& t = sim_.top();
    t.base_i = static_cast<uint32_t>(j.base);
    t.size_i = j.size;
    t.start_i = 1;
    sim_.tick();
    t.start_i = 0;
    const uint64_t start = sim_.cycle();
    abort_at_ = abort_after != 0 ? start + abort_after : 0;
    try {
      sim_.run_until([&] { return next_ == recs_.size() && !t.busy_o; }, max_cycles);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(label_ + ": " + e.what());
    }
    abort_at_ = 0;
    return sim_.cycle() - start + 1;
  }

  // The memory a correct job leaves: each slot that fits holds its last
  // record; every other byte as before.
  std::vector<uint8_t> expected(const Job& j) const {
    std::vector<uint8_t> want = before_;
    for (const Rec& r : recs_) {
      if (uint64_t{r.slot} * kRecBytes + kRecBytes > j.size) continue;
      std::copy(r.bytes.begin(), r.bytes.end(),
                want.begin() + long(j.base - kRegion + uint64_t{r.slot} * kRecBytes));
    }
    return want;
  }
  const std::vector<uint8_t>& before() const { return before_; }
  size_t taken() const { return next_; }
  const std::vector<Rec>& records() const { return recs_; }

 private:
  std::vector<Rec> recs_;
  std::vector<uint8_t> before_;
  size_t next_ = 0;
  bool have_ = false;
  uint64_t abort_at_ = 0;
  std::mt19937 rng_;
  std::bernoulli_distribution valid_;
  uint32_t seed_;
};

uint64_t cycle_bound(const Job& j, unsigned latency) {
  return 40 * uint64_t(j.records) + (latency + 100) * (j.records / 2 + 2) + 2000;
}

uint64_t first_difference(const std::vector<uint8_t>& got, const std::vector<uint8_t>& want) {
  for (size_t i = 0; i < got.size(); ++i)
    if (got[i] != want[i]) return kRegion + i;
  return 0;
}

// Slots fitting in the buffer: floor(size / 48).
uint32_t room(const Job& j) { return j.size / kRecBytes; }

const std::vector<Job> kJobs = {
    {kRegion + 0x0100, 1024 * 48, 1024, 3000},  // a frame: fill, then replacements
    {kRegion + 0x0fe0, 20 * 48, 20, 60},        // slot 0 crosses 4 KiB (4 + 2 beats)
    {kRegion + 0x0ff8, 100 * 48, 100, 100},     // slot 0 crosses after 1 beat
    {kRegion + 0x3000, 10 * 48, 40, 200},       // 30 slots past the buffer
    {kRegion + 0x6000, 0, 5, 20},               // no buffer: every record dropped
    {kRegion + 0x8000, 7 * 48 + 40, 8, 30},     // slot 7 does not fit by 8 bytes
    {kRegion + 0x9008, 1, 1, 1},                // one record, to slot 0 of 1 byte: dropped
    {kRegion + 0xa000, 48, 1, 9},               // one slot, written 9 times
};

TEST(AxiRecordWriterRtl, RecordsToTheirSlotsUnderLatenciesAndStalls) {
  eslam::test::sweep_jobs<Bench, Job>(
      eslam::test::stream_settings(), "B latency", &AxiMemConfig::write_latency, kJobs, describe,
      [](Bench& bench, const Job& j, const AxiSetting& s) {
        bench.run(j, cycle_bound(j, s.latency));
        const Top& t = bench.top();
        EXPECT_EQ(bench.taken(), j.records);
        EXPECT_FALSE(t.error_o);
        EXPECT_TRUE(bench.mem().idle()) << "bursts accepted and not answered";
        EXPECT_EQ(bool(t.overflow_o), j.slots > room(j));
        EXPECT_EQ(t.slots_o, std::min(j.slots, room(j)));
        const uint64_t diff =
            first_difference(bench.mem().read(kRegion, kRegionSize), bench.expected(j));
        ASSERT_EQ(diff, 0u) << "first wrong byte at 0x" << std::hex << diff;
      },
      [](Bench& bench) { EXPECT_EQ(bench.mem().stats().write_errors, 0u); });
}

TEST(AxiRecordWriterRtl, Throughput) {
  const Job j{kRegion, 1024 * 48, 1024, 4000};
  for (unsigned latency : {1u, 20u, 100u}) {
    AxiMemConfig cfg;
    cfg.write_latency = latency;
    cfg.max_writes = 16;  // the writer's own limit, not the model's default 8
    Bench bench(cfg, 1.0, 4);
    const uint64_t cycles = bench.run(j, cycle_bound(j, latency));
    ASSERT_EQ(first_difference(bench.mem().read(kRegion, kRegionSize), bench.expected(j)), 0u);
    const double per_record = double(cycles) / double(j.records);
    std::printf("4000 records, B latency %u, no stalls: %llu cycles, %.3f cycles/record\n", latency,
                static_cast<unsigned long long>(cycles), per_record);
    // The W channel's 6 beats a record; 16 bursts in flight cover latency 100.
    EXPECT_LE(per_record, latency <= 20 ? 6.1 : 7.5);
  }
}

// A B error: error_o, the later records are taken and dropped, every burst
// answered; each byte of the buffer is old or the new record's. The next job
// runs normally.
TEST(AxiRecordWriterRtl, BErrorEndsTheJobCleanly) {
  for (const AxiSetting& s : eslam::test::error_settings()) {
    const Job j{kRegion + 0x1000, 1024 * 48, 1024, 2000};
    const std::string what = describe(j) + ", " + s.describe("B latency");
    SCOPED_TRACE(what);
    Bench bench(s.config(&AxiMemConfig::write_latency), s.stall == 0.0 ? 1.0 : 0.6, s.seed);
    bench.label(what);
    const uint64_t err_addr = j.base + 40 * kRecBytes;  // slot 40
    bench.mem().inject_error(err_addr, 8, AxiResp::kSlvErr);
    bench.run(j, cycle_bound(j, s.latency));
    const Top& t = bench.top();
    EXPECT_TRUE(t.error_o);
    EXPECT_EQ(bench.taken(), j.records);
    EXPECT_TRUE(bench.mem().idle()) << "bursts accepted and not answered";
    // Outside the buffer nothing changed; each byte of a slot is old or that
    // of a record sent to the slot.
    const std::vector<uint8_t> got = bench.mem().read(kRegion, kRegionSize);
    const std::vector<uint8_t>& old = bench.before();
    std::map<uint32_t, std::vector<const FeatureRecord*>> sent;
    for (const Rec& r : bench.records()) sent[r.slot].push_back(&r.bytes);
    for (size_t i = 0; i < got.size(); ++i) {
      if (got[i] == old[i]) continue;
      const uint64_t at = kRegion + i;
      bool ok = false;
      if (at >= j.base && at < j.base + j.size) {
        const uint32_t slot = uint32_t((at - j.base) / kRecBytes);
        for (const FeatureRecord* r : sent[slot])
          ok = ok || (*r)[(at - j.base) % kRecBytes] == got[i];
      }
      if (!ok) {
        ADD_FAILURE() << "byte 0x" << std::hex << at << " is neither old nor a record's";
        break;
      }
    }
    EXPECT_LT(bench.mem().stats().aw, 1000u) << "writing went on after the error";
    bench.mem().clear_errors();
    const Job k{kRegion + 0x100, 64 * 48, 64, 64};
    bench.run(k, cycle_bound(k, s.latency));
    EXPECT_FALSE(t.error_o);
    EXPECT_EQ(first_difference(bench.mem().read(kRegion, kRegionSize), bench.expected(k)), 0u);
  }
}

// abort_i: the records still waiting are dropped, the bursts out are
// answered, and the job ends; the next runs normally.
TEST(AxiRecordWriterRtl, AbortDropsTheWaitingRecords) {
  for (unsigned latency : {1u, 50u}) {
    AxiMemConfig cfg;
    cfg.write_latency = latency;
    Bench bench(cfg, 1.0, 7);
    const Job j{kRegion, 1024 * 48, 1024, 2000};
    bench.run(j, cycle_bound(j, latency), 500);
    const Top& t = bench.top();
    EXPECT_EQ(bench.taken(), j.records);
    EXPECT_TRUE(bench.mem().idle());
    EXPECT_LT(bench.mem().stats().w_beats, 6u * 200) << "abort_i did not stop the writes";
    EXPECT_EQ(bench.mem().stats().w_beats % 6, 0u) << "a record cut short";
    const Job k{kRegion + 0x100, 64 * 48, 64, 64};
    bench.run(k, cycle_bound(k, latency));
    EXPECT_FALSE(t.error_o);
    EXPECT_EQ(first_difference(bench.mem().read(kRegion, kRegionSize), bench.expected(k)), 0u);
  }
}

}  // namespace
