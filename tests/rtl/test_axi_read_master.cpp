// eslam_axi_read_master against the AxiMem model (sim/axi_mem.h): the byte
// stream of image regions of many shapes (widths not a multiple of 8, strides
// above the width, rows across 4 KiB) equals memory, under read latencies
// 1 / 20 / 200 and random stalls on every channel and on the consumer; read
// errors in a frame end it early and cleanly; a bad setup errors without bus
// traffic; the throughput at latency 100. Also the model's own read-side
// protocol checks, driven from C++.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Veslam_axi_read_master.h"
#include "sim/axi_mem.h"
#include "sim/sim_ctrl.h"
#include "tests/rtl/axi_bench.h"
#include "tests/rtl/flat_axi.h"

namespace {

using namespace eslam::sim;  // AxiMem, AxiMemConfig, AxiResp
// The module with the m_axi_* names of its axi_req_o / axi_rsp_i (sim/axi_mem.h binds them).
using Top = eslam::test::FlatAxiMaster<Veslam_axi_read_master>;

// The transfer width and row padding the model runs at: its -GOutBytes /
// -GPadLast of the variant's "// verilator-params:" line, else 1 and 0.
#ifdef ESLAM_PARAM_OutBytes
constexpr int kOutBytes = ESLAM_PARAM_OutBytes;
#else
constexpr int kOutBytes = 1;
#endif
#ifdef ESLAM_PARAM_PadLast
constexpr bool kPadLast = ESLAM_PARAM_PadLast != 0;
#else
constexpr bool kPadLast = false;
#endif

// Bytes delivered for a row of `width`: with PadLast the row in whole transfers.
constexpr int row_bytes(int width) {
  return kPadLast ? (width + kOutBytes - 1) / kOutBytes * kOutBytes : width;
}

constexpr uint64_t kRegion = 0x10000000;
constexpr uint64_t kRegionSize = 1 << 20;

using namespace eslam::test;  // AxiSetting, expect_failure, expect_rule_broken, random_bytes

struct Region {
  uint64_t base;
  uint32_t stride;
  int width, height;
};

std::string describe(const Region& r) {
  std::ostringstream s;
  s << r.width << "x" << r.height << " at 0x" << std::hex << r.base << std::dec << " stride " << r.stride;
  return s.str();
}

// The master on one memory, with a consumer whose ready is a seeded coin.
class Bench : public eslam::test::AxiMasterBench<Top> {
 public:
  Bench(const AxiMemConfig& cfg, double p_ready, uint32_t seed)
      : AxiMasterBench(cfg, kRegion, kRegionSize, seed), rng_(seed * 7919u + 13u), ready_(p_ready) {
    mem_.connect(eslam::sim::axi_read_port(sim_.top()));
    mem_.attach(sim_);
    sim_.on_sample([this] {
      Top& t = sim_.top();
      if (t.out_valid_o && t.out_ready_i) {
        const uint64_t word = t.out_data_o;
        for (int k = 0; k < kOutBytes; ++k) got_.push_back(static_cast<uint8_t>(word >> (8 * k)));
      }
    });
    sim_.on_drive([this] { sim_.top().out_ready_i = ready_(rng_); });
    sim_.reset();
  }

  const std::vector<uint8_t>& got() const { return got_; }

  // Starts a job; returns the cycles to the end of the job (busy_o low).
  uint64_t run(const Region& r, uint64_t max_cycles) {
    got_.clear();
    Top& t = sim_.top();
    t.base_i = static_cast<uint32_t>(r.base);
    t.stride_i = r.stride;
    t.width_i = static_cast<uint16_t>(r.width);
    t.height_i = static_cast<uint16_t>(r.height);
    t.start_i = 1;
    sim_.tick();
    t.start_i = 0;
    const uint64_t t0 = sim_.cycle();
    run_to_idle(max_cycles);
    return sim_.cycle() - t0 + 1;
  }

  std::vector<uint8_t> expected(const Region& r) const {
    std::vector<uint8_t> want;
    for (int y = 0; y < r.height; ++y) {
      const std::vector<uint8_t> row =
          mem_.read(r.base + uint64_t(y) * r.stride, size_t(row_bytes(r.width)));
      want.insert(want.end(), row.begin(), row.end());
    }
    return want;
  }

 private:
  std::vector<uint8_t> got_;
  std::mt19937 rng_;
  std::bernoulli_distribution ready_;
};

uint64_t cycle_bound(const Region& r, unsigned latency) {
  const uint64_t beats = uint64_t((r.width + 7) / 8);
  const uint64_t bursts = uint64_t(r.height) * (beats / 16 + 2);
  return 40 * uint64_t(r.width) * uint64_t(r.height) + (latency + 100) * bursts + 2000;
}

// Index of the first mismatch, or -1.
long first_mismatch(const std::vector<uint8_t>& got, const std::vector<uint8_t>& want) {
  for (size_t i = 0; i < got.size() && i < want.size(); ++i)
    if (got[i] != want[i]) return long(i);
  return got.size() == want.size() ? -1 : long(std::min(got.size(), want.size()));
}

const std::vector<Region> kRegions = {
    {kRegion, 64, 64, 16},              // whole beats, stride = width
    {kRegion + 0x0ff8, 24, 13, 9},      // first row across 4 KiB, 13 = 8 + 5
    {kRegion + 0x2f00, 4104, 100, 12},  // stride above 4 KiB, rows across it
    {kRegion + 0x6040, 1336, 1280, 6},  // widest row, stride above width
    {kRegion + 0x9008, 200, 131, 17},   // 131 = 16 * 8 + 3
    {kRegion + 0xc080, 16, 7, 30},      // less than a beat per row
    {kRegion + 0xd000, 8, 1, 40},       // one byte per row
    {kRegion + 0xe000, 8, 3, 1024},     // tallest
    {kRegion + 0x10ff0, 4096, 24, 5},   // every row across 4 KiB
};

TEST(AxiReadMasterRtl, RegionsUnderLatenciesAndStalls) {
  eslam::test::sweep_jobs<Bench, Region>(
      eslam::test::stream_settings(), "latency", &AxiMemConfig::read_latency, kRegions, describe,
      [](Bench& bench, const Region& r, const AxiSetting& s) {
        bench.run(r, cycle_bound(r, s.latency));
        const std::vector<uint8_t> want = bench.expected(r);
        ASSERT_EQ(bench.got().size(), want.size());
        ASSERT_EQ(first_mismatch(bench.got(), want), -1);
        bench.expect_ended(false);
      },
      [](Bench& bench) {
        EXPECT_EQ(bench.mem().stats().unwritten_reads, 0u);
        EXPECT_EQ(bench.mem().stats().read_errors, 0u);
      });
}

TEST(AxiReadMasterRtl, ThroughputAtLatency100) {
  const Region frame{kRegion, 640, 640, 480};
  for (unsigned latency : {1u, 100u, 200u}) {
    AxiMemConfig cfg;
    cfg.read_latency = latency;
    Bench bench(cfg, 1.0, 5);
    const uint64_t cycles = bench.run(frame, cycle_bound(frame, latency));
    const std::vector<uint8_t> want = bench.expected(frame);
    ASSERT_EQ(bench.got().size(), want.size());
    ASSERT_EQ(first_mismatch(bench.got(), want), -1);
    const double per_byte = double(cycles) / double(want.size());
    std::printf("read 640x480, latency %u, no stalls: %llu cycles, %.4f cycles/byte\n", latency,
                static_cast<unsigned long long>(cycles), per_byte);
    if (latency == 100) {
      EXPECT_LE(per_byte, 1.2);
    }
  }
  // With stalls on every channel (30 %) the bus still keeps up with the stream.
  AxiMemConfig cfg;
  cfg.read_latency = 100;
  cfg.stalls = eslam::sim::AxiStalls::all(0.3);
  Bench bench(cfg, 1.0, 6);
  const uint64_t cycles = bench.run(frame, cycle_bound(frame, 100));
  ASSERT_EQ(bench.got().size(), size_t(640 * 480));
  std::printf("read 640x480, latency 100, 30%% stalls: %.4f cycles/byte\n", double(cycles) / (640.0 * 480.0));
}

// One error response in a frame: the bytes before the failed beat are
// delivered, nothing after it, and the job ends with error_o.
void run_error_case(const Region& r, uint64_t err_addr, AxiResp resp, size_t delivered,
                    const AxiSetting& s) {
  std::ostringstream what;
  what << describe(r) << ", error at 0x" << std::hex << err_addr << std::dec << ", "
       << s.describe("latency");
  SCOPED_TRACE(what.str());
  Bench bench(s.config(&AxiMemConfig::read_latency), s.stall == 0.0 ? 1.0 : 0.6, s.seed);
  bench.label(what.str());
  bench.mem().inject_error(err_addr, 8, resp);
  bench.run(r, cycle_bound(r, s.latency));
  const std::vector<uint8_t> want = bench.expected(r);
  bench.expect_ended(true);  // every burst drained
  EXPECT_FALSE(bench.top().out_valid_o);
  EXPECT_GE(bench.mem().stats().read_errors, 1u);
  ASSERT_EQ(bench.got().size(), delivered);
  EXPECT_EQ(first_mismatch(bench.got(), std::vector<uint8_t>(want.begin(), want.begin() + long(delivered))),
            -1);

  // The next job, without the error, runs normally.
  bench.mem().clear_errors();
  bench.run(r, cycle_bound(r, s.latency));
  EXPECT_FALSE(bench.top().error_o);
  EXPECT_TRUE(bench.top().done_o);
  ASSERT_EQ(bench.got().size(), want.size());
  EXPECT_EQ(first_mismatch(bench.got(), want), -1);
}

TEST(AxiReadMasterRtl, ErrorResponseEndsTheFrameCleanly) {
  const Region r{kRegion + 0x9000, 200, 131, 17};
  for (const AxiSetting& s : eslam::test::error_settings()) {
    // Row 9, beat 5: SLVERR in the middle of the frame.
    run_error_case(r, r.base + 9 * 200 + 40, AxiResp::kSlvErr, 9 * row_bytes(131) + 40, s);
    // DECERR on the very first beat and on the last one.
    run_error_case(r, r.base, AxiResp::kDecErr, 0, s);
    run_error_case(r, r.base + 16 * 200 + 128, AxiResp::kDecErr, 16 * row_bytes(131) + 128, s);
  }
}

TEST(AxiReadMasterRtl, DecodeErrorPastTheEndOfMemory) {
  // Rows 4..7 lie past the mapped memory, which answers DECERR there.
  const Region r{kRegion + kRegionSize - 4 * 64, 64, 64, 8};
  AxiMemConfig cfg;
  cfg.read_latency = 20;
  Bench bench(cfg, 1.0, 9);
  bench.mem().inject_error(kRegion + kRegionSize, 1 << 16, AxiResp::kDecErr);
  bench.run(r, cycle_bound(r, 20));
  bench.expect_ended(true);
  EXPECT_EQ(bench.got().size(), size_t(4 * 64));
}

// A region whose rows reach past 2^32 ends with error_o and range_o when its
// next burst would start at 2^32 (no AR wraps to address 0: the memory model
// fails the run on an address outside its regions), having delivered a prefix
// of the rows below; one whose last row ends exactly at 2^32 is read whole.
TEST(AxiReadMasterRtl, RegionPastTheAddressSpaceStopsAtTheTop) {
  constexpr uint64_t kTop = uint64_t{1} << 32;
  for (const int height : {2, 4}) {
    const Region r{kTop - 2 * 2048, 2048, 100, height};
    SCOPED_TRACE(describe(r));
    Bench bench(AxiMemConfig{}, 0.8, 4);
    bench.mem().add_region(kTop - 8192, 8192);
    bench.mem().write(kTop - 8192, random_bytes(8192, 5));
    bench.run(r, cycle_bound(r, 1));
    bench.expect_ended(height > 2);
    EXPECT_EQ(bench.top().range_o != 0, height > 2);
    const Region below{r.base, r.stride, r.width, 2};  // the rows below 2^32
    std::vector<uint8_t> want = bench.expected(below);
    if (height > 2) {
      ASSERT_LE(bench.got().size(), want.size());  // beats after the stop are dropped
      want.resize(bench.got().size());
    }
    ASSERT_EQ(bench.got().size(), want.size());
    EXPECT_EQ(first_mismatch(bench.got(), want), -1);
    EXPECT_EQ(bench.mem().stats().ar, 2u);  // a burst of 13 beats a row, none at 2^32
    EXPECT_EQ(bench.mem().stats().read_errors, 0u);  // nothing was asked of address 0 on
  }
}

TEST(AxiReadMasterRtl, BadSetupErrorsWithoutTraffic) {
  std::vector<Region> bad = {
      {kRegion + 4, 64, 16, 4},  // base not a multiple of 8
      {kRegion, 68, 16, 4},      // stride not a multiple of 8
      {kRegion, 64, 0, 4},       // no columns
      {kRegion, 64, 16, 0},      // no rows
  };
  // A row of 2^11 - 1 bytes cannot be rounded up to whole transfers in 11 bits.
  if (kPadLast && kOutBytes > 1) bad.push_back({kRegion, 2048, 2047, 1});
  for (const Region& r : bad) {
    SCOPED_TRACE(describe(r));
    Bench bench(AxiMemConfig{}, 1.0, 1);
    const uint64_t cycles = bench.run(r, 10);
    EXPECT_LE(cycles, 2u);
    EXPECT_TRUE(bench.top().error_o);
    EXPECT_TRUE(bench.top().done_o);
    for (int i = 0; i < 200; ++i) bench.sim().tick();
    EXPECT_FALSE(bench.top().m_axi_arvalid);
    EXPECT_EQ(bench.mem().stats().ar, 0u);
    EXPECT_TRUE(bench.got().empty());
  }
}

// --- The model's read-side checks, driven from C++ -------------------------

struct FakeReadMaster {
  uint8_t m_axi_arid = 0;
  uint32_t m_axi_araddr = 0;
  uint8_t m_axi_arlen = 0, m_axi_arsize = 3, m_axi_arburst = 1, m_axi_arvalid = 0, m_axi_arready = 0;
  uint8_t m_axi_rid = 0;
  uint64_t m_axi_rdata = 0;
  uint8_t m_axi_rresp = 0, m_axi_rlast = 0, m_axi_rvalid = 0, m_axi_rready = 1;
};

struct FakeBench {
  explicit FakeBench(const AxiMemConfig& cfg) : mem(cfg) {
    mem.add_region(kRegion, 1 << 16);
    mem.connect(eslam::sim::axi_read_port(m));
    step();  // cycle 0: nothing valid, the model sets its outputs
  }
  void step() {
    mem.sample();
    mem.drive();
  }
  FakeReadMaster m;
  AxiMem mem;
};

// An AR request at kRegion held up by a memory whose ARREADY never comes.
AxiMemConfig no_arready() {
  AxiMemConfig cfg;
  cfg.stalls.ar = 1.0;
  return cfg;
}

void request_ar(FakeReadMaster& m) {
  m.m_axi_araddr = kRegion;
  m.m_axi_arvalid = 1;
}

TEST(AxiMemReadChecks, ValidDroppedBeforeReady) {
  expect_rule_broken<FakeBench, FakeReadMaster>(
      no_arready(), request_ar, 2, [](FakeReadMaster& m) { m.m_axi_arvalid = 0; },
      {"cycle 3", "AR", "VALID dropped before READY"});
}

TEST(AxiMemReadChecks, PayloadChangedBeforeReady) {
  expect_rule_broken<FakeBench, FakeReadMaster>(
      no_arready(), request_ar, 1, [](FakeReadMaster& m) { m.m_axi_araddr = kRegion + 8; },
      {"AR", "payload changed"});
}

TEST(AxiMemReadChecks, BurstRules) {
  struct Bad {
    uint32_t addr;
    uint8_t len, size, burst;
    std::string why;
  };
  for (const Bad& bad : std::vector<Bad>{{uint32_t(kRegion + 0xfc0), 15, 3, 1, "crosses a 4 KiB boundary"},
                                         {uint32_t(kRegion), 16, 3, 1, "longer than 16 beats"},
                                         {uint32_t(kRegion), 0, 2, 1, "AxSIZE 2"},
                                         {uint32_t(kRegion), 0, 3, 2, "AxBURST 2"},
                                         {uint32_t(kRegion + 4), 0, 3, 1, "not 8-byte aligned"},
                                         {uint32_t(kRegion + 0x10000), 0, 3, 1, "address 0x10010000"}}) {
    SCOPED_TRACE(bad.why);
    FakeBench b(AxiMemConfig{});
    b.m.m_axi_araddr = bad.addr;
    b.m.m_axi_arlen = bad.len;
    b.m.m_axi_arsize = bad.size;
    b.m.m_axi_arburst = bad.burst;
    b.m.m_axi_arvalid = 1;
    expect_failure([&] { b.step(); }, {"AR", bad.why});
  }
}

TEST(AxiMemReadChecks, LatencyUnwrittenBytesAndErrors) {
  AxiMemConfig cfg;
  cfg.read_latency = 7;
  FakeBench b(cfg);
  b.mem.fill(kRegion, 8, 0x5a);  // the second beat stays unwritten
  b.m.m_axi_araddr = kRegion;
  b.m.m_axi_arlen = 1;
  b.m.m_axi_arvalid = 1;
  const uint64_t accepted = b.mem.cycle();
  b.step();
  b.m.m_axi_arvalid = 0;
  uint64_t first = 0;
  std::vector<uint64_t> beats;
  for (int c = 1; c < 20 && beats.size() < 2; ++c) {
    if (b.m.m_axi_rvalid) {
      if (first == 0) first = b.mem.cycle();
      beats.push_back(b.m.m_axi_rdata);
      EXPECT_EQ(b.m.m_axi_rlast, beats.size() == 2 ? 1 : 0);
    }
    b.step();
  }
  EXPECT_EQ(first - accepted, 7u);
  ASSERT_EQ(beats.size(), 2u);
  EXPECT_EQ(beats[0], 0x5a5a5a5a5a5a5a5aull);
  EXPECT_EQ(b.mem.stats().unwritten_reads, 8u);

  b.mem.inject_error(kRegion + 0x100, 8, AxiResp::kSlvErr);
  b.m.m_axi_araddr = kRegion + 0x100;
  b.m.m_axi_arlen = 0;
  b.m.m_axi_arvalid = 1;
  b.step();
  b.m.m_axi_arvalid = 0;
  for (int c = 0; c < 20 && !b.m.m_axi_rvalid; ++c) b.step();
  EXPECT_EQ(b.m.m_axi_rresp, 2);
  EXPECT_EQ(b.m.m_axi_rdata, 0u);
}

}  // namespace
