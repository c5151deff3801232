#include "gen/tables_gen.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eslam::gen {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Pattern geometry (docs/spec.md, section 7). BRIEF's sigma^2 = S^2 / 25 for
// the patch size S = 31; points farther than kMaxSeedRadius from the centre
// are redrawn so that every rotated, rounded point stays within radius 15.
constexpr double kPatternSigma = 31.0 / 5.0;
constexpr double kMaxSeedRadius = 14.0;
constexpr uint64_t kRsBriefSeed = 20190602;   // DAC 2019
constexpr uint64_t kOrbSeed = 20111106;       // ORB, ICCV 2011
constexpr int kRsSeedPairs = 8;
constexpr int kRsBins = 32;
constexpr int kOrbBins = 30;
constexpr int kDescriptorBits = 256;

struct Point2 {
  double x, y;
};

Point2 gaussian_point(SplitMix64& rng) {
  for (;;) {
    const double u1 = rng.uniform();
    const double u2 = rng.uniform();
    const double r = kPatternSigma * std::sqrt(-2.0 * std::log(u1));
    const Point2 p{r * std::cos(2.0 * kPi * u2), r * std::sin(2.0 * kPi * u2)};
    if (std::hypot(p.x, p.y) <= kMaxSeedRadius) return p;
  }
}

// Rotate by `deg` degrees (x' = x cos - y sin, y' = x sin + y cos, image axes)
// and round symmetrically.
void rotate_round(const Point2& p, double deg, int& x, int& y) {
  const double t = deg * kPi / 180.0;
  x = round_symmetric(p.x * std::cos(t) - p.y * std::sin(t));
  y = round_symmetric(p.x * std::sin(t) + p.y * std::cos(t));
}

// Exact quarter turn of an integer point: (x, y) -> (-y, x).
Test quarter_turn(const Test& t) { return Test{-t.sy, t.sx, -t.dy, t.dx}; }

bool same_or_swapped(const Test& a, const Test& b) {
  return a == b || (a.sx == b.dx && a.sy == b.dy && a.dx == b.sx && a.dy == b.sy);
}

// A test is degenerate when its two points coincide after rounding.
bool degenerate(const Test& t) { return t.sx == t.dx && t.sy == t.dy; }

bool clashes(const std::vector<Test>& have, const Test& t) {
  return std::any_of(have.begin(), have.end(),
                     [&](const Test& h) { return same_or_swapped(h, t); });
}

// RS-BRIEF: 8 seed pairs; test 8k + j is seed j rotated by k * 11.25 degrees.
// Rotations k = 0..7 are computed and rounded; k + 8m is the exact m-fold
// quarter turn of rotation k, so the table is exactly 4-fold symmetric.
std::vector<Test> make_rsbrief(SplitMix64& rng) {
  std::vector<std::array<Point2, 2>> seeds;
  std::vector<Test> tests(kDescriptorBits);
  while (static_cast<int>(seeds.size()) < kRsSeedPairs) {
    const std::array<Point2, 2> cand{gaussian_point(rng), gaussian_point(rng)};
    // Reject near-antipodal pairs: their half-turn is the complement test.
    if (std::hypot(cand[0].x + cand[1].x, cand[0].y + cand[1].y) < 2.0) continue;
    if (std::hypot(cand[0].x - cand[1].x, cand[0].y - cand[1].y) < 2.0) continue;
    const int j = static_cast<int>(seeds.size());
    std::vector<Test> mine;
    bool ok = true;
    for (int k = 0; k < 8 && ok; ++k) {
      Test t{};
      rotate_round(cand[0], k * 11.25, t.sx, t.sy);
      rotate_round(cand[1], k * 11.25, t.dx, t.dy);
      for (int m = 0; m < 4; ++m) {
        if (degenerate(t) || clashes(mine, t)) ok = false;
        for (int q = 0; q < j; ++q)
          for (int kk = 0; kk < kRsBins; ++kk)
            if (same_or_swapped(tests[8 * kk + q], t)) ok = false;
        mine.push_back(t);
        t = quarter_turn(t);
      }
    }
    if (!ok) continue;
    for (int k = 0; k < 8; ++k)
      for (int m = 0; m < 4; ++m) tests[8 * (k + 8 * m) + j] = mine[4 * k + m];
    seeds.push_back(cand);
  }
  return tests;
}

// Steered BRIEF as ORB does it: 256 Gaussian pairs of our own (points at least
// 2 apart, distinct as tests, never one pixel in any rotation), and the table
// rotated by b * 12 degrees for the 30 orientation bins b.
std::vector<std::vector<Test>> make_orb(SplitMix64& rng) {
  std::vector<std::array<Point2, 2>> pairs;
  std::vector<Test> base;
  while (static_cast<int>(pairs.size()) < kDescriptorBits) {
    const std::array<Point2, 2> cand{gaussian_point(rng), gaussian_point(rng)};
    // Near-coincident points would collapse into one pixel in some rotations.
    if (std::hypot(cand[0].x - cand[1].x, cand[0].y - cand[1].y) < 2.0) continue;
    Test t{};
    bool collapses = false;
    for (int b = 0; b < kOrbBins && !collapses; ++b) {
      rotate_round(cand[0], b * 12.0, t.sx, t.sy);
      rotate_round(cand[1], b * 12.0, t.dx, t.dy);
      collapses = degenerate(t);
    }
    if (collapses) continue;
    rotate_round(cand[0], 0.0, t.sx, t.sy);
    rotate_round(cand[1], 0.0, t.dx, t.dy);
    if (clashes(base, t)) continue;
    base.push_back(t);
    pairs.push_back(cand);
  }
  std::vector<std::vector<Test>> bins(kOrbBins, std::vector<Test>(kDescriptorBits));
  for (int b = 0; b < kOrbBins; ++b)
    for (int i = 0; i < kDescriptorBits; ++i) {
      Test& t = bins[b][i];
      rotate_round(pairs[i][0], b * 12.0, t.sx, t.sy);
      rotate_round(pairs[i][1], b * 12.0, t.dx, t.dy);
    }
  return bins;
}

// 1-D Gaussian, sigma 2, 7 taps, rounded to integers summing to 256 (the
// centre tap absorbs the rounding remainder).
std::array<int32_t, 7> make_gauss() {
  std::array<double, 7> w{};
  double sum = 0;
  for (int i = 0; i < 7; ++i) {
    w[i] = std::exp(-double((i - 3) * (i - 3)) / (2.0 * 2.0 * 2.0));
    sum += w[i];
  }
  std::array<int32_t, 7> q{};
  int total = 0;
  for (int i = 0; i < 7; ++i) {
    q[i] = round_symmetric(256.0 * w[i] / sum);
    total += q[i];
  }
  q[3] += 256 - total;
  return q;
}

}  // namespace

uint64_t SplitMix64::next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SplitMix64::uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }

int round_symmetric(double v) {
  return static_cast<int>(v < 0 ? -std::floor(-v + 0.5) : std::floor(v + 0.5));
}

Tables generate_tables() {
  Tables t;
  t.constants = {
      {"PYRAMID_LEVELS", 4, "levels of the image pyramid, level 0 is the input"},
      {"FAST_THRESHOLD_DEFAULT", 20, "FAST-9 main threshold after reset (strong corners)"},
      {"FAST_THRESHOLD_LOW_DEFAULT", 7, "FAST-9 fallback threshold after reset (weak corners)"},
      {"MAX_FEATURES", 1024, "heap size: the most features one frame can keep"},
      {"FEATURE_BORDER", 19, "features lie this far from every edge: patch radius 15 + 9x9 window radius 4"},
      {"HARRIS_SHIFT", 11, "Harris window sums are shifted right by this before products"},
      {"HARRIS_K_Q10", 41, "Harris k = 41 / 1024 (0.04)"},
      {"SMOOTH_SHIFT", 16, "smoothed = (sum of w_i w_j I + 2^15) >> 16"},
      {"ORIENT_RADIUS", 15, "intensity-centroid patch: dx^2 + dy^2 <= 15^2"},
      {"RSBRIEF_BINS", kRsBins, "RS-BRIEF orientation bins of 11.25 degrees"},
      {"ORB_BINS", kOrbBins, "steered-BRIEF orientation bins of 12 degrees"},
      {"DESCRIPTOR_BITS", kDescriptorBits, "descriptor length in bits"},
      {"IMAGE_MIN_WIDTH", 64, "smallest image width"},
      {"IMAGE_MIN_HEIGHT", 64, "smallest image height"},
      {"IMAGE_MAX_WIDTH", 1280, "largest image width"},
      {"IMAGE_MAX_HEIGHT", 1024, "largest image height"},
      {"BUFFER_ALIGN_BYTES", 8, "image/scratch/result bases and the stride are multiples of this"},
      {"DESCRIPTOR_BYTES", kDescriptorBits / 8, "bytes of a descriptor in memory"},
      {"MATCH_CACHE_SIZE", 1024, "map descriptors the matcher's Descriptor Cache holds (one tile)"},
      {"MATCH_LANES", 8, "map descriptors the matcher compares per cycle"},
      {"MATCH_MAX_CELLS", 1024, "guided mode: cells of the grid at most (cells_x * cells_y)"},
  };
  SplitMix64 rs_rng(kRsBriefSeed);
  t.rsbrief_seed = kRsBriefSeed;
  t.rsbrief = make_rsbrief(rs_rng);
  for (int i = 0; i < 8; ++i)
    t.orient_tan_q12[i] = round_symmetric(std::tan((i + 0.5) * 11.25 * kPi / 180.0) * 4096.0);
  t.gauss_weights = make_gauss();
  for (int dy = 0; dy <= 15; ++dy)
    while ((t.orient_half_width[dy] + 1) * (t.orient_half_width[dy] + 1) + dy * dy <= 15 * 15)
      ++t.orient_half_width[dy];

  SplitMix64 orb_rng(kOrbSeed);
  t.orb_seed = kOrbSeed;
  t.orb = make_orb(orb_rng);
  for (int i = 0; i < kOrbBins; ++i) {
    const double a = (i + 0.5) * 12.0 * kPi / 180.0;
    t.orb_boundary_q14.push_back(
        {round_symmetric(std::cos(a) * 16384.0), round_symmetric(std::sin(a) * 16384.0)});
  }

  t.feature_record = {
      {"x", 16, "column in the level's image"},
      {"y", 16, "row in the level's image"},
      {"level", 8, "pyramid level 0..3"},
      {"orientation", 8, "orientation bin 0..31 (RS-BRIEF) or 0..29 (steered BRIEF)"},
      {"flags", 8, "bit 0: strong (passed the main FAST threshold); bits 7..1 zero"},
      {"reserved0", 8, "zero"},
      {"score", 32, "Harris score, two's complement"},
      {"reserved1", 32, "zero"},
      {"descriptor", 256, "bit i of the descriptor is bit i % 8 of byte i / 8"},
  };
  t.match_record = {
      {"best_index", 32, "index of the nearest map descriptor, 0xFFFFFFFF for an empty map"},
      {"best_distance", 16, "its Hamming distance, 0xFFFF for an empty map"},
      {"second_distance", 16, "second-best distance, 0xFFFF with fewer than two map entries"},
  };
  t.guided_entry = {
      {"descriptor", 256, "the map point's descriptor, as in the feature record"},
      {"u", 16, "predicted column, level-0 pixels"},
      {"v", 16, "predicted row, level-0 pixels"},
      {"level_lo", 8, "lowest pyramid level it may match, 0..3"},
      {"level_hi", 8, "highest pyramid level it may match, level_lo..3"},
      {"reserved", 16, "ignored"},
  };
  for (const auto* rec : {&t.feature_record, &t.match_record, &t.guided_entry})
    for (const Field& f : *rec)
      if (f.bits % 8 != 0) throw std::logic_error("record field " + f.name + " is not whole bytes");
  add_register_map(t);
  add_axi_structs(t);
  return t;
}

}  // namespace eslam::gen
