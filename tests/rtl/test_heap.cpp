// eslam_heap (MaxN 1024) against select_top_n (docs/spec.md, 8): random
// record streams with N = 1, 7, 100, 1024, fewer and many more records than N,
// heavy ties, ascending and descending arrival orders, random input gaps and
// stalls of the kept records' taker under several seeds, and frames in a row.
// Every kept record comes with its slot; the last record of each slot, put in
// rank order, must match the model byte for byte; at full rate the cycles a
// record and of the flush may be at most 1.2x the measured figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "Veslam_heap.h"
#include "feature/rank_order.h"
#include "feature/top_n.h"
#include "io/records.h"
#include "sim/sim_ctrl.h"

namespace {

using eslam::FeatureRecord;
using Sim = eslam::sim::SimCtrl<Veslam_heap>;

constexpr int kMaxN = 1024;
constexpr int kWords = 12;  // 384 bits

eslam::Candidate candidate_of(const eslam::Feature& f) {
  return {f.level, f.x, f.y, f.score, f.strong};
}

struct Scores {
  int32_t lo, hi;
};

// `count` features at distinct (level, y, x), random orientation and
// descriptor, score uniform in [lo, hi], strong with probability p_strong.
std::vector<eslam::Feature> random_features(int count, uint32_t seed, Scores s, double p_strong,
                                            int max_x = 1280, int max_y = 1024) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> level(0, 3), x(0, max_x - 1), y(0, max_y - 1), orient(0, 31),
      byte(0, 255);
  std::uniform_int_distribution<int32_t> score(s.lo, s.hi);
  std::bernoulli_distribution strong(p_strong);
  std::set<std::tuple<int, int, int>> used;
  std::vector<eslam::Feature> out;
  while (static_cast<int>(out.size()) < count) {
    eslam::Feature f;
    f.level = level(rng);
    f.x = x(rng);
    f.y = y(rng);
    if (!used.insert({f.level, f.y, f.x}).second) continue;
    f.score = score(rng);
    f.strong = strong(rng);
    f.orientation = orient(rng);
    for (auto& b : f.descriptor) b = static_cast<uint8_t>(byte(rng));
    out.push_back(f);
  }
  return out;
}

std::vector<FeatureRecord> expected_top_n(const std::vector<eslam::Feature>& in, int n) {
  std::map<std::tuple<int, int, int>, FeatureRecord> by_pos;
  std::vector<eslam::Candidate> cands;
  for (const auto& f : in) {
    by_pos[{f.level, f.y, f.x}] = eslam::pack_feature(f);
    cands.push_back(candidate_of(f));
  }
  std::vector<FeatureRecord> out;
  for (const auto& c : eslam::select_top_n(cands, n)) out.push_back(by_pos.at({c.level, c.y, c.x}));
  return out;
}

void put_record(VlWide<kWords>& port, const FeatureRecord& r) {
  for (int w = 0; w < kWords; ++w)
    port[w] = uint32_t{r[4 * w]} | uint32_t{r[4 * w + 1]} << 8 | uint32_t{r[4 * w + 2]} << 16 |
              uint32_t{r[4 * w + 3]} << 24;
}

FeatureRecord get_record(const VlWide<kWords>& port) {
  FeatureRecord r{};
  for (int w = 0; w < kWords; ++w)
    for (int b = 0; b < 4; ++b) r[4 * w + b] = static_cast<uint8_t>(port[w] >> (8 * b));
  return r;
}

std::string describe(const FeatureRecord& r) {
  auto le = [&](int at, int bytes) {
    uint32_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= uint32_t{r[at + i]} << (8 * i);
    return v;
  };
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "(flags %u, score %d, level %u, y %u, x %u, orient %u, desc[0] %u)", le(6, 1),
                static_cast<int32_t>(le(8, 4)), le(4, 1), le(2, 2), le(0, 2), le(5, 1), le(16, 1));
  return buf;
}

struct Stalls {
  double p_valid = 1.0, p_ready = 1.0;
};

struct FrameStats {
  uint64_t fill_cycles = 0;   // first offered record to last accepted one
  uint64_t flush_cycles = 0;  // flush_i to done_o
  int max_ready_low = 0;      // longest in_ready_o low run while a record waited
  size_t kept_sent = 0;       // records sent on kept_* (every keep, replaced or not)
};

// One frame: start_i with n_i = n (or n_port), the records, flush_i (with the
// last handshake or after it), until done_o; kept_ready_i is random
// (p_ready). Every kept record goes to its slot, as the result writer does;
// the slots 0..count - 1 at the end, put in rank order, must be the model's
// records byte for byte. The cycle counts go to *stats_out.
void run_frame(Sim& sim, const std::vector<eslam::Feature>& feats, int n, uint32_t seed, Stalls st,
               bool flush_with_last = false, int n_port = -1, FrameStats* stats_out = nullptr) {
  auto& top = sim.top();
  std::mt19937 rng(seed);
  std::bernoulli_distribution valid_coin(st.p_valid), ready_coin(st.p_ready);
  std::vector<FeatureRecord> in;
  for (const auto& f : feats) in.push_back(eslam::pack_feature(f));
  const std::vector<FeatureRecord> want = expected_top_n(feats, n);
  const uint64_t limit = sim.cycle() + 64ull * (in.size() + 1) * 16 + 10000;
  FrameStats stats;
  std::vector<FeatureRecord> slots(kMaxN);
  std::vector<bool> written(kMaxN, false);

  top.n_i = static_cast<uint16_t>(n_port >= 0 ? n_port : n);
  top.start_i = 1;
  top.flush_i = 0;
  top.in_valid_i = 0;
  top.kept_ready_i = 0;
  sim.tick();
  top.start_i = 0;
  EXPECT_EQ(top.count_o, 0) << "start_i clears, seed " << seed;
  EXPECT_FALSE(top.done_o) << "seed " << seed;
  EXPECT_FALSE(top.kept_valid_o) << "seed " << seed;

  // A kept record taken this cycle goes to its slot; the slot must be one
  // of the kept ones so far.
  auto take_kept = [&] {
    if (!(top.kept_valid_o && top.kept_ready_i)) return;
    const uint32_t slot = top.kept_slot_o;
    if (slot >= top.count_o) {
      ADD_FAILURE() << "slot " << slot << " with " << top.count_o << " kept, seed " << seed;
      return;
    }
    slots[slot] = get_record(top.kept_rec_o);
    written[slot] = true;
    ++stats.kept_sent;
  };

  // Input phase, then the end (a stray record offered after flush_i must
  // not be taken).
  size_t next = 0;
  bool have = false, flushed = false;
  int ready_low = 0;
  const uint64_t fill_start = sim.cycle();
  uint64_t flush_at = 0;
  while (!top.done_o) {
    if (!flushed) {
      if (!have && next < in.size() && valid_coin(rng)) have = true;
      top.in_valid_i = have;
      if (have) put_record(top.in_rec_i, in[next]);
    } else {
      top.in_valid_i = 1;
      put_record(top.in_rec_i, in.empty() ? FeatureRecord{} : in[0]);
    }
    top.kept_ready_i = ready_coin(rng);
    top.eval();
    take_kept();
    if (flushed) {
      ASSERT_FALSE(top.in_ready_o) << "record accepted after flush_i, seed " << seed;
    } else {
      const bool accept = have && top.in_ready_o;
      if (have && !top.in_ready_o)
        stats.max_ready_low = std::max(stats.max_ready_low, ++ready_low);
      if (accept) {
        ready_low = 0;
        have = false;
        ++next;
      }
      // flush_i after the last handshake, or with it.
      if (next == in.size() && (accept ? flush_with_last : true)) {
        top.flush_i = 1;
        flushed = true;
        flush_at = sim.cycle();
        stats.fill_cycles = sim.cycle() - fill_start + 1;
      }
    }
    sim.tick();
    top.flush_i = 0;
    ASSERT_LT(sim.cycle(), limit) << "hang, seed " << seed;
  }
  stats.flush_cycles = sim.cycle() - flush_at;
  top.in_valid_i = 0;
  top.eval();
  EXPECT_FALSE(top.kept_valid_o) << "a kept record left at done_o, seed " << seed;

  ASSERT_EQ(top.count_o, want.size()) << "seed " << seed;
  std::vector<eslam::Feature> kept;
  for (size_t k = 0; k < want.size(); ++k) {
    ASSERT_TRUE(written[k]) << "slot " << k << " never written, seed " << seed;
    kept.push_back(eslam::unpack_feature(slots[k]));
  }
  EXPECT_GE(stats.kept_sent, want.size()) << "seed " << seed;
  const std::vector<uint32_t> order = eslam::rank_permutation(kept);
  int bad = 0;
  for (size_t i = 0; i < want.size(); ++i)
    if (slots[order[i]] != want[i] && ++bad <= 5)
      ADD_FAILURE() << "rank " << i << ": rtl " << describe(slots[order[i]]) << ", model "
                    << describe(want[i]) << ", seed " << seed;
  EXPECT_EQ(bad, 0) << "seed " << seed;

  // done_o and count_o hold until the next start_i.
  for (int i = 0; i < 3; ++i) sim.tick();
  EXPECT_TRUE(top.done_o);
  EXPECT_EQ(top.count_o, want.size());

  std::printf(
      "  seed %u: n %d, %zu records, p_valid %.2f, p_ready %.2f: fill %llu cycles, flush to done "
      "%llu, %zu records sent to slots\n",
      seed, n, in.size(), st.p_valid, st.p_ready,
      static_cast<unsigned long long>(stats.fill_cycles),
      static_cast<unsigned long long>(stats.flush_cycles), stats.kept_sent);
  if (stats_out) *stats_out = stats;
}

// Rank-order sorts of a stream (best first / worst first).
std::vector<eslam::Feature> in_rank_order(std::vector<eslam::Feature> v, bool best_first) {
  std::sort(v.begin(), v.end(), [&](const eslam::Feature& a, const eslam::Feature& b) {
    return best_first ? eslam::ranks_before(candidate_of(a), candidate_of(b))
                      : eslam::ranks_before(candidate_of(b), candidate_of(a));
  });
  return v;
}

const Scores kFull{INT32_MIN, INT32_MAX};

// Every test: one model, reset once, for all its frames.
class HeapRtl : public ::testing::Test {
 protected:
  HeapRtl() { sim.reset(); }

  // What run_frames() draws its frames from.
  struct Draw {
    Scores scores;
    double p_strong;
    Stalls stalls;
    int max_x = 1280, max_y = 1024;
  };

  // One frame of random_features(count, seed, ...) as `d` says, kept to n, for
  // every n of `ns` and each count of `counts`, the seed counting up from
  // `seed` frame by frame; returns the seed after the last.
  uint32_t run_frames(std::initializer_list<int> ns, std::initializer_list<int> counts,
                      uint32_t seed, const Draw& d) {
    for (int n : ns)
      for (int count : counts) {
        SCOPED_TRACE("n " + std::to_string(n) + ", records " + std::to_string(count));
        run_frame(sim, random_features(count, seed, d.scores, d.p_strong, d.max_x, d.max_y), n,
                  seed, d.stalls);
        ++seed;
      }
    return seed;
  }

  Sim sim;
};

TEST_F(HeapRtl, SmallNAnyCount) {
  run_frames({1, 7}, {0, 1, 5, 7, 8, 100, 1500}, 100, {kFull, 0.5, {0.8, 0.7}});
}

TEST_F(HeapRtl, FullSizeFewerAndMoreRecordsThanN) {
  run_frames({kMaxN}, {0, 1, 300, 1023, 1024, 1025, 6000}, 200, {kFull, 0.5, {0.9, 0.8}});
}

TEST_F(HeapRtl, NSmallerThanMax) {
  run_frames({2, 100, 513, 1000}, {5000}, 300, {{-100000, 100000}, 0.7, {0.6, 0.6}});
}

TEST_F(HeapRtl, HeavyTies) {
  // Three scores and strong / weak: almost every order decision falls to
  // (level, y, x), on a dense grid of positions.
  uint32_t seed = run_frames({1, 7, 300, kMaxN}, {5000}, 400, {{-1, 1}, 0.5, {0.7, 0.5}, 40, 40});
  // One score for all: the order is (level, y, x) alone; strong beats weak.
  run_frame(sim, random_features(3000, seed, {5, 5}, 1.0, 30, 30), kMaxN, seed, {1.0, 1.0});
  ++seed;
  run_frame(sim, random_features(3000, seed, {5, 5}, 0.3, 30, 30), 500, seed, {1.0, 1.0});
}

TEST_F(HeapRtl, AdversarialOrders) {
  uint32_t seed = 500;
  for (int n : {7, kMaxN})
    for (bool best_first : {false, true}) {
      SCOPED_TRACE("n " + std::to_string(n) + (best_first ? ", descending" : ", ascending"));
      const auto feats = in_rank_order(random_features(5000, seed, {-3000, 3000}, 0.5), best_first);
      run_frame(sim, feats, n, seed, {1.0, 1.0});
      ++seed;
    }
}

TEST_F(HeapRtl, StallsUnderSeeds) {
  const Stalls patterns[] = {{1.0, 0.3}, {0.3, 1.0}, {0.5, 0.5}, {0.1, 0.9}, {1.0, 0.05}};
  for (uint32_t seed = 600; seed < 604; ++seed)
    for (const auto& st : patterns) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      std::mt19937 pick(seed);
      const int n = std::uniform_int_distribution<int>(1, kMaxN)(pick);
      const int count = std::uniform_int_distribution<int>(0, 2500)(pick);
      run_frame(sim, random_features(count, seed, {-50, 50}, 0.5), n, seed, st, seed % 2 == 0);
    }
}

TEST_F(HeapRtl, RandomSweep) {
  // Random n, record count, score range, strong rate and stalls per seed, all
  // frames on one instance without reset.
  const Scores ranges[] = {kFull, {-1, 1}, {-20, 20}, {0, 1000000}};
  for (uint32_t seed = 1000; seed < 1030; ++seed) {
    std::mt19937 pick(seed);
    const int n = std::uniform_int_distribution<int>(1, kMaxN)(pick);
    const int count = std::uniform_int_distribution<int>(0, 6000)(pick);
    const Scores s = ranges[seed % 4];
    const double p_strong = std::uniform_real_distribution<double>(0.0, 1.0)(pick);
    const Stalls st{std::uniform_real_distribution<double>(0.2, 1.0)(pick),
                    std::uniform_real_distribution<double>(0.2, 1.0)(pick)};
    SCOPED_TRACE("seed " + std::to_string(seed));
    run_frame(sim, random_features(count, seed, s, p_strong, 64, 64), n, seed, st, seed % 3 == 0);
  }
}

TEST_F(HeapRtl, FramesInARowAndRestart) {
  run_frame(sim, random_features(2000, 700, kFull, 0.5), kMaxN, 700, {0.9, 0.9});
  run_frame(sim, random_features(50, 701, kFull, 0.5), 7, 701, {1.0, 1.0}, true);
  run_frame(sim, random_features(0, 702, kFull, 0.5), 7, 702, {1.0, 1.0});
  run_frame(sim, random_features(1500, 703, kFull, 0.5), 1000, 703, {0.5, 0.5});

  // start_i in the middle of a frame throws it away.
  auto& top = sim.top();
  const auto junk = random_features(800, 704, kFull, 1.0);
  top.n_i = kMaxN;
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  top.kept_ready_i = 1;
  for (const auto& f : junk) {
    top.in_valid_i = 1;
    put_record(top.in_rec_i, eslam::pack_feature(f));
    top.eval();
    while (!top.in_ready_o) sim.tick();
    sim.tick();  // taken on this edge
  }
  top.in_valid_i = 0;
  EXPECT_EQ(top.count_o, junk.size());
  run_frame(sim, random_features(1200, 705, kFull, 0.2), 600, 705, {0.8, 0.8});
}

TEST_F(HeapRtl, KeepNothingAndClampN) {
  run_frame(sim, random_features(100, 800, kFull, 0.5), 0, 800, {1.0, 1.0});
  // n_i above MaxN keeps MaxN.
  run_frame(sim, random_features(1500, 801, kFull, 0.5), kMaxN, 801, {1.0, 1.0}, false, 2047);
}

TEST_F(HeapRtl, CostAtFullSize) {
  // Full rate (no gaps, no stalls): cycles per record and flush cycles.
  const auto feats = random_features(6000, 900, kFull, 0.5);
  FrameStats r, a, d, f;
  run_frame(sim, feats, kMaxN, 900, {1.0, 1.0}, false, -1, &r);
  run_frame(sim, in_rank_order(feats, false), kMaxN, 901, {1.0, 1.0}, false, -1, &a);
  run_frame(sim, in_rank_order(feats, true), kMaxN, 902, {1.0, 1.0}, false, -1, &d);
  const auto first = std::vector<eslam::Feature>(feats.begin(), feats.begin() + kMaxN);
  run_frame(sim, first, kMaxN, 903, {1.0, 1.0}, false, -1, &f);
  std::printf(
      "cost, N 1024, 6000 records at full rate:\n"
      "  random order:     %.2f cycles per record (longest in_ready_o low %d)\n"
      "  ascending order:  %.2f cycles per record (every record replaces the root; longest "
      "in_ready_o low %d)\n"
      "  descending order: %.2f cycles per record\n"
      "  first 1024 (heap filling only): %.2f cycles per record\n"
      "  flush_i to done_o: %llu cycles (%zu records sent to slots)\n",
      double(r.fill_cycles) / 6000, r.max_ready_low, double(a.fill_cycles) / 6000, a.max_ready_low,
      double(d.fill_cycles) / 6000, double(f.fill_cycles) / kMaxN,
      static_cast<unsigned long long>(r.flush_cycles), r.kept_sent);
  // Every figure may be at most 1.2x what this test measured on the RTL as
  // documented in the header of rtl/eslam_heap.sv (the "measured" column), so
  // that a heap one cycle a record slower, or much slower to flush, fails.
  struct Bound {
    const char* what;
    uint64_t got, measured;
  };
  const Bound bounds[] = {
      {"random order: fill", r.fill_cycles, 45355},      // 7.56 cycles a record
      {"ascending order: fill", a.fill_cycles, 102609},  // 17.10 a record
      {"descending order: fill", d.fill_cycles, 28408},  // 4.73 a record
      {"first 1024: fill", f.fill_cycles, 5364},         // 5.24 a record
      {"random order: flush to done_o", r.flush_cycles, 1028},
      {"ascending order: flush to done_o", a.flush_cycles, 1046},
      {"descending order: flush to done_o", d.flush_cycles, 1028},
      {"first 1024: flush to done_o", f.flush_cycles, 1031},
  };
  for (const auto& b : bounds)
    EXPECT_LE(b.got, b.measured * 6 / 5) << b.what << ": measured " << b.measured << " cycles";
  // A waiting record sees in_ready_o low for at most 1 + 2 log2(1024) = 21
  // cycles: the header's 2 + 2m busy cycles of a sift over all m = 10 levels
  // (a read and a compare cycle each), less the handshake cycle. Measured 21
  // in random and in ascending order.
  EXPECT_LE(r.max_ready_low, 21);
  EXPECT_LE(a.max_ready_low, 21);
}

}  // namespace
