// eslam_brief_matcher (the BRIEF Matcher with its caches and AXI masters)
// against eslam::match_descriptors, on the AxiMem model: every match record in
// memory equals the golden model's, for empty and one-entry maps, ties,
// distances 0 and 256, map sizes that are not a multiple of the lanes, maps
// larger than the cache (tiles), packed lists and descriptors inside feature
// records, queries from memory and from the extractor's stream, under random
// stalls; setup errors without bus traffic, AXI read and write errors that end
// the run cleanly, truncated result buffers; the cycles of 1024 x 1024.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "Veslam_brief_matcher.h"
#include "common/tables.h"
#include "io/records.h"
#include "match/brief_matcher.h"
#include "match/guided_matcher.h"
#include "sim/axi_mem.h"
#include "sim/sim_ctrl.h"
#include "support/images.h"
#include "support/matching.h"
#include "tests/rtl/flat_axi.h"

namespace {

using eslam::Descriptor;
using eslam::MatchResult;
using namespace eslam::sim;  // AxiMem, AxiMemConfig, AxiResp, AxiStalls
// The module with the m_axi_* names of its axi_req_o / axi_rsp_i (sim/axi_mem.h binds them).
using Top = eslam::test::FlatAxiMaster<Veslam_brief_matcher>;

// The verilated parameters (test_brief_matcher__*.cpp override them).
#ifndef ESLAM_TEST_CACHE
#define ESLAM_TEST_CACHE 1024
#define ESLAM_TEST_LANES 8
#define ESLAM_TEST_QUERIES 1024
#endif
constexpr int kCache = ESLAM_TEST_CACHE;
constexpr int kLanes = ESLAM_TEST_LANES;
constexpr int kMaxQueries = ESLAM_TEST_QUERIES;

constexpr uint64_t kMapBase = 0x10000000;
constexpr uint64_t kMapBytes = 1 << 20;
constexpr uint64_t kQueryBase = 0x20000000;
constexpr uint64_t kQueryBytes = 1 << 16;
constexpr uint64_t kResultBase = 0x30000000;
constexpr uint64_t kResultBytes = 1 << 14;

std::vector<Descriptor> random_descriptors(size_t n, uint64_t seed) {
  const std::vector<uint8_t> b = eslam::test::random_bytes(32 * n, seed);
  std::vector<Descriptor> d(n);
  for (size_t i = 0; i < n; ++i) std::copy(b.begin() + 32 * i, b.begin() + 32 * (i + 1), d[i].begin());
  return d;
}

// A descriptor near `base`: `flips` random bits inverted (close matches, so
// the best and second distances are not all near 128).
Descriptor near(const Descriptor& base, int flips, std::mt19937& rng) {
  Descriptor d = base;
  for (int i = 0; i < flips; ++i) {
    const int bit = static_cast<int>(rng() % 256);
    d[bit / 8] = static_cast<uint8_t>(d[bit / 8] ^ (1u << (bit % 8)));
  }
  return d;
}

struct Job {
  std::vector<Descriptor> queries;
  std::vector<Descriptor> map;
  uint32_t map_stride = 32;     // 32 or 48 (inside feature records, at +16)
  uint32_t query_stride = 32;
  bool follow = false;          // queries from the extractor's stream
  bool ext_error = false;       // the extraction fails (follow)
  uint32_t result_size = kResultBytes;
  void (*tweak)(Top&) = nullptr;  // a last change of the inputs before start_i
  // Guided mode (docs/spec.md 9.1): gmap and gqueries instead of map and
  // queries; map_stride >= 40, query_stride >= 48 (feature records).
  bool guided = false;
  eslam::GuidedConfig gcfg;
  std::vector<eslam::GuidedEntry> gmap;
  std::vector<eslam::GuidedQuery> gqueries;
  size_t query_n() const { return guided ? gqueries.size() : queries.size(); }
};

void set_desc(VlWide<8>& port, const Descriptor& d) {
  for (int w = 0; w < 8; ++w)
    port[w] = uint32_t(d[4 * w]) | uint32_t(d[4 * w + 1]) << 8 | uint32_t(d[4 * w + 2]) << 16 |
              uint32_t(d[4 * w + 3]) << 24;
}

class Bench {
 public:
  Bench(const AxiMemConfig& cfg, uint32_t seed) : mem_(cfg), rng_(seed * 7919u + 3u) {
    mem_.add_region(kMapBase, kMapBytes);
    mem_.add_region(kQueryBase, kQueryBytes);
    mem_.add_region(kResultBase, kResultBytes);
    mem_.connect(eslam::sim::axi_read_port(sim_.top()));
    mem_.connect(eslam::sim::axi_write_port(sim_.top()));
    mem_.attach(sim_);
    // The extractor's side: one descriptor in a random cycle, each to its
    // slot (query index) in a shuffled order, some slots first with a junk
    // descriptor that a later one replaces (as the heap does), then done with
    // the count.
    sim_.on_sample([this] {
      if (sim_.top().ext_desc_valid_i) ++tapped_;
    });
    sim_.on_drive([this] {
      Top& t = sim_.top();
      t.ext_desc_valid_i = 0;
      t.ext_done_i = 0;
      t.ext_error_i = 0;
      if (!feeding_) return;
      if (tap_wait_ > 0) {
        --tap_wait_;
        return;
      }
      if (tapped_ < feed_.size()) {
        const Feed& f = feed_[tapped_];
        t.ext_desc_valid_i = 1;
        t.ext_slot_i = f.slot;
        if (job_.guided) {
          const eslam::GuidedQuery& q = job_.gqueries[f.slot];
          set_desc(t.ext_desc_i, f.junk ? junk_ : q.descriptor);
          t.ext_pos_i = f.junk ? uint64_t{3} << 32 | uint64_t{f.slot} << 16 | f.slot
                               : uint64_t{q.x} | uint64_t{q.y} << 16 | uint64_t{q.level} << 32;
        } else {
          set_desc(t.ext_desc_i, f.junk ? junk_ : job_.queries[f.slot]);
        }
        tap_wait_ = 5 + rng_() % 9;  // a record is 6 words: at most one each 6 cycles
      } else {
        t.ext_count_i = static_cast<uint32_t>(job_.query_n());
        t.ext_done_i = 1;
        t.ext_error_i = job_.ext_error;
        feeding_ = false;
      }
    });
    sim_.reset();
  }

  Top& top() { return sim_.top(); }
  AxiMem& mem() { return mem_; }

  // Writes the lists, starts the job and runs to its end; returns the cycles
  // from start_i to done (busy_o low).
  uint64_t run(const Job& j, uint64_t max_cycles) {
    job_ = j;
    mem_.fill(kResultBase, kResultBytes, 0xA5);
    const uint32_t map_off = (!j.guided && j.map_stride == 48) ? 16 : 0;
    const uint32_t q_off = (!j.guided && j.query_stride == 48) ? 16 : 0;
    if (j.guided) {
      for (size_t k = 0; k < j.gmap.size(); ++k) {
        const eslam::GuidedEntry& e = j.gmap[k];
        uint8_t b[40] = {};
        std::copy(e.descriptor.begin(), e.descriptor.end(), b);
        b[32] = static_cast<uint8_t>(e.u);
        b[33] = static_cast<uint8_t>(e.u >> 8);
        b[34] = static_cast<uint8_t>(e.v);
        b[35] = static_cast<uint8_t>(e.v >> 8);
        b[36] = e.level_lo;
        b[37] = e.level_hi;
        b[38] = static_cast<uint8_t>(rng_());  // reserved: ignored
        mem_.write(kMapBase + k * j.map_stride, b, 40);
      }
      if (!j.follow) {
        for (size_t k = 0; k < j.gqueries.size(); ++k) {
          const eslam::GuidedQuery& q = j.gqueries[k];
          uint8_t r[48];
          for (auto& x : r) x = static_cast<uint8_t>(rng_());  // orientation, score: unused
          r[0] = static_cast<uint8_t>(q.x);
          r[1] = static_cast<uint8_t>(q.x >> 8);
          r[2] = static_cast<uint8_t>(q.y);
          r[3] = static_cast<uint8_t>(q.y >> 8);
          r[4] = q.level;
          std::copy(q.descriptor.begin(), q.descriptor.end(), r + 16);
          mem_.write(kQueryBase + k * j.query_stride, r, 48);
        }
      }
    } else {
      for (size_t k = 0; k < j.map.size(); ++k)
        mem_.write(kMapBase + map_off + k * j.map_stride, j.map[k].data(), 32);
      if (!j.follow)
        for (size_t k = 0; k < j.queries.size(); ++k)
          mem_.write(kQueryBase + q_off + k * j.query_stride, j.queries[k].data(), 32);
    }
    Top& t = sim_.top();
    t.guide_i = j.guided ? (1u | uint32_t(j.gcfg.grid.cell_shift) << 4 |
                            uint32_t(j.gcfg.grid.cells_x) << 8 | uint32_t(j.gcfg.grid.cells_y) << 16)
                         : 0u;
    t.window_i = uint32_t{j.gcfg.radius[0]} | uint32_t{j.gcfg.radius[1]} << 8 |
                 uint32_t{j.gcfg.radius[2]} << 16 | uint32_t{j.gcfg.radius[3]} << 24;
    t.follow_i = j.follow;
    t.map_base_i = static_cast<uint32_t>(kMapBase + map_off);
    t.map_stride_i = j.map_stride;
    t.map_count_i = static_cast<uint32_t>(j.guided ? j.gmap.size() : j.map.size());
    t.query_base_i = static_cast<uint32_t>(kQueryBase + q_off);
    t.query_stride_i = j.query_stride;
    t.query_count_i = j.follow ? 0u : static_cast<uint32_t>(j.query_n());
    t.result_base_i = static_cast<uint32_t>(kResultBase);
    t.result_size_i = j.result_size;
    if (j.tweak) j.tweak(t);
    t.start_i = 1;
    sim_.tick();
    t.start_i = 0;
    tapped_ = 0;
    tap_wait_ = rng_() % 200;  // the extractor's records come later
    feeding_ = j.follow;
    feed_.clear();
    if (j.follow) {
      std::vector<uint32_t> slots(j.query_n());
      for (uint32_t k = 0; k < slots.size(); ++k) slots[k] = k;
      std::shuffle(slots.begin(), slots.end(), rng_);
      for (uint32_t k : slots) {
        if (rng_() % 8 == 0) feed_.push_back({k, true});
        feed_.push_back({k, false});
      }
      for (auto& b : junk_) b = static_cast<uint8_t>(rng_());
    }
    const uint64_t start = sim_.cycle();
    sim_.run_until([&t] { return !t.busy_o; }, max_cycles);
    return sim_.cycle() - start + 1;
  }

  std::vector<MatchResult> records(size_t n) {
    const std::vector<uint8_t> bytes = mem_.read(kResultBase, 8 * n);
    std::vector<MatchResult> out;
    for (size_t i = 0; i < n; ++i) {
      eslam::MatchRecord r{};
      std::copy(bytes.begin() + 8 * i, bytes.begin() + 8 * (i + 1), r.begin());
      out.push_back(eslam::unpack_match(r));
    }
    return out;
  }

  // True when no byte of the result buffer past `n` records changed.
  bool untouched_after(size_t n) {
    const std::vector<uint8_t> bytes = mem_.read(kResultBase, kResultBytes);
    return std::all_of(bytes.begin() + 8 * n, bytes.end(), [](uint8_t b) { return b == 0xA5; });
  }

 private:
  eslam::sim::SimCtrl<Top> sim_;
  AxiMem mem_;
  std::mt19937 rng_;
  Job job_;
  struct Feed {
    uint32_t slot;
    bool junk;  // a descriptor that a later one for the slot replaces
  };
  std::vector<Feed> feed_;
  eslam::Descriptor junk_{};
  size_t tapped_ = 0;
  unsigned tap_wait_ = 0;
  bool feeding_ = false;
};

uint64_t bound(const Job& j) {
  const size_t m = j.guided ? j.gmap.size() : j.map.size();
  const uint64_t tiles = m / kCache + 1;
  return 20000 + tiles * (j.query_n() + 8) * (kCache / kLanes + 40) + 40 * m + 60 * j.query_n();
}

// Runs the job and checks every record against the golden model.
void expect_matches(Bench& b, const Job& j, const std::string& what) {
  SCOPED_TRACE(what);
  b.run(j, bound(j));
  const std::vector<MatchResult> want = eslam::match_descriptors(j.queries, j.map);
  EXPECT_TRUE(b.top().done_o || !b.top().busy_o);
  EXPECT_EQ(b.top().error_o, 0u);
  ASSERT_EQ(b.top().match_count_o, j.queries.size());
  const std::vector<MatchResult> got = b.records(j.queries.size());
  for (size_t i = 0; i < want.size(); ++i) {
    ASSERT_TRUE(eslam::test::same(got[i], want[i])) << "query " << i;
  }
  EXPECT_TRUE(b.untouched_after(j.queries.size())) << "a write past the records";
  EXPECT_TRUE(b.mem().idle());
}

// Maps of the given sizes with near copies of some queries.
Job make_job(size_t queries, size_t map, uint64_t seed) {
  std::mt19937 rng(static_cast<uint32_t>(seed));
  Job j;
  j.map = random_descriptors(map, seed * 2 + 1);
  j.queries = random_descriptors(queries, seed * 2 + 2);
  for (size_t i = 0; i < queries && map > 0; i += 2)
    j.queries[i] = near(j.map[rng() % map], static_cast<int>(rng() % 40), rng);
  return j;
}

AxiMemConfig memory(unsigned latency, double stall, uint32_t seed) {
  AxiMemConfig c;
  c.read_latency = latency;
  c.write_latency = latency / 2 + 1;
  c.stalls = AxiStalls::all(stall);
  c.seed = seed;
  return c;
}

TEST(BriefMatcherRtl, EdgeCasesEqualTheModel) {
  Bench b(memory(20, 0.0, 1), 1);
  {
    Job j = make_job(5, 0, 1);  // empty map: no-match records
    expect_matches(b, j, "empty map");
    EXPECT_EQ(b.records(1)[0].best_index, eslam::kNoIndex);
  }
  expect_matches(b, make_job(7, 1, 2), "one-entry map");
  {
    Job j = make_job(6, 12, 3);  // ties: every map entry equal
    std::fill(j.map.begin(), j.map.end(), j.map[0]);
    expect_matches(b, j, "all-equal map");
    EXPECT_EQ(b.records(1)[0].best_distance, b.records(1)[0].second_distance);
  }
  {
    Job j = make_job(2, 9, 4);  // distance 0 and 256
    j.queries[0] = j.map[5];
    for (int i = 0; i < 32; ++i) j.queries[1][i] = static_cast<uint8_t>(~j.map[0][i]);
    std::fill(j.map.begin() + 1, j.map.end(), j.map[0]);
    j.map[5] = j.queries[0];
    expect_matches(b, j, "distances 0 and 256");
  }
  for (size_t m : {size_t(kLanes - 1), size_t(kLanes + 1), size_t(3 * kLanes + 5), size_t(kCache - 1),
                   size_t(kCache)})
    expect_matches(b, make_job(9, m, m), "map of " + std::to_string(m));
  expect_matches(b, make_job(1, 33, 5), "one query");
  expect_matches(b, make_job(0, 33, 6), "no queries");
}

TEST(BriefMatcherRtl, MapsLargerThanTheCacheAreTiled) {
  Bench b(memory(30, 0.1, 2), 2);
  for (size_t m : {size_t(kCache + 1), size_t(2 * kCache + kLanes + 3), size_t(3 * kCache)}) {
    Job j = make_job(13, m, 100 + m);
    // The best match in a late tile, and ties across tiles.
    j.queries[1] = j.map[m - 1];
    j.map[3] = j.map[m - 2];
    j.queries[3] = j.map[3];
    expect_matches(b, j, "tiled map of " + std::to_string(m));
  }
}

TEST(BriefMatcherRtl, StridesSourcesAndStalls) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    for (double stall : {0.0, 0.3}) {
      Bench b(memory(seed * 25, stall, seed), seed);
      const std::string tag = "seed " + std::to_string(seed) + ", stall " + std::to_string(stall);
      Job j = make_job(40, kCache / 2 + 3, seed);
      expect_matches(b, j, tag + ", packed lists");
      j.map_stride = 48;
      j.query_stride = 48;
      expect_matches(b, j, tag + ", descriptors in feature records");
      Job f = make_job(std::min(kMaxQueries, 70), kCache + 9, seed + 10);
      f.follow = true;
      expect_matches(b, f, tag + ", queries from the extractor, 2 tiles");
    }
  }
}

TEST(BriefMatcherRtl, SetupErrorsEndWithoutBusTraffic) {
  Bench b(memory(10, 0.0, 4), 4);
  Job bad = make_job(4, 20, 7);
  struct Case {
    const char* what;
    int flag;
    void (*set)(Top&);
  };
  const Case cases[] = {
      {"map base", 0, [](Top& t) { t.map_base_i |= 4; }},
      {"map stride", 0, [](Top& t) { t.map_stride_i = 24; }},
      {"query stride", 0, [](Top& t) { t.query_stride_i = 36; }},
      {"result size", 0, [](Top& t) { t.result_size_i = 100; }},
      {"query count", 1, [](Top& t) { t.query_count_i = kMaxQueries + 1; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const uint64_t ar = b.mem().stats().ar, aw = b.mem().stats().aw;
    bad.tweak = c.set;
    const uint64_t cycles = b.run(bad, 100);
    EXPECT_LE(cycles, 5u);
    EXPECT_EQ(b.top().error_o, 1u << c.flag);
    EXPECT_EQ(b.mem().stats().ar, ar);
    EXPECT_EQ(b.mem().stats().aw, aw);
  }
  // A good run after the errors.
  expect_matches(b, make_job(4, 20, 8), "after setup errors");
}

TEST(BriefMatcherRtl, AxiErrorsEndTheRunCleanly) {
  for (AxiResp resp : {AxiResp::kSlvErr, AxiResp::kDecErr}) {
    Bench b(memory(15, 0.2, 5), 5);
    Job j = make_job(10, kCache + 40, 11);
    // A failing read in the second tile of the map.
    b.mem().inject_error(kMapBase + 32 * (kCache + 20), 8, resp);
    b.run(j, bound(j));
    EXPECT_EQ(b.top().error_o, 1u << 2) << "AXI_READ_ERROR";
    EXPECT_TRUE(b.untouched_after(0)) << "records written after a read error";
    b.mem().clear_errors();
    // A failing query read.
    b.mem().inject_error(kQueryBase + 32 * 3, 8, resp);
    b.run(j, bound(j));
    EXPECT_EQ(b.top().error_o, 1u << 2);
    b.mem().clear_errors();
    // A failing record write: the run still ends.
    b.mem().inject_error(kResultBase + 8, 8, resp);
    b.run(j, bound(j));
    EXPECT_EQ(b.top().error_o & (1u << 3), 1u << 3) << "AXI_WRITE_ERROR";
    b.mem().clear_errors();
    expect_matches(b, j, "after AXI errors");
  }
}

TEST(BriefMatcherRtl, TruncatedResultsAndFailedExtraction) {
  Bench b(memory(10, 0.1, 6), 6);
  Job j = make_job(30, 50, 12);
  j.result_size = 8 * 11;
  b.run(j, bound(j));
  EXPECT_EQ(b.top().error_o, 1u << 4) << "RESULT_TRUNCATED";
  EXPECT_EQ(b.top().match_count_o, 11u);
  EXPECT_TRUE(b.untouched_after(11));
  const std::vector<MatchResult> want = eslam::match_descriptors(j.queries, j.map);
  const std::vector<MatchResult> got = b.records(11);
  for (size_t i = 0; i < 11; ++i) EXPECT_EQ(got[i], want[i]) << i;

  Job f = make_job(20, 50, 13);
  f.follow = true;
  f.ext_error = true;
  b.run(f, bound(f));
  EXPECT_EQ(b.top().error_o, 1u << 5) << "EXTRACTION_FAILED";
  EXPECT_EQ(b.top().match_count_o, 0u);
  EXPECT_TRUE(b.untouched_after(0));
}

// The figure: 1024 queries x 1024 map descriptors from memory, AXI
// included, read latency 40 and 10 % stalls as the extractor's figure.
// Only with the default parameters; compiled out (not skipped) otherwise, since
// ctest reports a run with any GTEST_SKIP as skipped and so would hide a
// failure of the variant's other tests.
#if ESLAM_TEST_CACHE == 1024 && ESLAM_TEST_QUERIES == 1024
TEST(BriefMatcherRtl, CyclesFor1024x1024) {
  Bench b(memory(40, 0.1, 1), 1);
  Job j = make_job(1024, 1024, 77);
  const uint64_t cycles = b.run(j, 400000);
  ASSERT_EQ(b.top().error_o, 0u);
  ASSERT_EQ(b.top().match_count_o, 1024u);
  EXPECT_LE(cycles - b.top().cycles_o, 1u) << "CYCLES counts start_i to done";
  std::printf("eslam_brief_matcher: 1024 x 1024, %d lanes, latency 40, 10%% stalls: %llu cycles\n",
              kLanes, static_cast<unsigned long long>(cycles));
  EXPECT_LE(cycles, 150000u) << "the issue's bar";
  const std::vector<MatchResult> want = eslam::match_descriptors(j.queries, j.map);
  EXPECT_EQ(b.records(1024), want);
}
#endif

// ---------------------------------------------------------------- guided mode

// A guided job: n map entries spread over a 640 x 480 grid of 32-pixel cells
// in cell order, q feature queries near them (some far), radii per level.
Job make_guided(size_t q, size_t n, uint64_t seed) {
  std::mt19937 rng(static_cast<uint32_t>(seed));
  Job j;
  j.guided = true;
  j.map_stride = 40;
  j.query_stride = 48;
  j.gcfg.grid = {5, 20, 15};
  j.gcfg.radius = {12, 15, 18, 22};
  const auto descs = random_descriptors(std::max<size_t>(n, 1), seed * 2 + 1);
  std::vector<eslam::GuidedEntry> e(n);
  for (size_t k = 0; k < n; ++k) {
    e[k].u = static_cast<uint16_t>(rng() % 640);
    e[k].v = static_cast<uint16_t>(rng() % 480);
    e[k].level_lo = static_cast<uint8_t>(rng() % 2);
    e[k].level_hi = static_cast<uint8_t>(2 + rng() % 2);
    e[k].descriptor = descs[k];
  }
  j.gmap = eslam::sort_guided_map(e, j.gcfg.grid).entries;
  for (size_t i = 0; i < q; ++i) {
    eslam::GuidedQuery g;
    g.level = static_cast<uint8_t>(rng() % 4);
    const int wl = 640 * 5 / (5 + g.level), hl = 480 * 5 / (5 + g.level);
    g.x = static_cast<uint16_t>(rng() % wl);
    g.y = static_cast<uint16_t>(rng() % hl);
    g.descriptor = n > 0 && i % 2 == 0 ? near(descs[rng() % n], static_cast<int>(rng() % 30), rng)
                                       : random_descriptors(1, seed * 977 + i)[0];
    j.gqueries.push_back(g);
  }
  return j;
}

void expect_guided(Bench& b, const Job& j, const std::string& what) {
  SCOPED_TRACE(what);
  b.run(j, bound(j));
  const std::vector<MatchResult> want = eslam::match_guided(j.gqueries, j.gmap, j.gcfg);
  EXPECT_EQ(b.top().error_o, 0u);
  ASSERT_EQ(b.top().match_count_o, j.gqueries.size());
  const std::vector<MatchResult> got = b.records(j.gqueries.size());
  int candidates = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    if (want[i].best_index != eslam::kNoIndex) ++candidates;
    ASSERT_TRUE(eslam::test::same(got[i], want[i])) << "query " << i;
  }
  EXPECT_TRUE(b.untouched_after(j.gqueries.size())) << "a write past the records";
  EXPECT_TRUE(b.mem().idle());
  if (j.gqueries.size() >= 20 && j.gmap.size() >= 20) {
    EXPECT_GT(candidates, 0) << "a test with no candidate at all";
  }
}

TEST(BriefMatcherRtl, GuidedFromMemoryAndFromTheExtractor) {
  for (uint32_t seed : {1u, 2u}) {
    Bench b(memory(seed == 1 ? 1 : 40, seed == 1 ? 0.0 : 0.1, seed), seed);
    for (size_t n : {size_t{0}, size_t{1}, size_t{300}, static_cast<size_t>(kCache)}) {
      if (n > static_cast<size_t>(kCache)) continue;  // one tile at most
      Job j = make_guided(std::min<size_t>(200, kMaxQueries), n, seed * 100 + n);
      expect_guided(b, j, "memory, map " + std::to_string(n));
      j.follow = true;
      expect_guided(b, j, "extractor, map " + std::to_string(n));
      // Strides past the element (a gap between entries and between records).
      j.follow = false;
      j.map_stride = 48;
      j.query_stride = 64;
      expect_guided(b, j, "strides, map " + std::to_string(n));
    }
    // Then the brute-force mode on the same matcher.
    expect_matches(b, make_job(50, 100, seed), "brute force after guided");
  }
}

TEST(BriefMatcherRtl, GuidedErrorsGiveNoRecords) {
  Bench b(memory(20, 0.0, 7), 7);
  struct Case {
    const char* what;
    int flag;
    void (*change)(Job&);
  };
  const Case cases[] = {
      {"cell shift 2", eslam::tables::kRegMatchErrorFlagsBadGridLsb,
       [](Job& j) { j.gcfg.grid.cell_shift = 2; }},
      {"no columns", eslam::tables::kRegMatchErrorFlagsBadGridLsb,
       [](Job& j) { j.gcfg.grid.cells_x = 0; }},
      {"too many cells", eslam::tables::kRegMatchErrorFlagsBadGridLsb,
       [](Job& j) { j.gcfg.grid = {3, 33, 32}; }},
      {"out of cell order", eslam::tables::kRegMatchErrorFlagsBadMapLsb,
       [](Job& j) { std::swap(j.gmap.front(), j.gmap.back()); }},
      {"outside the grid", eslam::tables::kRegMatchErrorFlagsBadMapLsb,
       [](Job& j) { j.gmap.back().v = 480; }},
      {"level range", eslam::tables::kRegMatchErrorFlagsBadMapLsb,
       [](Job& j) { j.gmap[3].level_lo = 3, j.gmap[3].level_hi = 1; }},
      {"map larger than the cache", eslam::tables::kRegMatchErrorFlagsBadMapLsb,
       [](Job& j) { j.gmap.resize(static_cast<size_t>(kCache) + 1, j.gmap.back()); }},
      {"query level 4", eslam::tables::kRegMatchErrorFlagsBadQueryLevelLsb,
       [](Job& j) { j.gqueries[5].level = 4; }},
      // The queries from memory stream after the map: the first ones are
      // matched before the last is read, and still no record is written.
      {"last query level 9", eslam::tables::kRegMatchErrorFlagsBadQueryLevelLsb,
       [](Job& j) { j.gqueries.back().level = 9; }},
      {"map stride 32", eslam::tables::kRegMatchErrorFlagsBadAlignLsb,
       [](Job& j) { j.map_stride = 32; }},
      {"query stride 40", eslam::tables::kRegMatchErrorFlagsBadAlignLsb,
       [](Job& j) { j.query_stride = 40; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    Job j = make_guided(30, 40, 11);
    c.change(j);
    b.run(j, bound(j) + 100000);
    EXPECT_EQ(b.top().error_o, 1u << c.flag);
    EXPECT_EQ(b.top().match_count_o, 0u);
    EXPECT_TRUE(b.untouched_after(0)) << "records written";
    EXPECT_TRUE(b.mem().idle());
  }
  // And a good run after them.
  expect_guided(b, make_guided(30, 40, 12), "after the errors");
}

// Guided from memory the query records are read after the map and matched as
// they arrive: a failing read of a late record (queries before it already
// matched) or of the map still ends the run with no record written.
TEST(BriefMatcherRtl, GuidedReadErrorsGiveNoRecords) {
  for (AxiResp resp : {AxiResp::kSlvErr, AxiResp::kDecErr}) {
    Bench b(memory(10, 0.1, 8), 8);
    const size_t q = std::min<size_t>(200, kMaxQueries), m = std::min<size_t>(300, kCache);
    const Job j = make_guided(q, m, 21);
    b.mem().inject_error(kQueryBase + 48 * (q * 9 / 10), 8, resp);
    b.run(j, bound(j));
    EXPECT_EQ(b.top().error_o, 1u << 2) << "AXI_READ_ERROR in the query records";
    EXPECT_EQ(b.top().match_count_o, 0u);
    EXPECT_TRUE(b.untouched_after(0)) << "records written after a query read error";
    EXPECT_TRUE(b.mem().idle());
    b.mem().clear_errors();
    b.mem().inject_error(kMapBase + 40 * (m * 5 / 6), 8, resp);
    b.run(j, bound(j));
    EXPECT_EQ(b.top().error_o, 1u << 2) << "AXI_READ_ERROR in the map";
    EXPECT_TRUE(b.untouched_after(0)) << "records written after a map read error";
    b.mem().clear_errors();
    expect_guided(b, j, "after the read errors");
  }
}

#if ESLAM_TEST_CACHE >= 1024
TEST(BriefMatcherRtl, GuidedCyclesOfAFrame) {
  Bench b(memory(40, 0.0, 3), 3);
  Job j = make_guided(1000, 1000, 5);
  j.follow = true;
  const uint64_t cycles = b.run(j, bound(j));
  const std::vector<MatchResult> want = eslam::match_guided(j.gqueries, j.gmap, j.gcfg);
  ASSERT_EQ(b.records(want.size()), want);
  std::printf("guided, 1000 features x 1000 map entries following the extractor: %llu cycles "
              "from start (the map read during the extraction)\n",
              static_cast<unsigned long long>(cycles));
  // From memory (the SLAM's FM after MU): the map read first, then the
  // records read while the first ones are matched.
  j.follow = false;
  const uint64_t from_memory = b.run(j, bound(j));
  ASSERT_EQ(b.records(want.size()), want);
  std::printf("guided, the same from memory (read latency 40): %llu cycles\n",
              static_cast<unsigned long long>(from_memory));
}
#endif

}  // namespace
