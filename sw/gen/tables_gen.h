// The one source of truth for every constant the RTL and the software share:
// the RS-BRIEF and steered-BRIEF test patterns, the orientation thresholds,
// the smoothing weights, the fixed-point constants and the record layouts.
// generate_tables() computes them (deterministically, from fixed seeds);
// emit_cpp.h and emit_sv.h print them as sw/common/tables.h and rtl/eslam_pkg.sv.
// Both outputs are checked in; tests/gen/test_tables_fresh.cpp regenerates and compares.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace eslam::gen {

// One binary test: bit = I(p + s) > I(p + d) on the smoothed image.
struct Test {
  int sx, sy, dx, dy;
  bool operator==(const Test& o) const {
    return sx == o.sx && sy == o.sy && dx == o.dx && dy == o.dy;
  }
};

// A field of a little-endian record, listed from the lowest byte up.
struct Field {
  std::string name;
  int bits;         // width; every field is a whole number of bytes
  std::string doc;  // one line for the generated comment
};

struct Tables {
  // Scalar constants, in the order they are emitted: {name, value, doc}.
  struct Constant {
    std::string name;
    int64_t value;
    std::string doc;
  };
  std::vector<Constant> constants;

  uint64_t rsbrief_seed = 0;
  std::vector<Test> rsbrief;                  // 256 tests, index 8k + j
  std::array<int32_t, 8> orient_tan_q12{};    // tan((i + 0.5) * 11.25 deg) * 4096
  std::array<int32_t, 7> gauss_weights{};     // 1-D smoothing kernel, sums to 256
  std::array<int32_t, 16> orient_half_width{};  // u(|dy|): largest u, u^2 + dy^2 <= 15^2

  uint64_t orb_seed = 0;
  std::vector<std::vector<Test>> orb;               // [30 bins][256 tests]
  std::vector<std::array<int32_t, 2>> orb_boundary_q14;  // [30] {cos, sin} * 16384

  std::vector<Field> feature_record;
  std::vector<Field> match_record;
};

Tables generate_tables();

// Deterministic 64-bit generator (SplitMix64) and its isotropic 2-D Gaussian
// draw (Box-Muller); exposed for tests.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next();
  double uniform();  // in (0, 1)
 private:
  uint64_t state_;
};

// Round half away from zero: the "symmetric" rounding of the spec.
int round_symmetric(double v);

}  // namespace eslam::gen
