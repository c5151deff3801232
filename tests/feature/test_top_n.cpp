// Heap (feature/top_n.h): the total order ranks_before and select_top_n,
// which keeps the first n of that order whatever the input order; and
// feature/rank_order.h, which puts the device's heap-ordered records (and
// their match records) in that order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "feature/rank_order.h"
#include "feature/top_n.h"

namespace eslam {
namespace {

Candidate cand(int level, int x, int y, int32_t score, bool strong) {
  return Candidate{level, x, y, score, strong};
}

auto key(const Candidate& c) { return std::make_tuple(c.level, c.x, c.y, c.score, c.strong); }

std::string str(const Candidate& c) {
  std::ostringstream s;
  s << "{L" << c.level << " " << c.x << "," << c.y << " s" << c.score << (c.strong ? " S" : " W")
    << "}";
  return s.str();
}

void expect_same(const std::vector<Candidate>& a, const std::vector<Candidate>& b,
                 const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(key(a[i]), key(b[i])) << what << " at " << i << ": " << str(a[i]) << " vs "
                                    << str(b[i]);
}

// The order of the header, written out as a tuple comparison:
// strong first, score descending, then level, y, x ascending.
bool reference_before(const Candidate& a, const Candidate& b) {
  return std::make_tuple(!a.strong, -int64_t{a.score}, a.level, a.y, a.x) <
         std::make_tuple(!b.strong, -int64_t{b.score}, b.level, b.y, b.x);
}

std::vector<Candidate> reference_top_n(std::vector<Candidate> c, int n) {
  std::sort(c.begin(), c.end(), reference_before);
  if (static_cast<size_t>(n) < c.size()) c.resize(n);
  return c;
}

// Distinct positions, scores drawn from `score_values` values (few -> many ties).
std::vector<Candidate> random_candidates(std::mt19937_64& rng, int count, int score_values) {
  std::set<std::tuple<int, int, int>> used;
  std::vector<Candidate> out;
  std::uniform_int_distribution<int> level(0, 3), coord(18, 60), score(0, score_values - 1),
      coin(0, 1);
  while (static_cast<int>(out.size()) < count) {
    const Candidate c = cand(level(rng), coord(rng), coord(rng), score(rng) * 1000 - 3000,
                             coin(rng) == 1);
    if (used.insert({c.level, c.x, c.y}).second) out.push_back(c);
  }
  return out;
}

TEST(RanksBefore, HandPicked) {
  // Strong beats weak even with a much lower score.
  EXPECT_TRUE(ranks_before(cand(3, 50, 50, -100, true), cand(0, 18, 18, 1000000, false)));
  EXPECT_FALSE(ranks_before(cand(0, 18, 18, 1000000, false), cand(3, 50, 50, -100, true)));
  // Same strength: higher score first (negative scores too).
  EXPECT_TRUE(ranks_before(cand(3, 50, 50, 10, true), cand(0, 18, 18, 9, true)));
  EXPECT_TRUE(ranks_before(cand(3, 50, 50, -9, false), cand(0, 18, 18, -10, false)));
  EXPECT_FALSE(ranks_before(cand(0, 18, 18, 9, true), cand(3, 50, 50, 10, true)));
  // Same key: level ascending, then y, then x.
  EXPECT_TRUE(ranks_before(cand(0, 99, 99, 5, true), cand(1, 18, 18, 5, true)));
  EXPECT_FALSE(ranks_before(cand(1, 18, 18, 5, true), cand(0, 99, 99, 5, true)));
  EXPECT_TRUE(ranks_before(cand(1, 99, 20, 5, true), cand(1, 18, 21, 5, true)));  // y before x
  EXPECT_FALSE(ranks_before(cand(1, 18, 21, 5, true), cand(1, 99, 20, 5, true)));
  EXPECT_TRUE(ranks_before(cand(1, 30, 20, 5, false), cand(1, 31, 20, 5, false)));
  EXPECT_FALSE(ranks_before(cand(1, 31, 20, 5, false), cand(1, 30, 20, 5, false)));
  // Irreflexive.
  const Candidate c = cand(2, 40, 41, 7, true);
  EXPECT_FALSE(ranks_before(c, c));
  // Extreme scores do not overflow the comparison.
  EXPECT_TRUE(ranks_before(cand(0, 20, 20, INT32_MAX, true), cand(0, 20, 21, INT32_MIN, true)));
  EXPECT_FALSE(ranks_before(cand(0, 20, 21, INT32_MIN, true), cand(0, 20, 20, INT32_MAX, true)));
}

TEST(RanksBefore, AgreesWithReferenceAndIsTotal) {
  std::mt19937_64 rng(5);
  const std::vector<Candidate> c = random_candidates(rng, 400, 5);
  for (const Candidate& a : c)
    for (const Candidate& b : c) {
      ASSERT_EQ(ranks_before(a, b), reference_before(a, b)) << str(a) << " " << str(b);
      // Distinct positions are always ordered one way or the other.
      if (&a != &b) {
        ASSERT_NE(ranks_before(a, b), ranks_before(b, a)) << str(a) << " " << str(b);
      }
    }
}

TEST(SelectTopN, FirstNOfFullSort) {
  std::mt19937_64 rng(6);
  for (int score_values : {1, 2, 3, 50, 100000}) {
    const std::vector<Candidate> c = random_candidates(rng, 1500, score_values);
    for (int n : {1, 2, 10, 100, 1024, 1499, 1500}) {
      const std::vector<Candidate> got = select_top_n(c, n);
      ASSERT_EQ(got.size(), static_cast<size_t>(n));
      expect_same(got, reference_top_n(c, n),
                  "scores " + std::to_string(score_values) + " n " + std::to_string(n));
    }
  }
}

TEST(SelectTopN, IndependentOfInputOrder) {
  std::mt19937_64 rng(7);
  for (int score_values : {2, 7, 1000}) {
    std::vector<Candidate> c = random_candidates(rng, 3000, score_values);
    const std::vector<Candidate> first = select_top_n(c, 1024);
    for (int rep = 0; rep < 10; ++rep) {
      std::shuffle(c.begin(), c.end(), rng);
      expect_same(select_top_n(c, 1024), first, "shuffle " + std::to_string(rep));
    }
    // Sorted and reverse-sorted input too.
    std::sort(c.begin(), c.end(), reference_before);
    expect_same(select_top_n(c, 1024), first, "sorted");
    std::reverse(c.begin(), c.end());
    expect_same(select_top_n(c, 1024), first, "reversed");
  }
}

TEST(SelectTopN, AllTiedScores) {
  // One score, one strength: the order is (level, y, x) alone.
  std::vector<Candidate> c;
  for (int level = 3; level >= 0; --level)
    for (int y = 30; y >= 18; --y)
      for (int x = 30; x >= 18; --x) c.push_back(cand(level, x, y, 42, true));
  const std::vector<Candidate> got = select_top_n(c, 20);
  ASSERT_EQ(got.size(), 20u);
  // Level 0, row 18, x 18..30 (13), then row 19, x 18..24 (7).
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(got[i].level, 0);
    EXPECT_EQ(got[i].y, i < 13 ? 18 : 19) << i;
    EXPECT_EQ(got[i].x, i < 13 ? 18 + i : 18 + i - 13) << i;
  }
}

TEST(SelectTopN, StrongFillFirst) {
  // 5 strong with low scores, 10 weak with high scores; n = 7 keeps the 5
  // strong (score descending) and the 2 best weak.
  std::vector<Candidate> c;
  for (int i = 0; i < 5; ++i) c.push_back(cand(0, 20 + i, 20, i, true));
  for (int i = 0; i < 10; ++i) c.push_back(cand(0, 20 + i, 30, 1000 + i, false));
  const std::vector<Candidate> got = select_top_n(c, 7);
  ASSERT_EQ(got.size(), 7u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_TRUE(got[i].strong);
    EXPECT_EQ(got[i].score, 4 - i);
  }
  EXPECT_FALSE(got[5].strong);
  EXPECT_EQ(got[5].score, 1009);
  EXPECT_EQ(got[6].score, 1008);
}

TEST(SelectTopN, NLargerThanInput) {
  std::mt19937_64 rng(8);
  const std::vector<Candidate> c = random_candidates(rng, 300, 4);
  for (int n : {300, 301, 1024, 100000}) {
    const std::vector<Candidate> got = select_top_n(c, n);
    ASSERT_EQ(got.size(), 300u) << n;
    expect_same(got, reference_top_n(c, 300), "n " + std::to_string(n));
  }
  EXPECT_TRUE(select_top_n({}, 1024).empty());
}

TEST(SelectTopN, NZero) {
  std::mt19937_64 rng(9);
  EXPECT_TRUE(select_top_n(random_candidates(rng, 50, 3), 0).empty());
  EXPECT_TRUE(select_top_n({}, 0).empty());
}

TEST(RankOrder, PutsAnyOrderOfAKeptSetInRankOrder) {
  std::mt19937_64 rng(10);
  const std::vector<Candidate> kept = select_top_n(random_candidates(rng, 400, 3), 250);
  std::vector<Feature> want;
  for (const Candidate& c : kept) {
    Feature f{c.level, c.x, c.y, c.score, c.strong, static_cast<int>(want.size() % 32), {}};
    f.descriptor[0] = static_cast<uint8_t>(want.size());
    want.push_back(f);
  }
  // The device's order: any permutation; a second list (its match records,
  // here the rank each feature should get) goes along.
  std::vector<uint32_t> device(want.size());
  for (uint32_t i = 0; i < device.size(); ++i) device[i] = i;
  std::shuffle(device.begin(), device.end(), rng);
  const std::vector<Feature> got = permuted(want, device);
  const std::vector<uint32_t> order = rank_permutation(got);
  EXPECT_TRUE(permuted(got, order) == want);
  EXPECT_TRUE(in_rank_order(got) == want);
  EXPECT_EQ(permuted(device, order), [&] {
    std::vector<uint32_t> ranks(want.size());
    for (uint32_t i = 0; i < ranks.size(); ++i) ranks[i] = i;
    return ranks;
  }());
  EXPECT_TRUE(in_rank_order({}).empty());
}

}  // namespace
}  // namespace eslam
