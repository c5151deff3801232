#include "feature/rank_order.h"

#include <algorithm>
#include <numeric>

#include "feature/top_n.h"

namespace eslam {

bool ranks_before(const Feature& a, const Feature& b) {
  return ranks_before(Candidate{a.level, a.x, a.y, a.score, a.strong},
                      Candidate{b.level, b.x, b.y, b.score, b.strong});
}

std::vector<uint32_t> rank_permutation(const std::vector<Feature>& features) {
  std::vector<uint32_t> order(features.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return ranks_before(features[a], features[b]); });
  return order;
}

std::vector<Feature> in_rank_order(const std::vector<Feature>& features) {
  return permuted(features, rank_permutation(features));
}

}  // namespace eslam
