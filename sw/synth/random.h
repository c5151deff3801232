// The one random source of the synthetic sequence: SplitMix64, so a seed gives
// the same numbers on every platform and standard library (std::*_distribution
// is implementation-defined, and the output must be byte-identical).
#pragma once

#include <cstdint>

namespace eslam::synth {

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}

  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  int integer(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1));
  }

 private:
  uint64_t state_;
};

// A seed for a sub-stream (surface k of scene seed s, ...), decorrelated.
inline uint64_t derive_seed(uint64_t seed, uint64_t stream) {
  SplitMix64 r(seed * 0x9E3779B97F4A7C15ull + stream);
  return r.next();
}

}  // namespace eslam::synth
