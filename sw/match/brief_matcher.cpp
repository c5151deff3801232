#include "match/brief_matcher.h"

#include <cstring>

namespace eslam {

namespace {

// Bits set in x, by the SWAR adder tree (the RTL's popcount is an adder tree
// too). Portable and branch-free: without -mpopcnt (the x86-64 baseline)
// __builtin_popcountll is a libgcc call, several times slower.
inline int popcount64(uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return static_cast<int>((x * 0x0101010101010101ull) >> 56);
}

}  // namespace

int hamming_distance(const Descriptor& a, const Descriptor& b) {
  int d = 0;
  for (int w = 0; w < 4; ++w) {
    uint64_t x, y;
    std::memcpy(&x, a.data() + 8 * w, 8);
    std::memcpy(&y, b.data() + 8 * w, 8);
    d += popcount64(x ^ y);
  }
  return d;
}

MatchResult match_one(const Descriptor& query, const std::vector<Descriptor>& map) {
  MatchResult r;
  for (size_t j = 0; j < map.size(); ++j) {
    offer(r, static_cast<uint16_t>(hamming_distance(query, map[j])), static_cast<uint32_t>(j));
  }
  return r;
}

std::vector<MatchResult> match_descriptors(const std::vector<Descriptor>& queries,
                                           const std::vector<Descriptor>& map) {
  std::vector<MatchResult> out;
  out.reserve(queries.size());
  for (const Descriptor& q : queries) out.push_back(match_one(q, map));
  return out;
}

}  // namespace eslam
