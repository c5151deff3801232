// The BRIEF Matcher golden model (paper section 3.2, Fig. 6): for each query
// descriptor, the nearest map descriptor by Hamming distance.
//   best_index      lowest index j reaching the minimum distance
//   best_distance   that distance (0..256)
//   second_distance the smallest distance over all j != best_index (so it
//                   equals best_distance when the minimum is reached twice)
// An empty map gives kNoIndex / kNoDistance / kNoDistance, a one-entry map
// gives kNoDistance as second_distance.
#pragma once

#include <cstdint>
#include <vector>

#include "feature/feature.h"

namespace eslam {

inline constexpr uint32_t kNoIndex = 0xFFFFFFFFu;
inline constexpr uint16_t kNoDistance = 0xFFFF;

struct MatchResult {
  uint32_t best_index = kNoIndex;
  uint16_t best_distance = kNoDistance;
  uint16_t second_distance = kNoDistance;

  bool operator==(const MatchResult& o) const {
    return best_index == o.best_index && best_distance == o.best_distance &&
           second_distance == o.second_distance;
  }
};

// Offers map entry `index` at distance d to r: the matcher's comparator (a
// strictly smaller distance wins, so the lower index wins ties).
inline void offer(MatchResult& r, uint16_t d, uint32_t index) {
  if (d < r.best_distance) {
    r.second_distance = r.best_distance;
    r.best_distance = d;
    r.best_index = index;
  } else if (d < r.second_distance) {
    r.second_distance = d;
  }
}

int hamming_distance(const Descriptor& a, const Descriptor& b);

MatchResult match_one(const Descriptor& query, const std::vector<Descriptor>& map);

std::vector<MatchResult> match_descriptors(const std::vector<Descriptor>& queries,
                                           const std::vector<Descriptor>& map);

}  // namespace eslam
