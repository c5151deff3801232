// For the tests of the matchers and the descriptor stage: random descriptors
// (uniform bytes; a base with chosen bits inverted, at a known distance) and
// a gtest assertion on a match result that prints both sides.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "feature/feature.h"
#include "match/brief_matcher.h"

namespace eslam::test {

// 32 uniform bytes from rng (any std:: random engine).
template <class Rng>
Descriptor random_descriptor(Rng& rng) {
  Descriptor d{};
  for (auto& b : d) b = static_cast<uint8_t>(rng() & 0xFF);
  return d;
}

// n random descriptors from an engine seeded with `seed`.
template <class Rng>
std::vector<Descriptor> random_descriptors(size_t n, uint64_t seed) {
  Rng rng(static_cast<typename Rng::result_type>(seed));
  std::vector<Descriptor> out;
  out.reserve(n);
  for (size_t k = 0; k < n; ++k) out.push_back(random_descriptor(rng));
  return out;
}

// `base` with `flips` distinct random bits inverted: at distance exactly
// `flips` (0..256).
template <class Rng>
Descriptor flip_distinct_bits(const Descriptor& base, int flips, Rng& rng) {
  std::vector<int> bits(256);
  for (int i = 0; i < 256; ++i) bits[i] = i;
  std::shuffle(bits.begin(), bits.end(), rng);
  Descriptor d = base;
  for (int k = 0; k < flips; ++k) d[bits[k] / 8] ^= static_cast<uint8_t>(1u << (bits[k] % 8));
  return d;
}

// Bits first .. first + count - 1 of `d` inverted (of 0: a known pattern).
inline Descriptor flip_range(Descriptor d, int first, int count) {
  for (int b = first; b < first + count; ++b) d[b / 8] ^= static_cast<uint8_t>(1u << (b % 8));
  return d;
}
inline Descriptor bits(int first, int count) { return flip_range(Descriptor{}, first, count); }

// EXPECT_TRUE(same(got, want)): equal, or both printed.
inline ::testing::AssertionResult same(const MatchResult& got, const MatchResult& want) {
  if (got == want) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "got {" << got.best_index << ", " << got.best_distance << ", " << got.second_distance
         << "}, want {" << want.best_index << ", " << want.best_distance << ", "
         << want.second_distance << "}";
}

}  // namespace eslam::test
