// Pairing two lists of time stamps, with the rule of TUM's associate.py
// (offset 0): every pair with |a - b| < max_difference is a candidate; the
// candidates are taken greedily by the smallest |a - b| (ties: smaller a, then
// smaller b), each stamp at most once. Used for RGB-depth pairs and for
// estimate-ground-truth pairs in the ATE.
#pragma once

#include <cstddef>
#include <vector>

namespace eslam {

inline constexpr double kTumMaxDifference = 0.02;  // s, associate.py's default

struct StampPair {
  size_t first;   // index into the first list
  size_t second;  // index into the second list
};

// Pairs of indices, sorted by the first list's stamp (then index). The lists
// need not be sorted. Throws std::runtime_error for max_difference <= 0.
std::vector<StampPair> associate_stamps(const std::vector<double>& first,
                                        const std::vector<double>& second,
                                        double max_difference = kTumMaxDifference);

// The stamps of stamped items (anything with a `double timestamp`: poses, TUM
// list entries), in list order: associate_stamps' input, whose indices are
// then the items' indices.
template <class Stamped>
std::vector<double> stamps_of(const std::vector<Stamped>& items) {
  std::vector<double> out;
  out.reserve(items.size());
  for (const Stamped& item : items) out.push_back(item.timestamp);
  return out;
}

}  // namespace eslam
