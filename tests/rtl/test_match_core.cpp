// eslam_match_core against eslam::match_descriptors / match_one
// (docs/spec.md, 9): edge cases (empty map, one entry, ties, distances 0 and
// 256), map sizes that are not multiples of the lane count, random and
// near-duplicate descriptors, random valid gaps and output stalls under
// several seeds, several query batches on one map, reloads, tiled maps larger
// than the cache, and the cycle count of 1024 x 1024.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <random>
#include <vector>

#include "Veslam_match_core.h"
#include "match/brief_matcher.h"
#include "sim/sim_ctrl.h"

// The verilated parameters (test_match_core__*.cpp override them).
#ifndef ESLAM_MATCHER_LANES
#define ESLAM_MATCHER_LANES 8
#endif
#ifndef ESLAM_MATCHER_CACHE_SIZE
#define ESLAM_MATCHER_CACHE_SIZE 1024
#endif

namespace {

using eslam::Descriptor;
using eslam::MatchResult;

constexpr size_t kCacheSize = ESLAM_MATCHER_CACHE_SIZE;

Descriptor random_descriptor(std::mt19937& rng) {
  Descriptor d;
  for (auto& b : d) b = static_cast<uint8_t>(rng());
  return d;
}

Descriptor flip_bits(Descriptor d, int n, std::mt19937& rng) {
  for (int i = 0; i < n; ++i) {
    const int bit = static_cast<int>(rng() % 256);
    d[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
  }
  return d;
}

std::vector<Descriptor> random_set(size_t n, std::mt19937& rng) {
  std::vector<Descriptor> v;
  for (size_t i = 0; i < n; ++i) v.push_back(random_descriptor(rng));
  return v;
}

// Few bases with 0..3 bit flips each: ties and close seconds are common.
std::vector<Descriptor> near_duplicates(size_t n, const std::vector<Descriptor>& bases,
                                        std::mt19937& rng) {
  std::vector<Descriptor> v;
  for (size_t i = 0; i < n; ++i)
    v.push_back(flip_bits(bases[rng() % bases.size()], static_cast<int>(rng() % 4), rng));
  return v;
}

void set_desc(VlWide<8>& port, const Descriptor& d) {
  // Bit i of the descriptor is bit i % 8 of byte i / 8 (little-endian bytes).
  for (int w = 0; w < 8; ++w)
    port[w] = uint32_t{d[4 * w]} | uint32_t{d[4 * w + 1]} << 8 | uint32_t{d[4 * w + 2]} << 16 |
              uint32_t{d[4 * w + 3]} << 24;
}

uint64_t pack(const MatchResult& r) {
  return uint64_t{r.best_index} | uint64_t{r.best_distance} << 32 |
         uint64_t{r.second_distance} << 48;
}

MatchResult unpack(uint64_t v) {
  MatchResult r;
  r.best_index = static_cast<uint32_t>(v);
  r.best_distance = static_cast<uint16_t>(v >> 32);
  r.second_distance = static_cast<uint16_t>(v >> 48);
  return r;
}

std::string str(const MatchResult& r) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%u, %u, %u)", r.best_index, r.best_distance, r.second_distance);
  return buf;
}

// One query with its tile inputs.
struct Query {
  Descriptor desc;
  uint32_t base = 0;
  bool merge = false;
  MatchResult prev;
};

class Harness {
 public:
  explicit Harness(uint32_t seed) : rng_(seed), seed_(seed) {
    auto& t = sim_.top();
    sim_.on_sample([this, &t] {
      if (t.map_valid_i && t.map_ready_o) ++map_taken_;
      if (t.q_valid_i && t.q_ready_o) {
        if (first_q_cycle_ == 0) first_q_cycle_ = sim_.cycle();
        ++q_taken_;
      }
      if (t.out_valid_o && t.out_ready_i) {
        got_.push_back(unpack(t.out_rec_o));
        last_out_cycle_ = sim_.cycle();
      }
    });
    // Idle control through reset: every input starts random under
    // ESLAM_RAND_RESET (sim/sim_ctrl.h).
    t.load_i = 0;
    t.map_valid_i = 0;
    t.q_valid_i = 0;
    t.out_ready_i = 0;
    sim_.reset();
  }

  void set_stalls(double p_valid, double p_ready) {
    p_valid_ = p_valid;
    p_ready_ = p_ready;
  }

  // Waits for idle_o, pulses load_i, streams the map (random gaps); the core
  // takes min(size, CacheSize) of them.
  void load(const std::vector<Descriptor>& map) {
    auto& t = sim_.top();
    wait_idle();
    t.load_i = 1;
    t.map_count_i = static_cast<uint32_t>(map.size());
    sim_.tick();
    t.load_i = 0;
    std::bernoulli_distribution valid(p_valid_);
    map_taken_ = 0;
    const uint64_t limit = sim_.cycle() + 100 * map.size() + 1000;
    bool have = false;
    while (map_taken_ < std::min(map.size(), kCacheSize)) {
      if (!have && valid(rng_)) have = true;
      t.map_valid_i = have;
      if (have) set_desc(t.map_desc_i, map[map_taken_]);
      const size_t before = map_taken_;
      sim_.tick();
      if (map_taken_ != before) have = false;
      ASSERT_LT(sim_.cycle(), limit) << "load hang, seed " << seed_;
    }
    t.map_valid_i = 0;
    // The load ends one cycle after the last descriptor (or at once for 0).
    sim_.tick();
    EXPECT_EQ(t.map_ready_o, 0);
  }

  // Runs a batch of queries, returns the records.
  std::vector<MatchResult> run(const std::vector<Query>& qs) {
    auto& t = sim_.top();
    std::bernoulli_distribution valid(p_valid_), ready(p_ready_);
    got_.clear();
    q_taken_ = 0;
    first_q_cycle_ = 0;
    const uint64_t limit = sim_.cycle() + 200 * (qs.size() + 1) * (kCacheSize / 8 + 10);
    bool have = false;
    while (got_.size() < qs.size()) {
      if (!have && q_taken_ < qs.size() && valid(rng_)) have = true;
      t.q_valid_i = have;
      if (have) {
        const Query& q = qs[q_taken_];
        set_desc(t.q_desc_i, q.desc);
        t.q_base_i = q.base;
        t.q_merge_i = q.merge;
        t.q_prev_i = pack(q.prev);
      }
      t.out_ready_i = ready(rng_);
      const size_t before = q_taken_;
      sim_.tick();
      if (q_taken_ != before) have = false;
      if (sim_.cycle() >= limit) {
        ADD_FAILURE() << "query hang, seed " << seed_;
        break;
      }
    }
    t.q_valid_i = 0;
    t.out_ready_i = 0;
    return got_;
  }

  void wait_idle() {
    auto& t = sim_.top();
    t.out_ready_i = 1;
    sim_.run_until([&] { return t.idle_o != 0; }, 10000);
    t.out_ready_i = 0;
  }

  uint64_t batch_cycles() const { return last_out_cycle_ - first_q_cycle_ + 1; }
  uint32_t seed() const { return seed_; }

 private:
  eslam::sim::SimCtrl<Veslam_match_core> sim_;
  std::mt19937 rng_;
  uint32_t seed_;
  double p_valid_ = 1.0, p_ready_ = 1.0;
  size_t map_taken_ = 0, q_taken_ = 0;
  uint64_t first_q_cycle_ = 0, last_out_cycle_ = 0;
  std::vector<MatchResult> got_;
};

std::vector<Query> plain(const std::vector<Descriptor>& descs) {
  std::vector<Query> qs;
  for (const auto& d : descs) qs.push_back({d, 0, false, {}});
  return qs;
}

// Matches queries against map on h, checks against the golden model.
void check(Harness& h, const std::vector<Descriptor>& queries, const std::vector<Descriptor>& map,
           const char* what) {
  const auto want = eslam::match_descriptors(queries, map);
  const auto got = h.run(plain(queries));
  ASSERT_EQ(got.size(), want.size()) << what << ", seed " << h.seed();
  int bad = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    if (!(got[i] == want[i]) && ++bad <= 5)
      ADD_FAILURE() << what << ": map " << map.size() << ", query " << i << ": rtl " << str(got[i])
                    << ", model " << str(want[i]) << ", seed " << h.seed();
  }
  EXPECT_EQ(bad, 0) << what << ", seed " << h.seed();
}

TEST(BriefMatcherRtl, EdgeCases) {
  Harness h(1);
  std::mt19937 rng(1);
  const auto qs = random_set(5, rng);
  // After reset the map is empty.
  check(h, qs, {}, "empty after reset");
  EXPECT_EQ(h.run(plain(qs))[0],
            (MatchResult{eslam::kNoIndex, eslam::kNoDistance, eslam::kNoDistance}));
  h.load({});
  check(h, qs, {}, "empty load");
  // One entry: second 0xFFFF; distance 0 (the entry itself) and 256 (its complement).
  const Descriptor m0 = random_descriptor(rng);
  Descriptor inv = m0;
  for (auto& b : inv) b = static_cast<uint8_t>(~b);
  h.load({m0});
  const auto r = h.run(plain({m0, inv}));
  EXPECT_EQ(r[0], (MatchResult{0, 0, eslam::kNoDistance}));
  EXPECT_EQ(r[1], (MatchResult{0, 256, eslam::kNoDistance}));
  check(h, {m0, inv, qs[0]}, {m0}, "one entry");
  // All equal: ties everywhere, lowest index, second = best.
  for (size_t n : {size_t{2}, size_t{9}, size_t{17}, kCacheSize}) {
    const std::vector<Descriptor> same(n, m0);
    h.load(same);
    const auto s = h.run(plain({m0, inv}));
    EXPECT_EQ(s[0], (MatchResult{0, 0, 0})) << n;
    EXPECT_EQ(s[1], (MatchResult{0, 256, 256})) << n;
    check(h, {m0, inv, qs[1], flip_bits(m0, 1, rng)}, same, "all equal");
  }
  // Distance 256 against a complement at the end of a partial word.
  std::vector<Descriptor> map = random_set(13, rng);
  map[12] = inv;
  h.load(map);
  check(h, {m0, inv, qs[2]}, map, "complement last");
}

TEST(BriefMatcherRtl, SizesRandomAndNearDuplicatesUnderStalls) {
  const std::vector<size_t> sizes = {1, 2, 7, 8, 9, 15, 16, 17, 63, 64, 65, 1000, 1023, 1024};
  const std::vector<std::pair<double, double>> stalls = {{1.0, 1.0}, {0.6, 0.7}, {0.9, 0.3}};
  for (uint32_t seed : {11u, 12u, 13u}) {
    std::printf("seed %u\n", seed);
    Harness h(seed);
    std::mt19937 rng(seed);
    int k = 0;
    for (size_t n : sizes) {
      if (n > kCacheSize) continue;
      const auto [pv, pr] = stalls[k++ % stalls.size()];
      h.set_stalls(pv, pr);
      const auto map = random_set(n, rng);
      h.load(map);
      auto queries = random_set(20, rng);
      for (int i = 0; i < 5; ++i) queries.push_back(flip_bits(map[rng() % n], i, rng));
      check(h, queries, map, "random");

      const auto bases = random_set(1 + rng() % 4, rng);
      const auto dmap = near_duplicates(n, bases, rng);
      h.load(dmap);
      check(h, near_duplicates(40, bases, rng), dmap, "near duplicates");
    }
  }
}

TEST(BriefMatcherRtl, BatchesAndReload) {
  for (uint32_t seed : {21u, 22u}) {
    std::printf("seed %u\n", seed);
    Harness h(seed);
    h.set_stalls(0.7, 0.6);
    std::mt19937 rng(seed);
    const auto bases = random_set(3, rng);
    const auto map1 = near_duplicates(std::min<size_t>(300, kCacheSize), bases, rng);
    h.load(map1);
    for (int b = 0; b < 4; ++b) check(h, near_duplicates(50, bases, rng), map1, "batch on map 1");
    const auto map2 = random_set(std::min<size_t>(77, kCacheSize - 3), rng);
    h.load(map2);
    for (int b = 0; b < 3; ++b) {
      auto qs = random_set(30, rng);
      qs.push_back(map2.back());
      check(h, qs, map2, "batch on map 2");
    }
    h.load(map1);  // a larger map again: no stale entries of map 2 count
    check(h, near_duplicates(50, bases, rng), map1, "map 1 reloaded");
  }
}

// A map of several cache tiles: tile k runs with base = its first index and
// the records of tiles 0..k-1 merged in; the last records must equal one big map.
void check_tiled(uint32_t seed, size_t map_size, size_t tile, bool dupes) {
  std::printf("seed %u, map %zu, tile %zu\n", seed, map_size, tile);
  Harness h(seed);
  h.set_stalls(0.8, 0.7);
  std::mt19937 rng(seed);
  const auto bases = random_set(3, rng);
  const auto map = dupes ? near_duplicates(map_size, bases, rng) : random_set(map_size, rng);
  const auto queries = dupes ? near_duplicates(60, bases, rng) : random_set(60, rng);
  std::vector<Query> qs = plain(queries);
  for (size_t first = 0; first < map_size; first += tile) {
    const size_t n = std::min(tile, map_size - first);
    h.load(std::vector<Descriptor>(map.begin() + first, map.begin() + first + n));
    for (auto& q : qs) {
      q.base = static_cast<uint32_t>(first);
      q.merge = first != 0;
    }
    const auto got = h.run(qs);
    ASSERT_EQ(got.size(), qs.size());
    for (size_t i = 0; i < qs.size(); ++i) qs[i].prev = got[i];
  }
  int bad = 0;
  for (size_t i = 0; i < qs.size(); ++i) {
    const MatchResult want = eslam::match_one(queries[i], map);
    if (!(qs[i].prev == want) && ++bad <= 5)
      ADD_FAILURE() << "tiled, query " << i << ": rtl " << str(qs[i].prev) << ", model "
                    << str(want) << ", seed " << seed;
  }
  EXPECT_EQ(bad, 0);
}

TEST(BriefMatcherRtl, TiledMapEqualsOneBigMap) {
  check_tiled(31, 2500, kCacheSize, false);
  check_tiled(32, 2500, kCacheSize, true);
  check_tiled(33, 1000, std::min<size_t>(300, kCacheSize), true);  // ties across tile borders
  check_tiled(34, 700, 1, true);                                   // one-entry tiles
}

TEST(BriefMatcherRtl, MapCountClampedToCacheSize) {
  Harness h(51);
  h.set_stalls(0.8, 0.8);
  std::mt19937 rng(51);
  const auto map = random_set(kCacheSize + 5, rng);
  h.load(map);  // map_count_i = CacheSize + 5: only CacheSize are taken
  const std::vector<Descriptor> kept(map.begin(), map.begin() + kCacheSize);
  auto qs = random_set(10, rng);
  qs.push_back(map[kCacheSize]);  // an entry past the cache must not match
  qs.push_back(map[kCacheSize - 1]);
  check(h, qs, kept, "clamped");
}

// Only with a cache of 1024 or more; compiled out (not skipped) otherwise,
// since ctest reports a run with any GTEST_SKIP as skipped and so would hide a
// failure of the variant's other tests.
#if ESLAM_MATCHER_CACHE_SIZE >= 1024
TEST(BriefMatcherRtl, Cycles1024x1024) {
  Harness h(41);
  std::mt19937 rng(41);
  const auto map = random_set(1024, rng);
  h.load(map);
  const auto queries = random_set(1024, rng);
  check(h, queries, map, "1024 x 1024");
  const uint64_t cycles = h.batch_cycles();
  std::printf("Lanes %d: 1024 queries x 1024 map descriptors: %llu cycles (%.2f a query)\n",
              ESLAM_MATCHER_LANES, static_cast<unsigned long long>(cycles), cycles / 1024.0);
  // One word of Lanes descriptors per cycle, plus the pipeline fill.
  EXPECT_LE(cycles, 1024u * (1024 / ESLAM_MATCHER_LANES) + 16);
}
#endif

}  // namespace
