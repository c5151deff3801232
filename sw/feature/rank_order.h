// Rank order of a kept feature set (docs/spec.md, section 8): the accelerator
// writes the features its heap keeps in an order of its own (the heap's slots),
// and the driver returns them best first, as the golden model does. The
// permutation also puts the match records of a matching run that followed
// the extraction (one per query, in the accelerator's query order) in step.
#pragma once

#include <cstdint>
#include <vector>

#include "feature/feature.h"

namespace eslam {

// a ranks before b in the spec's total order (top_n.h, ranks_before).
bool ranks_before(const Feature& a, const Feature& b);

// order[k] = the index in `features` of the k-th best; a stable sort, so a
// list with two features at one (level, y, x), which the spec rules out,
// keeps its order rather than failing.
std::vector<uint32_t> rank_permutation(const std::vector<Feature>& features);

// v reordered by `order` (rank_permutation of a list of the same size):
// out[k] = v[order[k]].
template <typename T>
std::vector<T> permuted(const std::vector<T>& v, const std::vector<uint32_t>& order) {
  std::vector<T> out;
  out.reserve(order.size());
  for (uint32_t i : order) out.push_back(v.at(i));
  return out;
}

// The features best first.
std::vector<Feature> in_rank_order(const std::vector<Feature>& features);

}  // namespace eslam
