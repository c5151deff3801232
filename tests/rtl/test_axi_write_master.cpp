// eslam_axi_write_master against the AxiMem model (sim/axi_mem.h): every word
// of the stream lands at base + 8 k, nothing outside [base, base + size)
// changes (the whole surrounding memory is compared), the words past the
// buffer are dropped with overflow_o, under B latencies 1 / 20 / 200 and random
// stalls on every channel and on the producer; B errors end the job cleanly; a
// bad setup errors without bus traffic; the throughput. Also the model's own
// write-side checks, driven from C++, and W before AW.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "Veslam_axi_write_master.h"
#include "sim/axi_mem.h"
#include "sim/sim_ctrl.h"
#include "support/images.h"
#include "tests/rtl/axi_bench.h"
#include "tests/rtl/flat_axi.h"

namespace {

using namespace eslam::sim;  // AxiMem, AxiMemConfig, AxiResp
// The module with the m_axi_* names of its axi_req_o / axi_rsp_i (sim/axi_mem.h binds them).
using Top = eslam::test::FlatAxiMaster<Veslam_axi_write_master>;

constexpr uint64_t kRegion = 0x20000000;
constexpr uint64_t kRegionSize = 1 << 18;

using namespace eslam::test;  // AxiSetting, expect_failure, expect_rule_broken, random_bytes

std::vector<uint64_t> random_words(size_t n, uint64_t seed) {
  const std::vector<uint8_t> b = random_bytes(8 * n, seed ^ 0xabcdef);
  std::vector<uint64_t> w(n, 0);
  for (size_t i = 0; i < 8 * n; ++i) w[i / 8] |= uint64_t{b[i]} << (8 * (i % 8));
  return w;
}

struct Job {
  uint64_t base;
  uint32_t size;  // bytes
  size_t words;   // stream length
};

std::string describe(const Job& j) {
  std::ostringstream s;
  s << j.words << " words into " << j.size << " bytes at 0x" << std::hex << j.base;
  return s.str();
}

// The master on one memory (random old contents), with a producer whose
// valid is a seeded coin.
class Bench : public eslam::test::AxiMasterBench<Top> {
 public:
  Bench(const AxiMemConfig& cfg, double p_valid, uint32_t seed)
      : AxiMasterBench(cfg, kRegion, kRegionSize, seed),
        rng_(seed * 7919u + 17u),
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
      if (!have_ && next_ < words_.size() && valid_(rng_)) have_ = true;
      t.in_valid_i = have_;
      t.in_data_i = have_ ? words_[next_] : 0;
      t.in_last_i = have_ && next_ + 1 == words_.size();
    });
    sim_.reset();
  }

  size_t taken() const { return next_; }
  const std::vector<uint64_t>& words() const { return words_; }

  // Starts a job; returns the cycles to its end (busy_o low).
  uint64_t run(const Job& j, uint64_t max_cycles) {
    begin(j);
    return finish(max_cycles);
  }

  // Sets the stream up and gives start_i for one cycle.
  void begin(const Job& j) {
    words_ = random_words(j.words, seed_ * 31 + j.words + j.base);
    next_ = 0;
    have_ = false;
    before_ = mem_.read(kRegion, kRegionSize);
    Top& t = sim_.top();
    t.base_i = static_cast<uint32_t>(j.base);
    t.size_i = j.size;
    t.start_i = 1;
    sim_.tick();
    t.start_i = 0;
    start_cycle_ = sim_.cycle();
  }

  // Runs to the end of the job (busy_o low); returns the cycles since start_i.
  uint64_t finish(uint64_t max_cycles) {
    run_to_idle(max_cycles);
    return sim_.cycle() - start_cycle_ + 1;
  }

  // The memory a correct job leaves: the first min(words, size / 8) words at
  // base, every other byte as before the job.
  std::vector<uint8_t> expected(const Job& j) const {
    std::vector<uint8_t> want = before_;
    const size_t n = std::min(j.words, size_t(j.size / 8));
    for (size_t k = 0; k < n; ++k)
      for (int i = 0; i < 8; ++i) want[j.base - kRegion + 8 * k + size_t(i)] = uint8_t(words_[k] >> (8 * i));
    return want;
  }
  const std::vector<uint8_t>& before() const { return before_; }

 private:
  std::vector<uint64_t> words_;
  std::vector<uint8_t> before_;
  size_t next_ = 0;
  bool have_ = false;
  std::mt19937 rng_;
  std::bernoulli_distribution valid_;
  uint32_t seed_;
  uint64_t start_cycle_ = 0;
};

uint64_t cycle_bound(const Job& j, unsigned latency) {
  return 40 * uint64_t(j.words) + (latency + 100) * (j.words / 4 + 2) + 2000;
}

// Address of the first byte that differs, or 0.
uint64_t first_difference(const std::vector<uint8_t>& got, const std::vector<uint8_t>& want) {
  for (size_t i = 0; i < got.size(); ++i)
    if (got[i] != want[i]) return kRegion + i;
  return 0;
}

const std::vector<Job> kJobs = {
    {kRegion + 0x0100, 64 * 8, 64},      // the stream fills the buffer
    {kRegion + 0x1fc0, 100 * 8, 37},     // across 4 KiB, a short last burst
    {kRegion + 0x3000, 16 * 8, 1},       // one word
    {kRegion + 0x4008, 50 * 8, 80},      // 30 words past the buffer
    {kRegion + 0x5000, 0, 5},            // no buffer at all
    {kRegion + 0x6ff8, 2000 * 8, 2000},  // many bursts, several 4 KiB boundaries
    {kRegion + 0xb000, 33 * 8, 33},      // 2 bursts and 1 word
    {kRegion + 0xc000, 4096, 600},       // one page, overflowing
};

TEST(AxiWriteMasterRtl, StreamsUnderLatenciesAndStalls) {
  eslam::test::sweep_jobs<Bench, Job>(
      eslam::test::stream_settings(), "B latency", &AxiMemConfig::write_latency, kJobs, describe,
      [](Bench& bench, const Job& j, const AxiSetting& s) {
        bench.run(j, cycle_bound(j, s.latency));
        const size_t fit = std::min(j.words, size_t(j.size / 8));
        EXPECT_EQ(bench.taken(), j.words);
        bench.expect_ended(false);
        EXPECT_EQ(bool(bench.top().overflow_o), j.words > fit);
        EXPECT_EQ(bench.top().words_written_o, fit);
        const uint64_t diff =
            first_difference(bench.mem().read(kRegion, kRegionSize), bench.expected(j));
        ASSERT_EQ(diff, 0u) << "first wrong byte at 0x" << std::hex << diff;
      },
      [](Bench& bench) { EXPECT_EQ(bench.mem().stats().write_errors, 0u); });
}

TEST(AxiWriteMasterRtl, Throughput) {
  const Job j{kRegion, 4096 * 8, 4096};
  for (unsigned latency : {1u, 20u, 100u}) {
    AxiMemConfig cfg;
    cfg.write_latency = latency;
    Bench bench(cfg, 1.0, 4);
    const uint64_t cycles = bench.run(j, cycle_bound(j, latency));
    ASSERT_EQ(first_difference(bench.mem().read(kRegion, kRegionSize), bench.expected(j)), 0u);
    const double per_word = double(cycles) / double(j.words);
    std::printf("write 4096 words, B latency %u, no stalls: %llu cycles, %.4f cycles/word\n", latency,
                static_cast<unsigned long long>(cycles), per_word);
    // A pyramid level streams a word every 8 cycles; results far less.
    EXPECT_LE(per_word, latency <= 20 ? 1.2 : 2.5);
  }
}

TEST(AxiWriteMasterRtl, BErrorEndsTheJobCleanly) {
  for (const AxiSetting& s : eslam::test::error_settings()) {
    for (size_t words : {size_t(100), size_t(2000)}) {
      const Job j{kRegion + 0x8000, uint32_t(words * 8), words};
      const std::string what = describe(j) + ", " + s.describe("B latency");
      SCOPED_TRACE(what);
      Bench bench(s.config(&AxiMemConfig::write_latency), s.stall == 0.0 ? 1.0 : 0.6, s.seed);
      bench.label(what);
      const uint64_t err_addr = j.base + 40 * 8;  // word 40, in the burst of words 32..47
      bench.mem().inject_error(err_addr, 8, AxiResp::kSlvErr);
      bench.run(j, cycle_bound(j, s.latency));
      bench.expect_ended(true);
      EXPECT_EQ(bench.taken(), words);  // the rest of the stream was taken
      EXPECT_GE(bench.top().words_written_o, 32u);
      EXPECT_LE(bench.top().words_written_o, words - 16);
      // Outside the buffer nothing changed; inside, each byte is old or its word.
      const std::vector<uint8_t> got = bench.mem().read(kRegion, kRegionSize);
      const std::vector<uint8_t> want = bench.expected(j);
      const std::vector<uint8_t>& old = bench.before();
      for (size_t i = 0; i < got.size(); ++i) {
        if (got[i] != want[i] && got[i] != old[i]) {
          ADD_FAILURE() << "byte 0x" << std::hex << kRegion + i << " is neither old nor new";
          break;
        }
      }
      EXPECT_EQ(bench.mem().read(err_addr, 8),
                std::vector<uint8_t>(old.begin() + long(err_addr - kRegion),
                                     old.begin() + long(err_addr - kRegion) + 8));
      // The next job, without the error, runs normally.
      bench.mem().clear_errors();
      const Job k{kRegion + 0x100, 64 * 8, 64};
      bench.run(k, cycle_bound(k, s.latency));
      EXPECT_FALSE(bench.top().error_o);
      EXPECT_EQ(bench.top().words_written_o, 64u);
      EXPECT_EQ(first_difference(bench.mem().read(kRegion, kRegionSize), bench.expected(k)), 0u);
    }
  }
}

TEST(AxiWriteMasterRtl, BadSetupErrorsWithoutTraffic) {
  for (const Job& j : std::vector<Job>{{kRegion + 4, 64, 20}, {kRegion, 100, 20}}) {
    SCOPED_TRACE(describe(j));
    Bench bench(AxiMemConfig{}, 0.7, 1);
    Top& t = bench.top();
    bench.begin(j);
    EXPECT_TRUE(t.error_o);  // at once
    bench.finish(cycle_bound(j, 1));
    EXPECT_TRUE(t.error_o);
    EXPECT_TRUE(t.done_o);
    EXPECT_EQ(bench.taken(), j.words);  // the stream was taken and dropped
    for (int i = 0; i < 100; ++i) bench.sim().tick();
    EXPECT_EQ(bench.mem().stats().aw, 0u);
    EXPECT_EQ(bench.mem().stats().w_beats, 0u);
    EXPECT_EQ(t.words_written_o, 0u);
  }
}

// A buffer that would run past 2^32 (and wrap to address 0) errors the cycle
// after start_i, with no bus traffic; one that ends exactly at 2^32 is
// written.
TEST(AxiWriteMasterRtl, BufferPastTheAddressSpaceErrorsWithoutTraffic) {
  constexpr uint64_t kTop = uint64_t{1} << 32;
  {
    const Job j{kTop - 8, 16, 4};
    SCOPED_TRACE(describe(j));
    Bench bench(AxiMemConfig{}, 0.7, 2);
    Top& t = bench.top();
    bench.begin(j);
    bench.sim().tick();
    EXPECT_TRUE(t.error_o);
    bench.finish(cycle_bound(j, 1));
    EXPECT_TRUE(t.error_o);
    EXPECT_TRUE(t.done_o);
    EXPECT_EQ(bench.taken(), j.words);
    EXPECT_EQ(bench.mem().stats().aw, 0u);
    EXPECT_EQ(bench.mem().stats().w_beats, 0u);
  }
  {
    const Job j{kTop - 256, 256, 32};
    SCOPED_TRACE(describe(j));
    Bench bench(AxiMemConfig{}, 0.7, 3);
    bench.mem().add_region(kTop - 4096, 4096);
    Top& t = bench.top();
    bench.run(j, cycle_bound(j, 1));
    EXPECT_FALSE(t.error_o);
    EXPECT_TRUE(t.done_o);
    EXPECT_EQ(t.words_written_o, 32u);
    const std::vector<uint8_t> got = bench.mem().read(kTop - 256, 256);
    for (size_t k = 0; k < 32; ++k)
      for (int i = 0; i < 8; ++i)
        ASSERT_EQ(got[8 * k + size_t(i)], uint8_t(bench.words()[k] >> (8 * i))) << "word " << k;
  }
}

// --- The model's write-side checks, driven from C++ ------------------------

struct FakeWriteMaster {
  uint8_t m_axi_awid = 0;
  uint32_t m_axi_awaddr = 0;
  uint8_t m_axi_awlen = 0, m_axi_awsize = 3, m_axi_awburst = 1, m_axi_awvalid = 0, m_axi_awready = 0;
  uint64_t m_axi_wdata = 0;
  uint8_t m_axi_wstrb = 0xff, m_axi_wlast = 0, m_axi_wvalid = 0, m_axi_wready = 0;
  uint8_t m_axi_bid = 0, m_axi_bresp = 0, m_axi_bvalid = 0, m_axi_bready = 1;
};

struct FakeBench {
  explicit FakeBench(const AxiMemConfig& cfg) : mem(cfg) {
    mem.add_region(kRegion, 1 << 16);
    mem.fill(kRegion, 1 << 16, 0xee);
    mem.connect(eslam::sim::axi_write_port(m));
    step();  // cycle 0: nothing valid, the model sets its outputs
  }
  void step() {
    mem.sample();
    mem.drive();
  }
  // Raises `valid`, steps through the cycle in which `ready` is high, and
  // lowers it: one handshake.
  void handshake(uint8_t& valid, const uint8_t& ready) {
    valid = 1;
    for (bool done = false; !done;) {
      done = ready != 0;
      step();
    }
    valid = 0;
  }
  // Holds AW until accepted.
  void aw(uint32_t addr, uint8_t len) {
    m.m_axi_awaddr = addr;
    m.m_axi_awlen = len;
    handshake(m.m_axi_awvalid, m.m_axi_awready);
  }
  // Holds one W beat until accepted.
  void w(uint64_t data, bool last, uint8_t strb = 0xff) {
    m.m_axi_wdata = data;
    m.m_axi_wlast = last;
    m.m_axi_wstrb = strb;
    handshake(m.m_axi_wvalid, m.m_axi_wready);
  }
  // Waits for B; returns BRESP.
  int b() {
    for (int i = 0; i < 100; ++i) {
      if (m.m_axi_bvalid) {
        const int resp = m.m_axi_bresp;
        step();
        return resp;
      }
      step();
    }
    return -1;
  }
  FakeWriteMaster m;
  AxiMem mem;
};

uint64_t word_at(const AxiMem& mem, uint64_t addr) {
  const std::vector<uint8_t> b = mem.read(addr, 8);
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t{b[size_t(i)]} << (8 * i);
  return v;
}

// The start of a broken rule: an AW request at kRegion, or a W beat of
// `data`, the last of its burst when `last` (without an AW).
void request_aw(FakeWriteMaster& m) {
  m.m_axi_awaddr = kRegion;
  m.m_axi_awvalid = 1;
}

std::function<void(FakeWriteMaster&)> offer_w(uint64_t data, bool last) {
  return [=](FakeWriteMaster& m) {
    m.m_axi_wdata = data;
    m.m_axi_wlast = last;
    m.m_axi_wvalid = 1;
  };
}

TEST(AxiMemWriteChecks, ValidDroppedBeforeReady) {
  AxiMemConfig cfg;
  cfg.stalls.aw = 1.0;
  cfg.stalls.w = 1.0;
  expect_rule_broken<FakeBench, FakeWriteMaster>(
      cfg, request_aw, 1, [](FakeWriteMaster& m) { m.m_axi_awvalid = 0; },
      {"cycle 2", "AW", "VALID dropped before READY"});
  expect_rule_broken<FakeBench, FakeWriteMaster>(
      cfg, offer_w(0, true), 2, [](FakeWriteMaster& m) { m.m_axi_wvalid = 0; },
      {"cycle 3", "W", "VALID dropped before READY"});
  expect_rule_broken<FakeBench, FakeWriteMaster>(
      cfg, offer_w(1, false), 1, [](FakeWriteMaster& m) { m.m_axi_wdata = 2; },
      {"W", "payload changed"});
}

TEST(AxiMemWriteChecks, BurstAndBeatRules) {
  // What a case drives on a fresh bench, and what the failure must name.
  struct Case {
    std::function<void(FakeBench&)> drive;
    std::vector<std::string> parts;
  };
  const Case cases[] = {
      {[](FakeBench& b) { b.aw(uint32_t(kRegion + 0xf88), 15); }, {"AW", "crosses a 4 KiB boundary"}},
      {[](FakeBench& b) { b.aw(uint32_t(kRegion), 16); }, {"AW", "longer than 16 beats"}},
      {[](FakeBench& b) { b.aw(uint32_t(kRegion + 0x10000), 0); },
       {"AW", "address 0x20010000 is outside every region"}},
      {[](FakeBench& b) {
         b.aw(uint32_t(kRegion), 1);
         b.w(1, true);  // WLAST on the first of 2 beats
       },
       {"W", "WLAST high on beat 0 of the 2-beat burst"}},
      {[](FakeBench& b) {
         b.aw(uint32_t(kRegion), 1);
         b.w(1, false);
         b.w(2, false);  // no WLAST on the last beat
       },
       {"W", "WLAST low on beat 1 of the 2-beat burst"}},
      {[](FakeBench& b) {
         b.aw(uint32_t(kRegion), 0);
         b.w(1, true, 0x0f);
       },
       {"W", "WSTRB 0xf not all ones"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.parts.back());
    expect_failure(
        [&] {
          FakeBench b(AxiMemConfig{});
          c.drive(b);
        },
        c.parts);
  }
}

TEST(AxiMemWriteChecks, WBeforeAwStrobesAndErrors) {
  AxiMemConfig cfg;
  cfg.full_strobes = false;
  cfg.write_latency = 5;
  FakeBench b(cfg);
  // Three W beats before their AW.
  b.w(0x1111111111111111ull, false);
  b.w(0x2222222222222222ull, false);
  b.w(0x3333333333333333ull, true, 0x0f);
  EXPECT_EQ(word_at(b.mem, kRegion + 0x40), 0xeeeeeeeeeeeeeeeeull);
  b.aw(uint32_t(kRegion + 0x40), 2);
  EXPECT_EQ(b.b(), 0);
  EXPECT_EQ(word_at(b.mem, kRegion + 0x40), 0x1111111111111111ull);
  EXPECT_EQ(word_at(b.mem, kRegion + 0x48), 0x2222222222222222ull);
  EXPECT_EQ(word_at(b.mem, kRegion + 0x50), 0xeeeeeeee33333333ull);
  EXPECT_EQ(word_at(b.mem, kRegion + 0x58), 0xeeeeeeeeeeeeeeeeull);

  // A burst touching an error range: B is SLVERR, the range is not written.
  b.mem.inject_error(kRegion + 0x88, 8, AxiResp::kSlvErr);
  b.aw(uint32_t(kRegion + 0x80), 1);
  b.w(0x4444444444444444ull, false);
  b.w(0x5555555555555555ull, true);
  EXPECT_EQ(b.b(), 2);
  EXPECT_EQ(word_at(b.mem, kRegion + 0x80), 0x4444444444444444ull);
  EXPECT_EQ(word_at(b.mem, kRegion + 0x88), 0xeeeeeeeeeeeeeeeeull);
  EXPECT_EQ(b.mem.stats().write_errors, 1u);
  EXPECT_TRUE(b.mem.idle());
}

}  // namespace
