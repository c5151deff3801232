#include "eval/associate.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace eslam {
namespace {

std::vector<size_t> order_by_stamp(const std::vector<double>& stamps) {
  std::vector<size_t> order(stamps.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return stamps[a] < stamps[b]; });
  return order;
}

struct Candidate {
  double diff;
  size_t first, second;
};

}  // namespace

std::vector<StampPair> associate_stamps(const std::vector<double>& first,
                                        const std::vector<double>& second, double max_difference) {
  if (!(max_difference > 0))
    throw std::runtime_error("associate_stamps: max_difference must be > 0 s, got " +
                             std::to_string(max_difference));
  // Candidates: for each first stamp, a window of second stamps a little wider
  // than max_difference (both sorted, so the window only moves forward), then
  // the exact test of associate.py, |a - b| < max_difference.
  const std::vector<size_t> order_a = order_by_stamp(first);
  const std::vector<size_t> order_b = order_by_stamp(second);
  std::vector<Candidate> candidates;
  size_t lo = 0;
  for (const size_t ia : order_a) {
    const double a = first[ia];
    while (lo < order_b.size() && second[order_b[lo]] < a - 2 * max_difference) ++lo;
    for (size_t k = lo; k < order_b.size() && second[order_b[k]] < a + 2 * max_difference; ++k) {
      const double diff = std::abs(a - second[order_b[k]]);
      if (diff < max_difference) candidates.push_back({diff, ia, order_b[k]});
    }
  }
  // associate.py sorts (diff, a, b) tuples: equal diffs go by stamp, then index.
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& x, const Candidate& y) {
    return std::make_tuple(x.diff, first[x.first], second[x.second], x.first, x.second) <
           std::make_tuple(y.diff, first[y.first], second[y.second], y.first, y.second);
  });
  std::vector<bool> used_a(first.size(), false), used_b(second.size(), false);
  std::vector<StampPair> pairs;
  for (const Candidate& c : candidates) {
    if (used_a[c.first] || used_b[c.second]) continue;
    used_a[c.first] = used_b[c.second] = true;
    pairs.push_back({c.first, c.second});
  }
  std::sort(pairs.begin(), pairs.end(), [&](const StampPair& x, const StampPair& y) {
    return std::make_pair(first[x.first], x.first) < std::make_pair(first[y.first], y.first);
  });
  return pairs;
}

}  // namespace eslam
