// eslam_match_core against eslam::match_descriptors / match_one
// (docs/spec.md, 9): edge cases (empty map, one entry, ties, distances 0 and
// 256), map sizes that are not multiples of the lane count, random and
// near-duplicate descriptors, random valid gaps and output stalls under
// several seeds, several query batches on one map, reloads, tiled maps larger
// than the cache, and the cycle count of 1024 x 1024. The guided mode against
// eslam::match_guided (docs/spec.md 9.1): random frames with near-duplicate
// descriptors (ties), windows at and past the image edge, every level and
// level range, an empty map, refused maps, all-admitting windows equal to the
// brute-force mode, switching modes, and the cycles of a frame-like run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <random>
#include <vector>

#include "Veslam_match_core.h"
#include "feature/pyramid.h"
#include "match/brief_matcher.h"
#include "match/guided_matcher.h"
#include "sim/sim_ctrl.h"
#include "support/matching.h"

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

using eslam::test::random_descriptor;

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
    t.guided_i = 0;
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
    stream_map(map.size(), 100 * map.size() + 1000, "load",
               [&](size_t i) { set_desc(t.map_desc_i, map[i]); });
    // The load ends one cycle after the last descriptor (or at once for 0).
    sim_.tick();
    EXPECT_EQ(t.map_ready_o, 0);
  }

  // Loads a guided map (docs/spec.md 9.1) on the grid, as load() does.
  void load_guided(const std::vector<eslam::GuidedEntry>& map, const eslam::GuidedGrid& g) {
    auto& t = sim_.top();
    wait_idle();
    t.load_i = 1;
    t.guided_i = 1;
    t.cell_shift_i = static_cast<uint8_t>(g.cell_shift);
    t.cells_x_i = static_cast<uint8_t>(g.cells_x);
    t.cells_y_i = static_cast<uint8_t>(g.cells_y);
    t.map_count_i = static_cast<uint32_t>(map.size());
    sim_.tick();
    t.load_i = 0;
    t.guided_i = 0;
    stream_map(map.size(), 200 * map.size() + 4000, "guided load", [&](size_t i) {
      const eslam::GuidedEntry& e = map[i];
      set_desc(t.map_desc_i, e.descriptor);
      t.map_geom_i = uint64_t{e.u} | uint64_t{e.v} << 16 | uint64_t{e.level_lo} << 32 |
                     uint64_t{e.level_hi} << 40;
    });
    wait_idle();  // the Cell Index fills the cells after the last entry
  }

  // The map stream of load() and load_guided(): entry i on map_desc_i (and
  // map_geom_i) by put(i) while map_valid_i is high, with random gaps, until
  // the core took min(n, CacheSize); fails after `budget` cycles.
  template <typename Put>
  void stream_map(size_t n, uint64_t budget, const char* what, Put put) {
    auto& t = sim_.top();
    std::bernoulli_distribution valid(p_valid_);
    map_taken_ = 0;
    const uint64_t limit = sim_.cycle() + budget;
    bool have = false;
    while (map_taken_ < std::min(n, kCacheSize)) {
      if (!have && valid(rng_)) have = true;
      t.map_valid_i = have;
      if (have) put(map_taken_);
      const size_t before = map_taken_;
      sim_.tick();
      if (map_taken_ != before) have = false;
      ASSERT_LT(sim_.cycle(), limit) << what << " hang, seed " << seed_;
    }
    t.map_valid_i = 0;
  }

  bool map_bad() { return sim_.top().map_bad_o != 0; }

  // Runs guided queries (level-0 positions and radii from the config).
  std::vector<MatchResult> run_guided(const std::vector<eslam::GuidedQuery>& qs,
                                      const eslam::GuidedConfig& c) {
    std::vector<Query> plain_qs;
    guided_.clear();
    for (const auto& q : qs) {
      plain_qs.push_back({q.descriptor, 0, false, {}});
      guided_.push_back({static_cast<uint32_t>(eslam::level0_index(q.x, q.level)),
                         static_cast<uint32_t>(eslam::level0_index(q.y, q.level)), q.level,
                         c.radius[q.level]});
    }
    auto r = run(plain_qs);
    guided_.clear();
    return r;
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
        if (!guided_.empty()) {
          const GuidedInputs& g = guided_[q_taken_];
          t.q_x0_i = g.x0;
          t.q_y0_i = g.y0;
          t.q_level_i = g.level;
          t.q_radius_i = g.radius;
        }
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
  struct GuidedInputs {
    uint32_t x0, y0, level, radius;
  };
  std::vector<GuidedInputs> guided_;  // the queries' guided inputs, during run_guided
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

// ---------------------------------------------------------------- guided mode

using eslam::GuidedConfig;
using eslam::GuidedEntry;
using eslam::GuidedGrid;
using eslam::GuidedQuery;

// n entries at random positions inside the grid (some at its edges), random
// level ranges, descriptors drawn from `descs`; sorted by cell, as the host does.
std::vector<GuidedEntry> guided_map(size_t n, const GuidedGrid& g, const std::vector<Descriptor>& descs,
                                    std::mt19937& rng) {
  const int w = g.cells_x << g.cell_shift, h = g.cells_y << g.cell_shift;
  std::vector<GuidedEntry> e(n);
  for (auto& x : e) {
    const int edge = static_cast<int>(rng() % 10);
    x.u = static_cast<uint16_t>(edge == 0 ? 0 : edge == 1 ? w - 1 : static_cast<int>(rng() % w));
    x.v = static_cast<uint16_t>(edge == 2 ? 0 : edge == 3 ? h - 1 : static_cast<int>(rng() % h));
    x.level_lo = static_cast<uint8_t>(rng() % 4);
    x.level_hi = static_cast<uint8_t>(x.level_lo + rng() % (4 - x.level_lo));
    x.descriptor = descs[rng() % descs.size()];
  }
  return eslam::sort_guided_map(e, g).entries;
}

// Queries at random positions of their level (some past the grid), each
// near-duplicating a map entry or random.
std::vector<GuidedQuery> guided_queries(size_t n, const GuidedGrid& g,
                                        const std::vector<Descriptor>& descs, std::mt19937& rng) {
  std::vector<GuidedQuery> q(n);
  for (auto& x : q) {
    x.level = static_cast<uint8_t>(rng() % 4);
    // Level-l coordinates reaching a little past the grid at level 0.
    const int w = (g.cells_x << g.cell_shift) + 40, h = (g.cells_y << g.cell_shift) + 40;
    const int wl = (w * 5) / (5 + x.level), hl = (h * 5) / (5 + x.level);
    x.x = static_cast<uint16_t>(rng() % wl);
    x.y = static_cast<uint16_t>(rng() % hl);
    x.descriptor = flip_bits(descs[rng() % descs.size()], static_cast<int>(rng() % 6), rng);
  }
  return q;
}

void check_guided(Harness& h, const std::vector<GuidedQuery>& queries,
                  const std::vector<GuidedEntry>& map, const GuidedConfig& c, const char* what) {
  const auto want = eslam::match_guided(queries, map, c);
  const auto got = h.run_guided(queries, c);
  ASSERT_FALSE(h.map_bad()) << what;
  ASSERT_EQ(got.size(), want.size()) << what << ", seed " << h.seed();
  int bad = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    if (!(got[i] == want[i]) && ++bad <= 5)
      ADD_FAILURE() << what << ": map " << map.size() << ", query " << i << " (" << queries[i].x
                    << ", " << queries[i].y << ") level " << int(queries[i].level) << ": rtl "
                    << str(got[i]) << ", model " << str(want[i]) << ", seed " << h.seed();
  }
  EXPECT_EQ(bad, 0) << what << ", seed " << h.seed();
}

TEST(BriefMatcherRtl, GuidedRandomFramesUnderStalls) {
  const std::vector<std::pair<double, double>> stalls = {{1.0, 1.0}, {0.6, 0.7}, {0.9, 0.3}};
  const std::vector<GuidedGrid> grids = {{5, 20, 15}, {3, 40, 25}, {7, 5, 4}, {4, 3, 255}};
  for (uint32_t seed : {61u, 62u, 63u}) {
    std::printf("seed %u\n", seed);
    Harness h(seed);
    std::mt19937 rng(seed);
    int k = 0;
    for (const GuidedGrid& g : grids) {
      for (size_t n : {size_t{1}, size_t{9}, size_t{200}, kCacheSize}) {
        if (n > kCacheSize) continue;
        const auto [pv, pr] = stalls[k++ % stalls.size()];
        h.set_stalls(pv, pr);
        const auto bases = random_set(1 + rng() % 6, rng);
        const auto descs = near_duplicates(64, bases, rng);
        const auto map = guided_map(n, g, descs, rng);
        h.load_guided(map, g);
        GuidedConfig c;
        c.grid = g;
        c.radius = {static_cast<uint8_t>(rng() % 40), static_cast<uint8_t>(rng() % 60),
                    static_cast<uint8_t>(rng() % 100), static_cast<uint8_t>(rng() % 256)};
        check_guided(h, guided_queries(60, g, descs, rng), map, c, "guided random");
      }
    }
  }
}

TEST(BriefMatcherRtl, GuidedEdgesLevelsAndEmptyMap) {
  Harness h(71);
  std::mt19937 rng(71);
  const GuidedGrid g{5, 20, 15};  // 640 x 480
  GuidedConfig c;
  c.grid = g;
  c.radius = {10, 12, 14, 17};
  // Empty map: nothing anywhere.
  h.load_guided({}, g);
  const auto qs = guided_queries(20, g, random_set(4, rng), rng);
  check_guided(h, qs, {}, c, "empty guided map");
  // Entries in the four corners, every level range; queries at and just past
  // each window edge, at every level, and outside the grid.
  std::vector<GuidedEntry> map;
  const auto descs = random_set(8, rng);
  for (int u : {0, 639}) {
    for (int v : {0, 479}) {
      for (int lo = 0; lo < 4; ++lo) {
        GuidedEntry e;
        e.u = static_cast<uint16_t>(u);
        e.v = static_cast<uint16_t>(v);
        e.level_lo = static_cast<uint8_t>(lo);
        e.level_hi = static_cast<uint8_t>(3 - (lo % 2) * (3 - lo));
        e.descriptor = descs[rng() % descs.size()];
        map.push_back(e);
      }
    }
  }
  map = eslam::sort_guided_map(map, g).entries;
  h.load_guided(map, g);
  std::vector<GuidedQuery> edge;
  for (int level = 0; level < 4; ++level) {
    for (int x0 : {0, 1, 639, 650, 700, 2000}) {
      for (int d = -1; d <= 1; ++d) {
        // A level-l coordinate whose level-0 position is near x0 + R + d.
        const int target = std::max(0, x0 + (x0 < 320 ? 1 : -1) * (c.radius[level] + d));
        int xl = 0;
        while (eslam::level0_index(xl + 1, level) <= target) ++xl;
        GuidedQuery q;
        q.level = static_cast<uint8_t>(level);
        q.x = static_cast<uint16_t>(xl);
        q.y = static_cast<uint16_t>(rng() % 2 ? 0 : 400 * 5 / (5 + level));
        q.descriptor = descs[rng() % descs.size()];
        edge.push_back(q);
        std::swap(q.x, q.y);
        edge.push_back(q);
      }
    }
  }
  check_guided(h, edge, map, c, "edges");
}

TEST(BriefMatcherRtl, GuidedAllAdmittingEqualsBruteForce) {
  Harness h(81);
  std::mt19937 rng(81);
  const GuidedGrid g{7, 2, 2};  // 256 x 256, four cells
  GuidedConfig c;
  c.grid = g;
  c.radius = {255, 255, 255, 255};
  std::vector<GuidedEntry> entries(kCacheSize);
  for (auto& e : entries) {
    e.u = 128;
    e.v = 128;
    e.descriptor = random_descriptor(rng);
  }
  h.load_guided(entries, g);
  std::vector<GuidedQuery> qs(64);
  std::vector<Descriptor> qd;
  for (auto& q : qs) {
    q.x = static_cast<uint16_t>(rng() % 100);
    q.y = static_cast<uint16_t>(rng() % 100);
    q.level = static_cast<uint8_t>(rng() % 4);
    q.descriptor = random_descriptor(rng);
    qd.push_back(q.descriptor);
  }
  std::vector<Descriptor> md;
  for (const auto& e : entries) md.push_back(e.descriptor);
  const auto got = h.run_guided(qs, c);
  EXPECT_EQ(got, eslam::match_descriptors(qd, md));
  // Back to the brute-force mode on the same core.
  h.load(md);
  check(h, qd, md, "brute force after guided");
}

TEST(BriefMatcherRtl, GuidedRefusedMaps) {
  Harness h(91);
  std::mt19937 rng(91);
  const GuidedGrid g{5, 20, 15};
  const auto descs = random_set(4, rng);
  const auto good = guided_map(std::min<size_t>(50, kCacheSize), g, descs, rng);
  auto bad_order = good;
  std::swap(bad_order.front(), bad_order.back());
  auto outside_u = good;
  outside_u[good.size() / 2].u = 640;
  auto outside_v = good;
  outside_v.back().v = 480;
  auto levels = good;
  levels[1].level_lo = 3;
  levels[1].level_hi = 2;
  auto top = good;
  top[2].level_hi = 4;
  for (const auto* m : {&bad_order, &outside_u, &outside_v, &levels, &top}) {
    ASSERT_FALSE(eslam::guided_map_error(*m, g).empty());
    h.load_guided(*m, g);
    EXPECT_TRUE(h.map_bad()) << eslam::guided_map_error(*m, g);
    h.load_guided(good, g);
    EXPECT_FALSE(h.map_bad()) << "a good map after a refused one";
  }
}

#if ESLAM_MATCHER_CACHE_SIZE >= 1024
// A frame-like run: 1000 map points spread over a 640 x 480 view, 1000
// features, the tracker's window of 15 pixels scaled by 1.2 a level.
TEST(BriefMatcherRtl, GuidedCyclesOfAFrame) {
  Harness h(101);
  std::mt19937 rng(101);
  const GuidedGrid g{5, 20, 15};
  GuidedConfig c;
  c.grid = g;
  c.radius = {15, 18, 22, 26};
  const auto descs = random_set(1000, rng);
  auto map = guided_map(1000, g, descs, rng);
  for (auto& e : map) {
    e.level_lo = 0;
    e.level_hi = 3;
  }
  h.load_guided(map, g);
  const auto qs = guided_queries(1000, g, descs, rng);
  check_guided(h, qs, map, c, "frame");
  std::printf("Lanes %d: guided, 1000 queries x 1000 entries (640 x 480, radii 15..26): %llu "
              "cycles (%.2f a query)\n",
              ESLAM_MATCHER_LANES, static_cast<unsigned long long>(h.batch_cycles()),
              h.batch_cycles() / 1000.0);
}
#endif

}  // namespace
