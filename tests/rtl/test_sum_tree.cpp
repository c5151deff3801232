// verilator-params: -GN=12 -GInW=5 -GOutW=9 -GGroup=3 -GMinStages=4
// eslam_sum_tree: 12 signed 5-bit terms, 3 a stage (12 -> 4 -> 2 -> 1, then
// one more stage for MinStages 4), against the plain sum: random terms, the
// extremes, and en_i low holding every stage, from whatever state the model
// starts in (the first sums are compared after 4 enabled cycles).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "Veslam_sum_tree.h"
#include "verilated.h"

namespace {

constexpr int kN = 12, kInW = 5, kOutW = 9, kLatency = 4;

// The tree has no reset (a datapath): a bare model, clocked by hand.
void tick(Veslam_sum_tree& top) {
  top.clk_i = 0;
  top.eval();
  top.clk_i = 1;
  top.eval();
}

// Puts the terms on terms_i (term k at bits [5k, 5k + 5)) and returns their sum.
int put_terms(Veslam_sum_tree& top, const std::vector<int>& terms) {
  uint64_t v = 0;
  int sum = 0;
  for (int k = 0; k < kN; ++k) {
    v |= (static_cast<uint64_t>(terms[k]) & ((1u << kInW) - 1)) << (kInW * k);
    sum += terms[k];
  }
  top.terms_i = v;
  return sum;
}

int sum_out(const Veslam_sum_tree& top) {
  int s = top.sum_o & ((1 << kOutW) - 1);
  return s >= (1 << (kOutW - 1)) ? s - (1 << kOutW) : s;  // sign-extend
}

TEST(SumTreeRtl, RandomTermsAndStalls) {
  VerilatedContext context;
  Veslam_sum_tree top{&context};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> term(-(1 << (kInW - 1)), (1 << (kInW - 1)) - 1);
  std::deque<int> in_flight;  // the sums entered, oldest first
  int compared = 0;
  for (int cycle = 0; cycle < 4000; ++cycle) {
    std::vector<int> terms(kN);
    for (int& t : terms) t = term(rng);
    if (cycle % 500 == 0) std::fill(terms.begin(), terms.end(), -(1 << (kInW - 1)));  // -192
    if (cycle % 500 == 250) std::fill(terms.begin(), terms.end(), (1 << (kInW - 1)) - 1);  // 180
    const bool en = cycle < 200 || rng() % 4 != 0;
    top.en_i = en;
    const int want = put_terms(top, terms);
    if (en) in_flight.push_back(want);
    tick(top);
    // After kLatency enabled cycles the oldest sum is on sum_o.
    if (en && in_flight.size() > kLatency) in_flight.pop_front();
    if (in_flight.size() == kLatency) {
      ASSERT_EQ(sum_out(top), in_flight.front()) << "cycle " << cycle;
      ++compared;
    }
  }
  EXPECT_GT(compared, 2500);
}

}  // namespace
