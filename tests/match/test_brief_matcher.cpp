// The BRIEF Matcher golden model (match/brief_matcher.h) against a naive
// bit-by-bit reference: Hamming distance, lowest index on ties, the second
// distance, and the empty / one-entry map conventions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "match/brief_matcher.h"
#include "support/matching.h"

namespace eslam {
namespace {

Descriptor filled(uint8_t v) {
  Descriptor d;
  d.fill(v);
  return d;
}

using test::flip_distinct_bits;
using test::random_descriptor;
using test::same;

std::vector<Descriptor> random_descriptors(size_t n, uint64_t seed) {
  return test::random_descriptors<std::mt19937_64>(n, seed);
}

// Bit i is bit (i % 8) of byte i / 8; count differing bits one at a time.
int naive_distance(const Descriptor& a, const Descriptor& b) {
  int d = 0;
  for (int i = 0; i < 256; ++i) {
    const int ba = (a[i / 8] >> (i % 8)) & 1;
    const int bb = (b[i / 8] >> (i % 8)) & 1;
    d += ba != bb ? 1 : 0;
  }
  return d;
}

// Sort all (distance, index) pairs; the first is the best, the second's
// distance is the second distance.
MatchResult naive_match(const Descriptor& q, const std::vector<Descriptor>& map) {
  std::vector<std::pair<int, uint32_t>> all;
  for (size_t j = 0; j < map.size(); ++j)
    all.emplace_back(naive_distance(q, map[j]), static_cast<uint32_t>(j));
  std::sort(all.begin(), all.end());
  MatchResult r;
  r.best_index = kNoIndex;
  r.best_distance = kNoDistance;
  r.second_distance = kNoDistance;
  if (!all.empty()) {
    r.best_index = all[0].second;
    r.best_distance = static_cast<uint16_t>(all[0].first);
  }
  if (all.size() >= 2) r.second_distance = static_cast<uint16_t>(all[1].first);
  return r;
}

// ---------------------------------------------------------------- hamming

TEST(HammingDistance, EqualDescriptorsAreZero) {
  EXPECT_EQ(hamming_distance(filled(0), filled(0)), 0);
  EXPECT_EQ(hamming_distance(filled(0xFF), filled(0xFF)), 0);
  for (const Descriptor& d : random_descriptors(20, 1)) EXPECT_EQ(hamming_distance(d, d), 0);
}

TEST(HammingDistance, ComplementIs256) {
  EXPECT_EQ(hamming_distance(filled(0), filled(0xFF)), 256);
  EXPECT_EQ(hamming_distance(filled(0x55), filled(0xAA)), 256);
  for (const Descriptor& d : random_descriptors(20, 2)) {
    Descriptor c;
    for (int i = 0; i < 32; ++i) c[i] = static_cast<uint8_t>(~d[i]);
    EXPECT_EQ(hamming_distance(d, c), 256);
    EXPECT_EQ(hamming_distance(c, d), 256);
  }
}

TEST(HammingDistance, SingleBitInEveryByte) {
  for (int byte = 0; byte < 32; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      Descriptor a = filled(0);
      a[byte] = static_cast<uint8_t>(1u << bit);
      EXPECT_EQ(hamming_distance(a, filled(0)), 1) << "byte " << byte << " bit " << bit;
      EXPECT_EQ(hamming_distance(filled(0), a), 1) << "byte " << byte << " bit " << bit;
      Descriptor b = filled(0xFF);
      b[byte] = static_cast<uint8_t>(~(1u << bit));
      EXPECT_EQ(hamming_distance(b, filled(0xFF)), 1) << "byte " << byte << " bit " << bit;
      // Same bit set in both: zero; all bits of this byte: 8.
      EXPECT_EQ(hamming_distance(a, a), 0);
    }
    Descriptor full = filled(0);
    full[byte] = 0xFF;
    EXPECT_EQ(hamming_distance(full, filled(0)), 8) << "byte " << byte;
  }
}

TEST(HammingDistance, RandomPairsMatchNaiveCount) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 2000; ++k) {
    const Descriptor a = random_descriptor(rng);
    const Descriptor b =
        (k % 2 == 0) ? random_descriptor(rng) : flip_distinct_bits(a, static_cast<int>(rng() % 257), rng);
    const int want = naive_distance(a, b);
    ASSERT_EQ(hamming_distance(a, b), want) << "pair " << k;
    ASSERT_EQ(hamming_distance(b, a), want) << "pair " << k;
  }
}

TEST(HammingDistance, FlipCountIsDistance) {
  std::mt19937_64 rng(4);
  const Descriptor a = random_descriptor(rng);
  for (int flips = 0; flips <= 256; ++flips)
    EXPECT_EQ(hamming_distance(a, flip_distinct_bits(a, flips, rng)), flips);
}

// ---------------------------------------------------------------- match_one

TEST(MatchOne, EmptyMap) {
  const MatchResult r = match_one(filled(0x12), {});
  EXPECT_EQ(r.best_index, kNoIndex);
  EXPECT_EQ(r.best_distance, kNoDistance);
  EXPECT_EQ(r.second_distance, kNoDistance);
  EXPECT_EQ(kNoIndex, 0xFFFFFFFFu);
  EXPECT_EQ(kNoDistance, 0xFFFF);
}

TEST(MatchOne, OneEntryMapHasNoSecond) {
  std::mt19937_64 rng(5);
  const Descriptor q = random_descriptor(rng);
  const Descriptor m = flip_distinct_bits(q, 17, rng);
  const MatchResult r = match_one(q, {m});
  EXPECT_EQ(r.best_index, 0u);
  EXPECT_EQ(r.best_distance, 17);
  EXPECT_EQ(r.second_distance, kNoDistance);
}

TEST(MatchOne, OneEntryMapAtDistance256) {
  const MatchResult r = match_one(filled(0), {filled(0xFF)});
  EXPECT_EQ(r.best_index, 0u);
  EXPECT_EQ(r.best_distance, 256);
  EXPECT_EQ(r.second_distance, kNoDistance);
}

TEST(MatchOne, AllEqualMapTiesGoToIndexZero) {
  std::mt19937_64 rng(6);
  const Descriptor q = random_descriptor(rng);
  const Descriptor m = flip_distinct_bits(q, 40, rng);
  for (size_t n : {2u, 3u, 10u}) {
    const MatchResult r = match_one(q, std::vector<Descriptor>(n, m));
    EXPECT_EQ(r.best_index, 0u) << n;
    EXPECT_EQ(r.best_distance, 40) << n;
    EXPECT_EQ(r.second_distance, 40) << n;
  }
}

TEST(MatchOne, LowestIndexWinsWhenMinimumAtFiveAndTwo) {
  std::mt19937_64 rng(7);
  const Descriptor q = random_descriptor(rng);
  std::vector<Descriptor> map;
  for (int j = 0; j < 8; ++j) map.push_back(flip_distinct_bits(q, 100 + j, rng));  // 100..107
  map[5] = flip_distinct_bits(q, 9, rng);
  map[2] = flip_distinct_bits(q, 9, rng);
  ASSERT_NE(map[5], map[2]);
  const MatchResult r = match_one(q, map);
  EXPECT_EQ(r.best_index, 2u);
  EXPECT_EQ(r.best_distance, 9);
  EXPECT_EQ(r.second_distance, 9);
  EXPECT_TRUE(same(r, naive_match(q, map)));
}

TEST(MatchOne, SecondIsSmallestOverOtherIndices) {
  std::mt19937_64 rng(8);
  const Descriptor q = random_descriptor(rng);
  // The best comes last, the second first: order must not matter.
  const std::vector<Descriptor> map = {flip_distinct_bits(q, 12, rng), flip_distinct_bits(q, 50, rng),
                                       flip_distinct_bits(q, 30, rng), flip_distinct_bits(q, 3, rng)};
  const MatchResult r = match_one(q, map);
  EXPECT_EQ(r.best_index, 3u);
  EXPECT_EQ(r.best_distance, 3);
  EXPECT_EQ(r.second_distance, 12);
}

TEST(MatchOne, DistanceZeroAndDistance256Entries) {
  std::mt19937_64 rng(9);
  const Descriptor q = random_descriptor(rng);
  Descriptor comp;
  for (int i = 0; i < 32; ++i) comp[i] = static_cast<uint8_t>(~q[i]);

  // Exact copy at index 1 after a complement at 0.
  MatchResult r = match_one(q, {comp, q, comp});
  EXPECT_EQ(r.best_index, 1u);
  EXPECT_EQ(r.best_distance, 0);
  EXPECT_EQ(r.second_distance, 256);

  // Only complements: 256 is a real distance, not "none".
  r = match_one(q, {comp, comp});
  EXPECT_EQ(r.best_index, 0u);
  EXPECT_EQ(r.best_distance, 256);
  EXPECT_EQ(r.second_distance, 256);

  // Two exact copies.
  r = match_one(q, {comp, q, q});
  EXPECT_EQ(r.best_index, 1u);
  EXPECT_EQ(r.best_distance, 0);
  EXPECT_EQ(r.second_distance, 0);
}

// One random map: descriptors at random distances from the query, many near
// the query so that ties and close seconds happen.
std::vector<Descriptor> random_map(const Descriptor& q, size_t n, std::mt19937_64& rng) {
  std::vector<Descriptor> map;
  for (size_t j = 0; j < n; ++j) {
    switch (rng() % 3) {
      case 0: map.push_back(random_descriptor(rng)); break;
      case 1: map.push_back(flip_distinct_bits(q, static_cast<int>(rng() % 257), rng)); break;
      default: map.push_back(flip_distinct_bits(q, static_cast<int>(rng() % 6), rng)); break;
    }
  }
  return map;
}

TEST(MatchOne, RandomMapsMatchNaiveReference) {
  std::mt19937_64 rng(10);
  for (size_t n : {1u, 7u, 63u, 1000u}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Descriptor q = random_descriptor(rng);
      const std::vector<Descriptor> map = random_map(q, n, rng);
      ASSERT_TRUE(same(match_one(q, map), naive_match(q, map)))
          << "map size " << n << " trial " << trial;
    }
  }
}

// ---------------------------------------------------------- match_descriptors

TEST(MatchDescriptors, EmptyQueriesGiveNoResults) {
  EXPECT_TRUE(match_descriptors({}, {filled(1), filled(2)}).empty());
  EXPECT_TRUE(match_descriptors({}, {}).empty());
}

TEST(MatchDescriptors, EmptyMapGivesNoneForEveryQuery) {
  const std::vector<MatchResult> r = match_descriptors({filled(1), filled(2), filled(3)}, {});
  ASSERT_EQ(r.size(), 3u);
  for (const MatchResult& m : r) {
    EXPECT_EQ(m.best_index, kNoIndex);
    EXPECT_EQ(m.best_distance, kNoDistance);
    EXPECT_EQ(m.second_distance, kNoDistance);
  }
}

TEST(MatchDescriptors, OneEntryMap) {
  const std::vector<MatchResult> r = match_descriptors({filled(0), filled(0xFF)}, {filled(0x0F)});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(same(r[0], MatchResult{0, 128, kNoDistance}));
  EXPECT_TRUE(same(r[1], MatchResult{0, 128, kNoDistance}));
}

TEST(MatchDescriptors, TiesAndLowestIndex) {
  std::mt19937_64 rng(11);
  const Descriptor q = random_descriptor(rng);
  std::vector<Descriptor> map(8, flip_distinct_bits(q, 200, rng));
  map[5] = flip_distinct_bits(q, 1, rng);
  map[2] = flip_distinct_bits(q, 1, rng);
  const std::vector<Descriptor> all_equal(6, flip_distinct_bits(q, 77, rng));

  const std::vector<MatchResult> r = match_descriptors({q, q}, map);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(same(r[0], MatchResult{2, 1, 1}));
  EXPECT_TRUE(same(r[1], MatchResult{2, 1, 1}));

  const std::vector<MatchResult> e = match_descriptors({q}, all_equal);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(same(e[0], MatchResult{0, 77, 77}));
}

TEST(MatchDescriptors, RandomMapsMatchNaiveReferenceInQueryOrder) {
  std::mt19937_64 rng(12);
  for (size_t n : {1u, 7u, 63u, 1000u}) {
    std::vector<Descriptor> queries;
    const Descriptor centre = random_descriptor(rng);
    for (int i = 0; i < 25; ++i) queries.push_back(flip_distinct_bits(centre, static_cast<int>(rng() % 8), rng));
    queries.push_back(random_descriptor(rng));
    const std::vector<Descriptor> map = random_map(centre, n, rng);
    const std::vector<MatchResult> r = match_descriptors(queries, map);
    ASSERT_EQ(r.size(), queries.size());
    for (size_t i = 0; i < queries.size(); ++i)
      ASSERT_TRUE(same(r[i], naive_match(queries[i], map))) << "map size " << n << " query " << i;
  }
}

}  // namespace
}  // namespace eslam
