// The matcher's guided mode (match/guided_matcher.h, docs/spec.md 9.1): the
// candidate test (level range, square window around the level-0 position, no
// wrap at the edge, inclusive bounds), the result over the candidates (lowest
// index on ties, second distance, none / one candidate), the map checks (grid,
// cell order, levels, size), the host's sort, and cross-checks against an
// independent brute force and against the brute-force mode.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/tables.h"
#include "feature/pyramid.h"
#include "match/brief_matcher.h"
#include "match/guided_matcher.h"
#include "support/matching.h"
#include "support/errors.h"

namespace eslam {
namespace {

using ::testing::HasSubstr;
using test::error_of;

// ------------------------------------------------------------------ helpers

using test::flip_distinct_bits;
using test::random_descriptor;
using test::same;

// `base` with its first `bits` bits inverted: at distance exactly `bits`.
Descriptor at_distance(const Descriptor& base, int bits) {
  Descriptor d = base;
  for (int i = 0; i < bits; ++i) d[i / 8] ^= static_cast<uint8_t>(1u << (i % 8));
  return d;
}

const Descriptor kZero{};

GuidedEntry entry(int u, int v, const Descriptor& d = kZero, int lo = 0, int hi = 3) {
  GuidedEntry e;
  e.descriptor = d;
  e.u = static_cast<uint16_t>(u);
  e.v = static_cast<uint16_t>(v);
  e.level_lo = static_cast<uint8_t>(lo);
  e.level_hi = static_cast<uint8_t>(hi);
  return e;
}

GuidedQuery query(int x, int y, int level = 0, const Descriptor& d = kZero) {
  GuidedQuery q;
  q.x = static_cast<uint16_t>(x);
  q.y = static_cast<uint16_t>(y);
  q.level = static_cast<uint8_t>(level);
  q.descriptor = d;
  return q;
}

// Radii per level; the default grid covers 640x480 with 32-pixel cells.
GuidedConfig config(std::array<uint8_t, 4> radius, GuidedGrid grid = {}) {
  GuidedConfig c;
  c.radius = radius;
  c.grid = grid;
  return c;
}

GuidedConfig same_radius(int r, GuidedGrid grid = {}) {
  const auto b = static_cast<uint8_t>(r);
  return config({b, b, b, b}, grid);
}

MatchResult one(const GuidedQuery& q, const std::vector<GuidedEntry>& map, const GuidedConfig& c) {
  const std::vector<MatchResult> r = match_guided({q}, map, c);
  EXPECT_EQ(r.size(), 1u);
  return r.empty() ? MatchResult{} : r[0];
}

const MatchResult kNone{kNoIndex, kNoDistance, kNoDistance};

// Is `e` a candidate of `q` under `c`? (true/false for a single entry map).
bool is_candidate(const GuidedQuery& q, const GuidedEntry& e, const GuidedConfig& c) {
  return one(q, {e}, c).best_index == 0u;
}

// ------------------------------------------------- independent brute force
// Written from the spec's text, not from the model: floor(6 i / 5) per level,
// the window as dx^2 <= R^2 in 64-bit, distances bit by bit, and the result by
// sorting (distance, index) pairs.

int ref_level0(int i, int level) {
  for (int l = 0; l < level; ++l) i = (6 * i) / 5;
  return i;
}

bool ref_candidate(const GuidedQuery& q, const GuidedEntry& e, const GuidedConfig& c) {
  if (!(e.level_lo <= q.level && q.level <= e.level_hi)) return false;
  const int64_t dx = int64_t{ref_level0(q.x, q.level)} - int64_t{e.u};
  const int64_t dy = int64_t{ref_level0(q.y, q.level)} - int64_t{e.v};
  const int64_t r = c.radius[q.level];
  return dx * dx <= r * r && dy * dy <= r * r;
}

int naive_distance(const Descriptor& a, const Descriptor& b) {
  int d = 0;
  for (int i = 0; i < 256; ++i) d += ((a[i / 8] >> (i % 8)) & 1) != ((b[i / 8] >> (i % 8)) & 1);
  return d;
}

MatchResult ref_match(const GuidedQuery& q, const std::vector<GuidedEntry>& map,
                      const GuidedConfig& c) {
  std::vector<std::pair<int, uint32_t>> all;
  for (size_t j = 0; j < map.size(); ++j)
    if (ref_candidate(q, map[j], c))
      all.emplace_back(naive_distance(q.descriptor, map[j].descriptor), static_cast<uint32_t>(j));
  std::sort(all.begin(), all.end());
  MatchResult r = kNone;
  if (!all.empty()) {
    r.best_index = all[0].second;
    r.best_distance = static_cast<uint16_t>(all[0].first);
  }
  if (all.size() >= 2) r.second_distance = static_cast<uint16_t>(all[1].first);
  return r;
}

bool same_entry(const GuidedEntry& a, const GuidedEntry& b) {
  return a.descriptor == b.descriptor && a.u == b.u && a.v == b.v && a.level_lo == b.level_lo &&
         a.level_hi == b.level_hi;
}

// Random entries over 640x480 (default grid) in random order, descriptors
// near a few centres so that ties and close seconds happen; level ranges random.
std::vector<GuidedEntry> random_entries(size_t n, const std::vector<Descriptor>& centres,
                                        std::mt19937_64& rng) {
  std::vector<GuidedEntry> out;
  for (size_t k = 0; k < n; ++k) {
    const int lo = static_cast<int>(rng() % 4);
    const int hi = lo + static_cast<int>(rng() % (4 - lo));
    const Descriptor& c = centres[rng() % centres.size()];
    out.push_back(entry(static_cast<int>(rng() % 640), static_cast<int>(rng() % 480),
                        flip_distinct_bits(c, static_cast<int>(rng() % 5), rng), lo, hi));
  }
  return out;
}

// Random queries whose level-0 position is inside 640x480.
std::vector<GuidedQuery> random_queries(size_t n, const std::vector<Descriptor>& centres,
                                        std::mt19937_64& rng) {
  std::vector<GuidedQuery> out;
  for (size_t k = 0; k < n; ++k) {
    const int level = static_cast<int>(rng() % 4);
    int w = 640, h = 480;
    for (int l = 0; l < level; ++l) w = next_level_extent(w), h = next_level_extent(h);
    const Descriptor& c = centres[rng() % centres.size()];
    out.push_back(query(static_cast<int>(rng() % w), static_cast<int>(rng() % h), level,
                        flip_distinct_bits(c, static_cast<int>(rng() % 5), rng)));
  }
  return out;
}

std::vector<Descriptor> random_centres(size_t n, std::mt19937_64& rng) {
  std::vector<Descriptor> out;
  for (size_t k = 0; k < n; ++k) out.push_back(random_descriptor(rng));
  return out;
}

// ------------------------------------------------------- queries and cells

TEST(GuidedQuery, CopiesTheFeatureRecord) {
  Feature f;
  f.level = 2;
  f.x = 300;
  f.y = 41;
  f.score = 99;
  f.descriptor = at_distance(kZero, 77);
  const GuidedQuery q = guided_query(f);
  EXPECT_EQ(q.x, 300);
  EXPECT_EQ(q.y, 41);
  EXPECT_EQ(q.level, 2);
  EXPECT_EQ(q.descriptor, f.descriptor);
}

TEST(GuidedQuery, RefusesWhatIsNoFeatureRecord) {
  Feature f;
  f.level = 4;
  EXPECT_THAT(error_of([&] { guided_query(f); }), HasSubstr("level 4"));
  f.level = 0;
  f.x = -1;
  EXPECT_THAT(error_of([&] { guided_query(f); }), HasSubstr("(-1, 0)"));
  f.x = 65536;
  EXPECT_THAT(error_of([&] { guided_query(f); }), HasSubstr("65536"));
  f.x = 65535;
  f.y = 65535;
  EXPECT_EQ(error_of([&] { guided_query(f); }), "");
}

TEST(GuidedCell, RowMajorOverCells) {
  const GuidedGrid g;  // 32-pixel cells, 20 x 15
  EXPECT_EQ(guided_cell(entry(0, 0), g), 0);
  EXPECT_EQ(guided_cell(entry(31, 31), g), 0);
  EXPECT_EQ(guided_cell(entry(32, 31), g), 1);
  EXPECT_EQ(guided_cell(entry(31, 32), g), 20);
  EXPECT_EQ(guided_cell(entry(70, 40), g), 22);
  EXPECT_EQ(guided_cell(entry(639, 479), g), 14 * 20 + 19);
  EXPECT_EQ(guided_cell(entry(70, 40), GuidedGrid{3, 100, 20}), 5 * 100 + 8);
}

// ------------------------------------------------------------- candidates

TEST(GuidedMatch, EmptyMapAndNoQueries) {
  const std::vector<MatchResult> r = match_guided({query(10, 10), query(0, 0, 3)}, {}, same_radius(255));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(same(r[0], kNone));
  EXPECT_TRUE(same(r[1], kNone));
  EXPECT_TRUE(match_guided({}, {entry(1, 1)}, same_radius(5)).empty());
  EXPECT_EQ(kNoIndex, 0xFFFFFFFFu);
  EXPECT_EQ(kNoDistance, 0xFFFF);
}

TEST(GuidedMatch, NoCandidateGivesNone) {
  // Entries all around (300, 200) but each one pixel outside the radius-10 window.
  const std::vector<GuidedEntry> map = {entry(289, 200), entry(311, 190), entry(300, 211),
                                        entry(300, 450), entry(600, 200)};
  const auto sorted = sort_guided_map(map, GuidedGrid{}).entries;
  EXPECT_TRUE(same(one(query(300, 200), sorted, same_radius(10)), kNone));
  // R = 0: only the exact pixel is a candidate.
  EXPECT_TRUE(same(one(query(300, 201), {entry(300, 200)}, same_radius(0)), kNone));
  EXPECT_TRUE(same(one(query(300, 200), {entry(300, 200)}, same_radius(0)), (MatchResult{0, 0, kNoDistance})));
}

TEST(GuidedMatch, OneCandidateHasNoSecond) {
  // Index 1 is the only candidate; the far entries are nearer in descriptor.
  const std::vector<GuidedEntry> map = {entry(10, 10, kZero), entry(100, 100, at_distance(kZero, 30)),
                                        entry(600, 450, kZero)};
  EXPECT_TRUE(same(one(query(104, 97), map, same_radius(8)), (MatchResult{1, 30, kNoDistance})));
  // 256 is a distance like any other.
  Descriptor ones;
  ones.fill(0xFF);
  EXPECT_TRUE(same(one(query(100, 100), {entry(100, 100, ones)}, same_radius(0)),
                   (MatchResult{0, 256, kNoDistance})));
}

TEST(GuidedMatch, WindowAtTheImageEdgeDoesNotWrap) {
  ASSERT_EQ(level0_index(400, 3), 691);  // 400 -> 480 -> 576 -> 691
  struct Case {
    GuidedQuery q;
    GuidedEntry e;
    int radius;
    bool candidate;
  };
  const Case cases[] = {
      // Query at X = 3 with R = 5: the window is -2..8, entries at u = 0 are in
      // (an unsigned X - R would wrap to a huge bound and drop them).
      {query(3, 3), entry(0, 0), 5, true},
      {query(0, 0), entry(0, 0), 5, true},
      {query(0, 0), entry(5, 5), 5, true},
      {query(0, 0), entry(6, 0), 5, false},
      {query(0, 0), entry(0, 6), 5, false},
      {query(3, 100), entry(0, 100), 5, true},
      {query(100, 3), entry(100, 0), 5, true},
      // R = 255 at the corner: far entries stay out (no modular distance).
      {query(0, 0), entry(255, 255), 255, true},
      {query(0, 0), entry(256, 0), 255, false},
      {query(0, 0), entry(639, 479), 255, false},
      {query(639, 479), entry(0, 0), 255, false},
      // Entries at the right and bottom edge of the grid.
      {query(635, 476), entry(639, 479), 5, true},
      // Query far beyond the grid (a level-3 position above 640, see the
      // ASSERT above): compared by value.
      {query(400, 0, 3), entry(639, 0), 255, true},
      {query(400, 0, 3), entry(436, 0), 255, true},   // 691 - 436 = 255
      {query(400, 0, 3), entry(435, 0), 255, false},  // 256
  };
  for (const Case& k : cases)
    EXPECT_EQ(is_candidate(k.q, k.e, same_radius(k.radius)), k.candidate)
        << "query (" << k.q.x << ", " << k.q.y << ") at level " << int{k.q.level} << ", entry ("
        << k.e.u << ", " << k.e.v << "), R " << k.radius;
}

TEST(GuidedMatch, WindowBoundaryIsInclusiveOnEachAxis) {
  const int r = 7;
  const GuidedConfig c = same_radius(r);
  const int x = 320, y = 240;
  for (int s : {-1, 1}) {
    SCOPED_TRACE(s);
    EXPECT_TRUE(is_candidate(query(x, y), entry(x + s * r, y), c));
    EXPECT_FALSE(is_candidate(query(x, y), entry(x + s * (r + 1), y), c));
    EXPECT_TRUE(is_candidate(query(x, y), entry(x, y + s * r), c));
    EXPECT_FALSE(is_candidate(query(x, y), entry(x, y + s * (r + 1)), c));
    // The window is a square: the corner is in, one past it on either axis is out.
    EXPECT_TRUE(is_candidate(query(x, y), entry(x + s * r, y - s * r), c));
    EXPECT_FALSE(is_candidate(query(x, y), entry(x + s * r, y - s * (r + 1)), c));
    EXPECT_FALSE(is_candidate(query(x, y), entry(x + s * (r + 1), y - s * r), c));
  }
}

TEST(GuidedMatch, EveryLevelUsesItsRadiusAtItsLevel0Position) {
  // Level 3 at x = 100 is level-0 column 100 -> 120 -> 144 -> 172; y = 60 is 60 -> 72 -> 86 -> 103.
  ASSERT_EQ(level0_index(100, 3), 172);
  ASSERT_EQ(level0_index(60, 3), 103);
  const std::array<uint8_t, 4> radius = {2, 5, 9, 14};
  const GuidedConfig c = config(radius);
  for (int l = 0; l < 4; ++l) {
    SCOPED_TRACE(::testing::Message() << "level " << l);
    const int X = ref_level0(100, l), Y = ref_level0(60, l), R = radius[l];
    const GuidedQuery q = query(100, 60, l);
    EXPECT_TRUE(is_candidate(q, entry(X + R, Y, kZero, l, l), c));
    EXPECT_FALSE(is_candidate(q, entry(X + R + 1, Y, kZero, l, l), c));
    EXPECT_TRUE(is_candidate(q, entry(X - R, Y - R, kZero, l, l), c));
    EXPECT_FALSE(is_candidate(q, entry(X - R - 1, Y, kZero, l, l), c));
    EXPECT_TRUE(is_candidate(q, entry(X, Y + R, kZero, l, l), c));
    EXPECT_FALSE(is_candidate(q, entry(X, Y + R + 1, kZero, l, l), c));
    EXPECT_FALSE(is_candidate(q, entry(X, Y - R - 1, kZero, l, l), c));
  }
  // The level's own (x, y) is not its level-0 position.
  EXPECT_FALSE(is_candidate(query(100, 60, 3), entry(100, 60), c));
  EXPECT_TRUE(is_candidate(query(100, 60, 3), entry(172, 103), c));
  EXPECT_TRUE(is_candidate(query(100, 60, 1), entry(120, 72), c));
}

TEST(GuidedMatch, LevelRangeIsInclusive) {
  const GuidedConfig c = same_radius(3);
  for (int lo = 0; lo < 4; ++lo)
    for (int hi = lo; hi < 4; ++hi)
      for (int l = 0; l < 4; ++l) {
        // Same level-0 position (0, 0) at every level.
        EXPECT_EQ(is_candidate(query(0, 0, l), entry(0, 0, kZero, lo, hi), c), lo <= l && l <= hi)
            << "range " << lo << ".." << hi << ", query level " << l;
      }
}

// -------------------------------------------------------------- the result

TEST(GuidedMatch, BestAndSecondOverCandidatesOnly) {
  // Non-candidates (out of the window, or of the level range) nearer in descriptor are ignored.
  const std::vector<GuidedEntry> map = {
      entry(50, 50, kZero),                         // cell 21, out of the window
      entry(100, 100, at_distance(kZero, 20)),      // candidate
      entry(101, 100, kZero, 2, 3),                 // level range excludes level 0
      entry(102, 103, at_distance(kZero, 9)),       // candidate, best
      entry(103, 99, at_distance(kZero, 14)),       // candidate, second
  };
  ASSERT_EQ(guided_map_error(map, GuidedGrid{}), "");
  EXPECT_TRUE(same(one(query(100, 100), map, same_radius(4)), (MatchResult{3, 9, 14})));
}

TEST(GuidedMatch, TieGoesToTheLowerIndexWhereverItIs) {
  // Entries 1 and 3 at distance 6: 1 wins although 3 is at the query's pixel
  // and 1 at the window's corner, in an earlier cell.
  const std::vector<GuidedEntry> map = {
      entry(0, 0, at_distance(kZero, 50)),
      entry(90, 90, at_distance(kZero, 6)),
      entry(96, 96, at_distance(kZero, 40)),
      entry(100, 100, at_distance(kZero, 6)),
  };
  ASSERT_EQ(guided_map_error(map, GuidedGrid{}), "");
  EXPECT_TRUE(same(one(query(100, 100), map, same_radius(10)), (MatchResult{1, 6, 6})));
  // Three tied in one cell: the first of them.
  const std::vector<GuidedEntry> cell = {entry(40, 40, at_distance(kZero, 8)),
                                         entry(41, 40, at_distance(kZero, 3)),
                                         entry(42, 40, at_distance(kZero, 3)),
                                         entry(43, 40, at_distance(kZero, 3))};
  EXPECT_TRUE(same(one(query(40, 40), cell, same_radius(5)), (MatchResult{1, 3, 3})));
}

TEST(GuidedMatch, MinimumReachedTwiceGivesSecondEqualToBest) {
  const std::vector<GuidedEntry> map = {entry(10, 10, at_distance(kZero, 12)),
                                        entry(12, 10, at_distance(kZero, 4)),
                                        entry(10, 12, at_distance(kZero, 30)),
                                        entry(11, 11, at_distance(kZero, 4))};
  EXPECT_TRUE(same(one(query(10, 10), map, same_radius(3)), (MatchResult{1, 4, 4})));
  // Only the second copy in the window: then the second is the next distance.
  EXPECT_TRUE(same(one(query(10, 12), map, same_radius(1)), (MatchResult{3, 4, 30})));
  EXPECT_TRUE(same(one(query(10, 12), map, same_radius(1)), ref_match(query(10, 12), map, same_radius(1))));
}

TEST(GuidedMatch, PermutingInsideCellsKeepsDistancesAndPicksLowestTiedIndex) {
  std::mt19937_64 rng(91);
  const std::vector<Descriptor> centres = random_centres(2, rng);
  // 12 cells of 32 pixels around (160, 128), 8 entries each, descriptors close
  // to two centres (distances 0..2: many ties).
  std::vector<GuidedEntry> map;
  for (int cy = 3; cy < 6; ++cy)
    for (int cx = 4; cx < 8; ++cx)
      for (int k = 0; k < 8; ++k)
        map.push_back(entry(cx * 32 + static_cast<int>(rng() % 32), cy * 32 + static_cast<int>(rng() % 32),
                            flip_distinct_bits(centres[rng() % 2], static_cast<int>(rng() % 3), rng),
                            0, static_cast<int>(rng() % 4)));
  std::vector<GuidedQuery> queries;
  for (int k = 0; k < 200; ++k)
    queries.push_back(query(110 + static_cast<int>(rng() % 150), 80 + static_cast<int>(rng() % 120),
                            static_cast<int>(rng() % 2),
                            flip_distinct_bits(centres[rng() % 2], static_cast<int>(rng() % 3), rng)));
  const GuidedConfig c = config({20, 30, 40, 50});
  ASSERT_EQ(guided_map_error(map, c.grid), "");
  const std::vector<MatchResult> base = match_guided(queries, map, c);
  int ties = 0, matched = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    ASSERT_TRUE(same(base[i], ref_match(queries[i], map, c))) << "query " << i;
    ties += base[i].best_index != kNoIndex && base[i].second_distance == base[i].best_distance;
    matched += base[i].best_index != kNoIndex;
  }
  EXPECT_GT(ties, 20);  // the case this test is about
  EXPECT_GT(matched, 150);
  for (int trial = 0; trial < 10; ++trial) {
    // perm[k] = index in `map` of permuted entry k; shuffled within each run of 8 (one cell).
    std::vector<int> perm(map.size());
    for (size_t k = 0; k < perm.size(); ++k) perm[k] = static_cast<int>(k);
    for (size_t b = 0; b < perm.size(); b += 8) std::shuffle(perm.begin() + b, perm.begin() + b + 8, rng);
    std::vector<GuidedEntry> shuffled;
    for (int p : perm) shuffled.push_back(map[p]);
    ASSERT_EQ(guided_map_error(shuffled, c.grid), "");
    const std::vector<MatchResult> r = match_guided(queries, shuffled, c);
    for (size_t i = 0; i < queries.size(); ++i) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " query " << i);
      ASSERT_EQ(r[i].best_distance, base[i].best_distance);
      ASSERT_EQ(r[i].second_distance, base[i].second_distance);
      ASSERT_TRUE(same(r[i], ref_match(queries[i], shuffled, c)));
      if (base[i].best_index == kNoIndex) continue;
      // The permuted best is a candidate at the best distance, and the lowest
      // permuted index among those.
      const GuidedEntry& e = map[perm[r[i].best_index]];
      ASSERT_TRUE(ref_candidate(queries[i], e, c));
      ASSERT_EQ(naive_distance(queries[i].descriptor, e.descriptor), r[i].best_distance);
      if (base[i].second_distance != base[i].best_distance) {
        ASSERT_EQ(perm[r[i].best_index], int(base[i].best_index));
      }
    }
  }
}

TEST(GuidedMatch, RandomFramesMatchTheIndependentBruteForce) {
  std::mt19937_64 rng(92);
  for (int frame = 0; frame < 4; ++frame) {
    const std::vector<Descriptor> centres = random_centres(6, rng);
    const GuidedMap map = sort_guided_map(random_entries(1000, centres, rng), GuidedGrid{});
    const std::vector<GuidedQuery> queries = random_queries(500, centres, rng);
    const GuidedConfig c = config({15, 18, 22, 26});
    const std::vector<MatchResult> r = match_guided(queries, map.entries, c);
    ASSERT_EQ(r.size(), queries.size());
    int matched = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      ASSERT_TRUE(same(r[i], ref_match(queries[i], map.entries, c))) << "frame " << frame << " query " << i;
      matched += r[i].best_index != kNoIndex;
    }
    EXPECT_GT(matched, 100);
    EXPECT_LT(matched, 500);
  }
}

TEST(GuidedMatch, AllAdmittingEqualsTheBruteForceMode) {
  // Every position in 0..255, every radius 255, every level range 0..3: every
  // entry is a candidate of every query, so guided == match_descriptors.
  std::mt19937_64 rng(93);
  std::vector<GuidedEntry> entries;
  for (int k = 0; k < tables::kMatchCacheSize; ++k)
    entries.push_back(entry(static_cast<int>(rng() % 256), static_cast<int>(rng() % 256), random_descriptor(rng)));
  for (int k = 0; k < 40; ++k) entries[rng() % entries.size()].descriptor = entries[k].descriptor;  // ties
  const GuidedGrid grid{3, 32, 32};
  const GuidedMap map = sort_guided_map(entries, grid);
  std::vector<GuidedQuery> queries;
  std::vector<Descriptor> qd, md;
  ASSERT_LE(level0_index(147, 3), 255);
  for (int k = 0; k < 300; ++k) {
    Descriptor d = k % 3 == 0 ? flip_distinct_bits(entries[rng() % entries.size()].descriptor, static_cast<int>(rng() % 20), rng)
                              : random_descriptor(rng);
    queries.push_back(query(static_cast<int>(rng() % 148), static_cast<int>(rng() % 148),
                            static_cast<int>(rng() % 4), d));
    qd.push_back(d);
  }
  for (const GuidedEntry& e : map.entries) md.push_back(e.descriptor);
  const std::vector<MatchResult> guided = match_guided(queries, map.entries, same_radius(255, grid));
  const std::vector<MatchResult> brute = match_descriptors(qd, md);
  ASSERT_EQ(guided.size(), brute.size());
  for (size_t i = 0; i < guided.size(); ++i) ASSERT_TRUE(same(guided[i], brute[i])) << "query " << i;
}

TEST(GuidedMatch, ResultsDoNotDependOnTheGrid) {
  // Entries in the first 8 columns sorted by row are in cell order for every
  // grid below: the same map, the same results.
  std::mt19937_64 rng(94);
  const std::vector<Descriptor> centres = random_centres(3, rng);
  std::vector<GuidedEntry> map;
  for (int k = 0; k < 300; ++k)
    map.push_back(entry(static_cast<int>(rng() % 8), static_cast<int>(rng() % 480),
                        flip_distinct_bits(centres[rng() % 3], static_cast<int>(rng() % 4), rng)));
  std::stable_sort(map.begin(), map.end(), [](const GuidedEntry& a, const GuidedEntry& b) { return a.v < b.v; });
  std::vector<GuidedQuery> queries;
  for (int k = 0; k < 200; ++k)
    queries.push_back(query(static_cast<int>(rng() % 30), static_cast<int>(rng() % 300),
                            static_cast<int>(rng() % 4), flip_distinct_bits(centres[rng() % 3], static_cast<int>(rng() % 4), rng)));
  const std::array<uint8_t, 4> radius = {6, 9, 12, 20};
  const std::vector<MatchResult> want = match_guided(queries, map, config(radius, GuidedGrid{5, 20, 15}));
  for (const GuidedGrid& g : {GuidedGrid{3, 1, 60}, GuidedGrid{3, 16, 60}, GuidedGrid{4, 34, 30},
                              GuidedGrid{6, 10, 8}, GuidedGrid{7, 255, 4}, GuidedGrid{7, 1, 4}}) {
    SCOPED_TRACE(::testing::Message() << "cell_shift " << g.cell_shift << ", " << g.cells_x << " x " << g.cells_y);
    ASSERT_EQ(guided_map_error(map, g), "");
    const std::vector<MatchResult> r = match_guided(queries, map, config(radius, g));
    for (size_t i = 0; i < queries.size(); ++i) ASSERT_TRUE(same(r[i], want[i])) << "query " << i;
  }
}

TEST(GuidedMatch, QueryLevelAboveThreeThrows) {
  const std::vector<GuidedEntry> map = {entry(5, 5)};
  EXPECT_THAT(error_of([&] { match_guided({query(5, 5, 0), query(5, 5, 4)}, map, same_radius(9)); }),
              HasSubstr("query 1 has level 4"));
  EXPECT_THAT(error_of([&] { match_guided({query(5, 5, 255)}, {}, same_radius(9)); }), HasSubstr("level 255"));
  EXPECT_EQ(error_of([&] { match_guided({query(5, 5, 3)}, map, same_radius(9)); }), "");
}

// ----------------------------------------------------------- refused maps

TEST(GuidedMap, CacheSizeEntriesAcceptedOneMoreRefused) {
  std::vector<GuidedEntry> map(tables::kMatchCacheSize, entry(33, 33, at_distance(kZero, 2)));
  map.back().descriptor = kZero;
  EXPECT_EQ(guided_map_error(map, GuidedGrid{}), "");
  EXPECT_TRUE(same(one(query(33, 33), map, same_radius(0)),
                   (MatchResult{static_cast<uint32_t>(tables::kMatchCacheSize - 1), 0, 2})));
  map.push_back(entry(33, 33));
  const std::string err = guided_map_error(map, GuidedGrid{});
  EXPECT_THAT(err, HasSubstr("1025 entries"));
  EXPECT_THAT(err, HasSubstr("MATCH_CACHE_SIZE = 1024"));
  EXPECT_EQ(error_of([&] { match_guided({query(33, 33)}, map, same_radius(0)); }), err);
}

TEST(GuidedMap, OutOfCellOrderRefusedNamingTheEntry) {
  // Cells 0, 0, 21, 21, 3: entry 4 is out of order; any order inside a cell is fine.
  std::vector<GuidedEntry> map = {entry(5, 5), entry(1, 1), entry(40, 40), entry(32, 32), entry(100, 0)};
  const std::string err = guided_map_error(map, GuidedGrid{});
  EXPECT_THAT(err, HasSubstr("entry 4"));
  EXPECT_THAT(err, HasSubstr("cell 3 after cell 21"));
  EXPECT_THAT(err, HasSubstr("sorted by cell"));
  EXPECT_EQ(error_of([&] { match_guided({query(0, 0)}, map, same_radius(3)); }), err);
  map.pop_back();
  EXPECT_EQ(guided_map_error(map, GuidedGrid{}), "");
  // The row above: cell 20 (u 0, v 32) before cell 1 (u 32, v 0) is out of order.
  EXPECT_THAT(guided_map_error({entry(0, 32), entry(32, 0)}, GuidedGrid{}), HasSubstr("entry 1"));
  EXPECT_EQ(guided_map_error({entry(32, 0), entry(0, 32)}, GuidedGrid{}), "");
}

TEST(GuidedMap, GridLimitsRefused) {
  const std::vector<GuidedEntry> none;
  auto err = [&](GuidedGrid g) { return guided_map_error(none, g); };
  EXPECT_THAT(err({2, 20, 15}), HasSubstr("cell_shift 2"));
  EXPECT_EQ(err({3, 20, 15}), "");
  EXPECT_EQ(err({7, 20, 15}), "");
  EXPECT_THAT(err({8, 20, 15}), HasSubstr("cell_shift 8"));
  EXPECT_THAT(err({5, 0, 15}), HasSubstr("cells_x 0"));
  EXPECT_THAT(err({5, 256, 1}), HasSubstr("cells_x 256"));
  EXPECT_EQ(err({5, 255, 4}), "");
  EXPECT_THAT(err({5, 20, 0}), HasSubstr("cells_y 0"));
  EXPECT_THAT(err({5, 1, 256}), HasSubstr("cells_y 256"));
  EXPECT_EQ(err({5, 4, 255}), "");
  EXPECT_EQ(err({5, 1, 1}), "");
  EXPECT_EQ(err({5, 32, 32}), "");  // 1024 cells, MATCH_MAX_CELLS
  EXPECT_THAT(err({5, 32, 33}), HasSubstr("1056 cells exceeds MATCH_MAX_CELLS = 1024"));
  EXPECT_THAT(err({5, 255, 5}), HasSubstr("MATCH_MAX_CELLS"));
  // match_guided and sort_guided_map refuse them too, even for an empty map.
  EXPECT_THAT(error_of([&] { match_guided({}, {}, same_radius(1, {8, 20, 15})); }), HasSubstr("cell_shift 8"));
  EXPECT_THAT(error_of([&] { sort_guided_map({}, {5, 32, 33}); }), HasSubstr("MATCH_MAX_CELLS"));
}

TEST(GuidedMap, EntryOutsideTheGridRefused) {
  const GuidedGrid g;  // 640 x 480
  EXPECT_EQ(guided_map_error({entry(0, 0), entry(639, 0)}, g), "");
  std::string err = guided_map_error({entry(0, 0), entry(640, 0)}, g);
  EXPECT_THAT(err, HasSubstr("entry 1"));
  EXPECT_THAT(err, HasSubstr("(640, 0)"));
  EXPECT_THAT(err, HasSubstr("u >> 5 = 20"));
  EXPECT_EQ(guided_map_error({entry(0, 479)}, g), "");
  err = guided_map_error({entry(0, 480)}, g);
  EXPECT_THAT(err, HasSubstr("entry 0"));
  EXPECT_THAT(err, HasSubstr("v >> 5 = 15"));
  EXPECT_THAT(guided_map_error({entry(65535, 65535)}, g), HasSubstr("outside"));
  EXPECT_THAT(error_of([&] { sort_guided_map({entry(1, 1), entry(2, 2), entry(700, 2)}, g); }),
              HasSubstr("entry 2"));
}

TEST(GuidedMap, BadLevelRangeRefused) {
  const GuidedGrid g;
  std::string err = guided_map_error({entry(0, 0), entry(0, 0), entry(0, 0, kZero, 2, 1)}, g);
  EXPECT_THAT(err, HasSubstr("entry 2"));
  EXPECT_THAT(err, HasSubstr("level_lo 2 > level_hi 1"));
  err = guided_map_error({entry(0, 0, kZero, 0, 4)}, g);
  EXPECT_THAT(err, HasSubstr("entry 0"));
  EXPECT_THAT(err, HasSubstr("level_hi 4 > 3"));
  EXPECT_THAT(guided_map_error({entry(0, 0, kZero, 4, 4)}, g), HasSubstr("level_hi 4"));
  EXPECT_EQ(guided_map_error({entry(0, 0, kZero, 3, 3), entry(0, 0, kZero, 0, 0), entry(0, 0, kZero, 1, 3)}, g), "");
  EXPECT_THAT(error_of([&] { match_guided({}, {entry(0, 0, kZero, 3, 2)}, same_radius(1)); }),
              HasSubstr("level_lo 3 > level_hi 2"));
}

// ------------------------------------------------------------ the host sort

TEST(GuidedSort, StableByCellWithSource) {
  const GuidedGrid g;
  const std::vector<GuidedEntry> in = {entry(600, 400, at_distance(kZero, 1)), entry(5, 5, at_distance(kZero, 2)),
                                       entry(40, 0, at_distance(kZero, 3)), entry(1, 1, at_distance(kZero, 4)),
                                       entry(0, 33, at_distance(kZero, 5)), entry(31, 31, at_distance(kZero, 6))};
  const GuidedMap m = sort_guided_map(in, g);
  // Cells: 12*20+18 = 258, 0, 1, 0, 20, 0 -> 1, 3, 5 (cell 0, caller order), 2, 4, 0.
  EXPECT_EQ(m.source, (std::vector<int>{1, 3, 5, 2, 4, 0}));
  ASSERT_EQ(m.entries.size(), in.size());
  for (size_t k = 0; k < in.size(); ++k) EXPECT_TRUE(same_entry(m.entries[k], in[m.source[k]])) << k;
  EXPECT_EQ(guided_map_error(m.entries, g), "");
  const GuidedMap empty = sort_guided_map({}, g);
  EXPECT_TRUE(empty.entries.empty());
  EXPECT_TRUE(empty.source.empty());
}

TEST(GuidedSort, SortThenMatchEqualsTheBruteForceInAnyOrder) {
  std::mt19937_64 rng(95);
  const std::vector<Descriptor> centres = random_centres(5, rng);
  const std::vector<GuidedEntry> in = random_entries(800, centres, rng);  // random cell order
  ASSERT_NE(guided_map_error(in, GuidedGrid{}), "");
  const std::vector<GuidedQuery> queries = random_queries(600, centres, rng);
  const GuidedConfig c = config({20, 24, 28, 34});
  for (const GuidedGrid& g : {GuidedGrid{}, GuidedGrid{6, 10, 8}, GuidedGrid{7, 5, 4}}) {
    SCOPED_TRACE(::testing::Message() << "cell_shift " << g.cell_shift);
    const GuidedMap m = sort_guided_map(in, g);
    ASSERT_EQ(guided_map_error(m.entries, g), "");
    // source is a permutation, increasing within a cell (stable).
    std::vector<int> seen(m.source);
    std::sort(seen.begin(), seen.end());
    for (size_t k = 0; k < seen.size(); ++k) ASSERT_EQ(seen[k], static_cast<int>(k));
    for (size_t k = 1; k < m.source.size(); ++k)
      if (guided_cell(m.entries[k], g) == guided_cell(m.entries[k - 1], g)) {
        ASSERT_LT(m.source[k - 1], m.source[k]);
      }
    GuidedConfig cg = c;
    cg.grid = g;
    const std::vector<MatchResult> r = match_guided(queries, m.entries, cg);
    int unique = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      SCOPED_TRACE(::testing::Message() << "query " << i);
      const MatchResult want = ref_match(queries[i], in, cg);  // the caller's order
      ASSERT_EQ(r[i].best_distance, want.best_distance);
      ASSERT_EQ(r[i].second_distance, want.second_distance);
      if (want.best_index == kNoIndex) {
        ASSERT_EQ(r[i].best_index, kNoIndex);
        continue;
      }
      const GuidedEntry& e = in[m.source[r[i].best_index]];
      ASSERT_TRUE(ref_candidate(queries[i], e, cg));
      ASSERT_EQ(naive_distance(queries[i].descriptor, e.descriptor), want.best_distance);
      if (want.second_distance != want.best_distance) {
        ASSERT_EQ(m.source[r[i].best_index], static_cast<int>(want.best_index));
        ++unique;
      }
    }
    EXPECT_GT(unique, 100);
  }
}

}  // namespace
}  // namespace eslam
