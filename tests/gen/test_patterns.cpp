// Properties of the generated tables (gen/tables_gen.h, common/tables.h):
// the RS-BRIEF pattern (4-fold symmetric, rotations of 8 seed pairs), the
// steered-BRIEF tables, the orientation thresholds, determinism of the
// generator and its rounding, and the generator's constants and register map
// against the numbers of docs/spec.md written out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "common/tables.h"
#include "gen/tables_gen.h"

namespace eslam {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct P {
  int x, y;
};

P s_point(const int8_t (&t)[4]) { return {t[0], t[1]}; }
P d_point(const int8_t (&t)[4]) { return {t[2], t[3]}; }

bool same_test(const int8_t (&a)[4], const int8_t (&b)[4]) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3];
}
bool swapped_test(const int8_t (&a)[4], const int8_t (&b)[4]) {
  return a[0] == b[2] && a[1] == b[3] && a[2] == b[0] && a[3] == b[1];
}

// ---------------------------------------------------------------- exact seed recovery
//
// "Test 8k + j = seed pair j rotated by k * 11.25 degrees" means, per point,
// t_k = round(R_k q) for one real seed point q. The checked-in table only
// holds the rounded points, so the test asks: is there a q with
// round(R_k q) = t_k for every k at once? Each k confines q to a unit square
// turned by -k * 11.25 degrees; q exists iff their intersection (a convex
// polygon, clipped here half-plane by half-plane) is not empty.

using Poly = std::vector<std::array<double, 2>>;

// Keep the part of `poly` with a x + b y <= c (a small slack for rounding).
Poly clip(const Poly& poly, double a, double b, double c) {
  constexpr double kSlack = 1e-9;
  Poly out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % n];
    const double fp = a * p[0] + b * p[1] - c - kSlack, fq = a * q[0] + b * q[1] - c - kSlack;
    if (fp <= 0) out.push_back(p);
    if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) {
      const double t = fp / (fp - fq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  return out;
}

double area(const Poly& poly) {
  double s = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    s += p[0] * q[1] - p[1] * q[0];
  }
  return std::abs(s) / 2;
}

// Region of seeds q with round(R(angle_i) q) == pts[i] for every i.
Poly seed_region(const std::vector<P>& pts, const std::vector<double>& angles_deg) {
  Poly poly = {{-20, -20}, {20, -20}, {20, 20}, {-20, 20}};
  for (size_t i = 0; i < pts.size() && !poly.empty(); ++i) {
    const double t = angles_deg[i] * kPi / 180.0, c = std::cos(t), s = std::sin(t);
    // x' = c x - s y in [px - 0.5, px + 0.5]; y' = s x + c y in [py - 0.5, py + 0.5].
    poly = clip(poly, c, -s, pts[i].x + 0.5);
    poly = clip(poly, -c, s, -(pts[i].x - 0.5));
    poly = clip(poly, s, c, pts[i].y + 0.5);
    poly = clip(poly, -s, -c, -(pts[i].y - 0.5));
  }
  return poly;
}

// Per coordinate, round(R q) and R round(q) differ by at most
// 0.5 (the final rounding) + 0.5 (|cos| + |sin|) (the seed's own rounding,
// turned), i.e. up to 1.207 at 45 degrees.
double rounding_bound(double deg) {
  const double t = deg * kPi / 180.0;
  return 0.5 + 0.5 * (std::abs(std::cos(t)) + std::abs(std::sin(t))) + 1e-9;
}

// ---------------------------------------------------------------- RS-BRIEF

TEST(RsBriefPattern, ExactFourFoldSymmetry) {
  // Test 8(k + 8) + j is the quarter turn (x, y) -> (-y, x) of test 8k + j,
  // for all 32 k (k + 8 taken mod 32, so four turns come back to the start).
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 8; ++j) {
      const auto& t = tables::kRsBriefTests[8 * k + j];
      const auto& u = tables::kRsBriefTests[8 * ((k + 8) % 32) + j];
      EXPECT_EQ(u[0], -t[1]) << "k " << k << " j " << j;
      EXPECT_EQ(u[1], t[0]) << "k " << k << " j " << j;
      EXPECT_EQ(u[2], -t[3]) << "k " << k << " j " << j;
      EXPECT_EQ(u[3], t[2]) << "k " << k << " j " << j;
    }
  // Hand-checked: test 0 {-9, 2, 2, 0} turns into test 64 {-2, -9, 0, 2}.
  EXPECT_EQ(tables::kRsBriefTests[64][0], -2);
  EXPECT_EQ(tables::kRsBriefTests[64][1], -9);
  EXPECT_EQ(tables::kRsBriefTests[64][2], 0);
  EXPECT_EQ(tables::kRsBriefTests[64][3], 2);
}

TEST(RsBriefPattern, RowsAreRotationsOfTheSeedPairs) {
  // Against the rounded seed (row j) turned in floating point. "Within one
  // pixel" does NOT hold in general: the seed itself was rounded before it
  // became row j, so the exact bound is rounding_bound (1.207 at 45 deg); the
  // checked-in table reaches 1.078.
  double worst = 0;
  for (int k = 0; k < 32; ++k) {
    const double deg = k * 11.25, t = deg * kPi / 180.0, c = std::cos(t), s = std::sin(t);
    for (int j = 0; j < 8; ++j)
      for (int pt = 0; pt < 2; ++pt) {
        const double x = tables::kRsBriefTests[j][2 * pt], y = tables::kRsBriefTests[j][2 * pt + 1];
        const double ex = x * c - y * s, ey = x * s + y * c;
        const double dx = std::abs(tables::kRsBriefTests[8 * k + j][2 * pt] - ex);
        const double dy = std::abs(tables::kRsBriefTests[8 * k + j][2 * pt + 1] - ey);
        worst = std::max({worst, dx, dy});
        EXPECT_LE(dx, rounding_bound(deg)) << "k " << k << " j " << j << " point " << pt;
        EXPECT_LE(dy, rounding_bound(deg)) << "k " << k << " j " << j << " point " << pt;
      }
  }
  EXPECT_LT(worst, 1.21);
}

TEST(RsBriefPattern, OneRealSeedExplainsAll32Rotations) {
  // The exact statement: for every j and both points there is a real seed q
  // with round(R(k * 11.25) q) equal to the table for all k = 0..31.
  for (int j = 0; j < 8; ++j)
    for (int pt = 0; pt < 2; ++pt) {
      std::vector<P> pts;
      std::vector<double> angles;
      for (int k = 0; k < 32; ++k) {
        const auto& t = tables::kRsBriefTests[8 * k + j];
        pts.push_back(pt == 0 ? s_point(t) : d_point(t));
        angles.push_back(k * 11.25);
      }
      const Poly region = seed_region(pts, angles);
      EXPECT_GE(region.size(), 3u) << "no seed fits pair " << j << " point " << pt;
      EXPECT_GT(area(region), 0.0) << "pair " << j << " point " << pt;
      // The seed is not far from its rounding (row j).
      for (const auto& v : region) {
        EXPECT_LE(std::abs(v[0] - pts[0].x), 0.5 + 1e-6);
        EXPECT_LE(std::abs(v[1] - pts[0].y), 0.5 + 1e-6);
      }
    }
  // The check can fail: an altered rotation has no common seed.
  std::vector<P> pts;
  std::vector<double> angles;
  for (int k = 0; k < 32; ++k) {
    pts.push_back(s_point(tables::kRsBriefTests[8 * k]));
    angles.push_back(k * 11.25);
  }
  pts[3].x += 1;
  EXPECT_TRUE(seed_region(pts, angles).size() < 3 || area(seed_region(pts, angles)) < 1e-6);
}

TEST(RsBriefPattern, InsideRadius15) {
  // Radius 15 + 4 (the 9x9 window) = 19 = kFeatureBorder (docs/spec.md, 8):
  // every test point, smoothed (radius 3), stays inside the image.
  static_assert(tables::kFeatureBorder == 19);
  for (int i = 0; i < 256; ++i) {
    const auto& t = tables::kRsBriefTests[i];
    EXPECT_LE(t[0] * t[0] + t[1] * t[1], 225) << "test " << i;
    EXPECT_LE(t[2] * t[2] + t[3] * t[3], 225) << "test " << i;
  }
}

TEST(RsBriefPattern, NoDegenerateOrRepeatedTests) {
  for (int i = 0; i < 256; ++i) {
    const auto& a = tables::kRsBriefTests[i];
    EXPECT_FALSE(a[0] == a[2] && a[1] == a[3]) << "test " << i << " compares a point with itself";
    for (int k = i + 1; k < 256; ++k) {
      const auto& b = tables::kRsBriefTests[k];
      EXPECT_FALSE(same_test(a, b)) << "tests " << i << " and " << k << " are equal";
      EXPECT_FALSE(swapped_test(a, b)) << "tests " << i << " and " << k << " are swapped";
    }
  }
}

// ---------------------------------------------------------------- steered BRIEF

TEST(OrbPattern, BinsAreRotationsOfTheBaseTable) {
  double worst = 0;
  for (int b = 0; b < tables::kOrbBins; ++b) {
    const double deg = b * 12.0, t = deg * kPi / 180.0, c = std::cos(t), s = std::sin(t);
    for (int i = 0; i < 256; ++i)
      for (int pt = 0; pt < 2; ++pt) {
        const double x = tables::kOrbTests[0][i][2 * pt], y = tables::kOrbTests[0][i][2 * pt + 1];
        const double dx = std::abs(tables::kOrbTests[b][i][2 * pt] - (x * c - y * s));
        const double dy = std::abs(tables::kOrbTests[b][i][2 * pt + 1] - (x * s + y * c));
        worst = std::max({worst, dx, dy});
        ASSERT_LE(dx, rounding_bound(deg)) << "bin " << b << " test " << i << " point " << pt;
        ASSERT_LE(dy, rounding_bound(deg)) << "bin " << b << " test " << i << " point " << pt;
      }
  }
  EXPECT_LT(worst, 1.21);  // the checked-in table reaches 1.131
}

TEST(OrbPattern, OneRealSeedExplainsAll30Rotations) {
  std::vector<double> angles;
  for (int b = 0; b < tables::kOrbBins; ++b) angles.push_back(b * 12.0);
  for (int i = 0; i < 256; ++i)
    for (int pt = 0; pt < 2; ++pt) {
      std::vector<P> pts;
      for (int b = 0; b < tables::kOrbBins; ++b)
        pts.push_back(pt == 0 ? s_point(tables::kOrbTests[b][i]) : d_point(tables::kOrbTests[b][i]));
      const Poly region = seed_region(pts, angles);
      ASSERT_GE(region.size(), 3u) << "no seed fits test " << i << " point " << pt;
      ASSERT_GT(area(region), 0.0) << "test " << i << " point " << pt;
    }
}

TEST(OrbPattern, InsideRadius15AndBaseNotDegenerate) {
  for (int b = 0; b < tables::kOrbBins; ++b)
    for (int i = 0; i < 256; ++i) {
      const auto& t = tables::kOrbTests[b][i];
      ASSERT_LE(t[0] * t[0] + t[1] * t[1], 225) << "bin " << b << " test " << i;
      ASSERT_LE(t[2] * t[2] + t[3] * t[3], 225) << "bin " << b << " test " << i;
    }
  // No test compares a pixel with itself in any bin (the generator redraws
  // pairs that collapse in some rotation), and the base table (bin 0) has no
  // repeated or swapped tests.
  for (int b = 0; b < tables::kOrbBins; ++b)
    for (int i = 0; i < 256; ++i) {
      const auto& t = tables::kOrbTests[b][i];
      EXPECT_FALSE(t[0] == t[2] && t[1] == t[3]) << "bin " << b << " test " << i;
    }
  for (int i = 0; i < 256; ++i)
    for (int k = i + 1; k < 256; ++k) {
      EXPECT_FALSE(same_test(tables::kOrbTests[0][i], tables::kOrbTests[0][k])) << i << " " << k;
      EXPECT_FALSE(swapped_test(tables::kOrbTests[0][i], tables::kOrbTests[0][k])) << i << " " << k;
    }
}

// ---------------------------------------------------------------- orientation constants

TEST(OrientTables, TanThresholds) {
  for (int i = 0; i < 8; ++i) {
    const double v = std::tan((i + 0.5) * 11.25 * kPi / 180.0) * 4096.0;
    EXPECT_EQ(tables::kOrientTanQ12[i], static_cast<int32_t>(std::floor(v + 0.5))) << i;
    if (i > 0) {
      EXPECT_LT(tables::kOrientTanQ12[i - 1], tables::kOrientTanQ12[i]) << i;
    }
  }
  // Hand-worked ends: tan(5.625 deg) * 4096 = 403.4, tan(84.375 deg) * 4096 = 41587.1.
  EXPECT_EQ(tables::kOrientTanQ12[0], 403);
  EXPECT_EQ(tables::kOrientTanQ12[7], 41587);
}

TEST(OrientTables, OrbBoundaries) {
  for (int i = 0; i < tables::kOrbBins; ++i) {
    const double a = (i + 0.5) * 12.0 * kPi / 180.0;
    EXPECT_EQ(tables::kOrbBoundaryQ14[i][0], gen::round_symmetric(std::cos(a) * 16384.0)) << i;
    EXPECT_EQ(tables::kOrbBoundaryQ14[i][1], gen::round_symmetric(std::sin(a) * 16384.0)) << i;
  }
}

// ---------------------------------------------------------------- the generator

// The numbers of docs/spec.md and of the register map in the header of
// rtl/eslam_regfile.sv, written out by hand: the generator must produce them
// (a test that read its expectations from the generator could not fail).
struct SpecConstant {
  const char* name;
  int64_t value;
};
constexpr SpecConstant kSpecConstants[] = {
    {"PYRAMID_LEVELS", 4},
    {"FAST_THRESHOLD_DEFAULT", 20},
    {"FAST_THRESHOLD_LOW_DEFAULT", 7},
    {"MAX_FEATURES", 1024},
    {"FEATURE_BORDER", 19},
    {"HARRIS_SHIFT", 11},
    {"HARRIS_K_Q10", 41},
    {"SMOOTH_SHIFT", 16},
    {"ORIENT_RADIUS", 15},
    {"RSBRIEF_BINS", 32},
    {"ORB_BINS", 30},
    {"DESCRIPTOR_BITS", 256},
    {"IMAGE_MIN_WIDTH", 64},
    {"IMAGE_MIN_HEIGHT", 64},
    {"IMAGE_MAX_WIDTH", 1280},
    {"IMAGE_MAX_HEIGHT", 1024},
    {"BUFFER_ALIGN_BYTES", 8},
    {"DESCRIPTOR_BYTES", 32},
    {"MATCH_CACHE_SIZE", 1024},
    {"MATCH_LANES", 8},
    {"MATCH_MAX_CELLS", 1024},
};

struct SpecRegister {
  const char* name;
  uint32_t offset;
  gen::Access access;
  uint32_t reset;
  int bits;
};
constexpr gen::Access kRO = gen::Access::kReadOnly, kRW = gen::Access::kReadWrite,
                      kW1C = gen::Access::kWriteOneToClear, kWO = gen::Access::kWritePulse;
constexpr SpecRegister kSpecRegisters[] = {
    {"ID", 0x000, kRO, 0x45534C4Du, 32},
    {"VERSION", 0x004, kRO, 0x00010002u, 32},
    {"CTRL", 0x008, kWO, 0, 1},
    {"STATUS", 0x00C, kRO, 0, 3},
    {"IRQ_ENABLE", 0x010, kRW, 0, 4},
    {"IRQ_STATUS", 0x014, kW1C, 0, 4},
    {"ERROR_FLAGS", 0x018, kRO, 0, 10},
    {"IMAGE_BASE", 0x020, kRW, 0, 32},
    {"IMAGE_STRIDE", 0x024, kRW, 0, 16},
    {"IMAGE_WIDTH", 0x028, kRW, 0, 12},
    {"IMAGE_HEIGHT", 0x02C, kRW, 0, 12},
    {"SCRATCH_BASE", 0x030, kRW, 0, 32},
    {"SCRATCH_SIZE", 0x034, kRW, 0, 32},
    {"RESULT_BASE", 0x038, kRW, 0, 32},
    {"RESULT_SIZE", 0x03C, kRW, 0, 32},
    {"FAST_THRESHOLD", 0x040, kRW, 0x0714, 16},
    {"MAX_FEATURES", 0x044, kRW, 1024, 12},
    {"FEATURE_COUNT", 0x048, kRO, 0, 12},
    {"CYCLES", 0x04C, kRO, 0, 32},
    {"MATCH_CTRL", 0x080, kWO, 0, 1},
    {"MATCH_STATUS", 0x084, kRO, 0, 3},
    {"MATCH_ERROR_FLAGS", 0x088, kRO, 0, 11},
    {"QUERY_SOURCE", 0x08C, kRW, 0, 1},
    {"MAP_BASE", 0x090, kRW, 0, 32},
    {"MAP_STRIDE", 0x094, kRW, 0, 16},
    {"MAP_COUNT", 0x098, kRW, 0, 24},
    {"QUERY_BASE", 0x0A0, kRW, 0, 32},
    {"QUERY_STRIDE", 0x0A4, kRW, 0, 16},
    {"QUERY_COUNT", 0x0A8, kRW, 0, 12},
    {"MATCH_RESULT_BASE", 0x0B0, kRW, 0, 32},
    {"MATCH_RESULT_SIZE", 0x0B4, kRW, 0, 32},
    {"MATCH_COUNT", 0x0B8, kRO, 0, 12},
    {"MATCH_CYCLES", 0x0BC, kRO, 0, 32},
    {"MATCH_GUIDE", 0x0C0, kRW, 0, 24},
    {"MATCH_WINDOW", 0x0C4, kRW, 0, 32},
};

struct SpecField {
  const char* reg;
  const char* name;
  int lsb, bits;
};
constexpr SpecField kSpecFields[] = {
    {"VERSION", "MINOR", 0, 16},
    {"VERSION", "MAJOR", 16, 16},
    {"CTRL", "START", 0, 1},
    {"STATUS", "BUSY", 0, 1},
    {"STATUS", "DONE", 1, 1},
    {"STATUS", "ERROR", 2, 1},
    {"IRQ_ENABLE", "DONE", 0, 1},
    {"IRQ_ENABLE", "ERROR", 1, 1},
    {"IRQ_ENABLE", "MATCH_DONE", 2, 1},
    {"IRQ_ENABLE", "MATCH_ERROR", 3, 1},
    {"IRQ_STATUS", "DONE", 0, 1},
    {"IRQ_STATUS", "ERROR", 1, 1},
    {"IRQ_STATUS", "MATCH_DONE", 2, 1},
    {"IRQ_STATUS", "MATCH_ERROR", 3, 1},
    {"ERROR_FLAGS", "BAD_SIZE", 0, 1},
    {"ERROR_FLAGS", "BAD_ALIGN", 1, 1},
    {"ERROR_FLAGS", "BAD_N", 2, 1},
    {"ERROR_FLAGS", "BAD_THRESHOLD", 3, 1},
    {"ERROR_FLAGS", "AXI_READ_ERROR", 4, 1},
    {"ERROR_FLAGS", "AXI_WRITE_ERROR", 5, 1},
    {"ERROR_FLAGS", "RESULT_TRUNCATED", 6, 1},
    {"ERROR_FLAGS", "START_WHILE_BUSY", 7, 1},
    {"ERROR_FLAGS", "SCRATCH_TOO_SMALL", 8, 1},
    {"ERROR_FLAGS", "BAD_RANGE", 9, 1},
    {"FAST_THRESHOLD", "MAIN", 0, 8},
    {"FAST_THRESHOLD", "FALLBACK", 8, 8},
    {"MATCH_CTRL", "START", 0, 1},
    {"MATCH_STATUS", "BUSY", 0, 1},
    {"MATCH_STATUS", "DONE", 1, 1},
    {"MATCH_STATUS", "ERROR", 2, 1},
    {"MATCH_ERROR_FLAGS", "BAD_ALIGN", 0, 1},
    {"MATCH_ERROR_FLAGS", "BAD_QUERY_COUNT", 1, 1},
    {"MATCH_ERROR_FLAGS", "AXI_READ_ERROR", 2, 1},
    {"MATCH_ERROR_FLAGS", "AXI_WRITE_ERROR", 3, 1},
    {"MATCH_ERROR_FLAGS", "RESULT_TRUNCATED", 4, 1},
    {"MATCH_ERROR_FLAGS", "EXTRACTION_FAILED", 5, 1},
    {"MATCH_ERROR_FLAGS", "START_WHILE_BUSY", 6, 1},
    {"MATCH_ERROR_FLAGS", "BAD_RANGE", 7, 1},
    {"MATCH_ERROR_FLAGS", "BAD_GRID", 8, 1},
    {"MATCH_ERROR_FLAGS", "BAD_MAP", 9, 1},
    {"MATCH_ERROR_FLAGS", "BAD_QUERY_LEVEL", 10, 1},
    {"QUERY_SOURCE", "MEMORY", 0, 1},
    {"MATCH_GUIDE", "GUIDED", 0, 1},
    {"MATCH_GUIDE", "CELL_SHIFT", 4, 3},
    {"MATCH_GUIDE", "CELLS_X", 8, 8},
    {"MATCH_GUIDE", "CELLS_Y", 16, 8},
    {"MATCH_WINDOW", "R0", 0, 8},
    {"MATCH_WINDOW", "R1", 8, 8},
    {"MATCH_WINDOW", "R2", 16, 8},
    {"MATCH_WINDOW", "R3", 24, 8},
};

TEST(Generator, ConstantsAreTheSpecsNumbers) {
  const gen::Tables a = gen::generate_tables();
  ASSERT_EQ(a.constants.size(), std::size(kSpecConstants));
  for (size_t i = 0; i < a.constants.size(); ++i) {
    EXPECT_EQ(a.constants[i].name, kSpecConstants[i].name) << "constant " << i;
    EXPECT_EQ(a.constants[i].value, kSpecConstants[i].value) << kSpecConstants[i].name;
  }
  // The checked-in header holds them too (the model compiles against it).
  const SpecConstant header[] = {
      {"PYRAMID_LEVELS", tables::kPyramidLevels},
      {"FAST_THRESHOLD_DEFAULT", tables::kFastThresholdDefault},
      {"FAST_THRESHOLD_LOW_DEFAULT", tables::kFastThresholdLowDefault},
      {"MAX_FEATURES", tables::kMaxFeatures},
      {"FEATURE_BORDER", tables::kFeatureBorder},
      {"IMAGE_MIN_WIDTH", tables::kImageMinWidth},
      {"IMAGE_MAX_WIDTH", tables::kImageMaxWidth},
      {"IMAGE_MIN_HEIGHT", tables::kImageMinHeight},
      {"IMAGE_MAX_HEIGHT", tables::kImageMaxHeight},
      {"DESCRIPTOR_BYTES", tables::kDescriptorBytes},
  };
  for (const SpecConstant& h : header) {
    const auto spec =
        std::find_if(std::begin(kSpecConstants), std::end(kSpecConstants),
                     [&](const SpecConstant& c) { return std::string(c.name) == h.name; });
    ASSERT_NE(spec, std::end(kSpecConstants)) << h.name;
    EXPECT_EQ(h.value, spec->value) << h.name;
  }
  EXPECT_EQ(tables::kFeatureRecordBytes, 48);
  EXPECT_EQ(tables::kMatchRecordBytes, 8);
  EXPECT_EQ(tables::kGuidedEntryBytes, 40);
  EXPECT_EQ(tables::kGuidedEntryUOffset, 32);
  EXPECT_EQ(tables::kGuidedEntryLevelHiOffset, 37);
}

TEST(Generator, RegisterMapIsTheSpecsMap) {
  const gen::Tables a = gen::generate_tables();
  EXPECT_EQ(a.reg_addr_bits, 12);
  ASSERT_EQ(a.registers.size(), std::size(kSpecRegisters));
  struct GenField {
    std::string reg, name;
    int lsb, bits;
  };
  std::vector<GenField> fields;
  for (size_t i = 0; i < a.registers.size(); ++i) {
    const gen::Register& g = a.registers[i];
    const SpecRegister& w = kSpecRegisters[i];
    EXPECT_EQ(g.name, w.name) << "register " << i;
    EXPECT_EQ(g.offset, w.offset) << w.name;
    EXPECT_EQ(static_cast<int>(g.access), static_cast<int>(w.access)) << w.name;
    EXPECT_EQ(g.reset, w.reset) << w.name;
    EXPECT_EQ(g.bits, w.bits) << w.name;
    for (const auto& f : g.fields) fields.push_back({g.name, f.name, f.lsb, f.bits});
  }
  ASSERT_EQ(fields.size(), std::size(kSpecFields));
  for (size_t i = 0; i < fields.size(); ++i) {
    const SpecField& w = kSpecFields[i];
    EXPECT_EQ(fields[i].reg, w.reg) << "field " << i;
    EXPECT_EQ(fields[i].name, w.name) << "field " << i;
    EXPECT_EQ(fields[i].lsb, w.lsb) << w.reg << "." << w.name;
    EXPECT_EQ(fields[i].bits, w.bits) << w.reg << "." << w.name;
  }
  // The checked-in header: the same offsets, values and masks (a few by name).
  EXPECT_EQ(tables::kRegVersion, 0x004u);
  EXPECT_EQ(tables::kRegVersionReset, 0x00010002u);
  EXPECT_EQ(tables::kRegIdReset, 0x45534C4Du);
  EXPECT_EQ(tables::kRegFastThresholdReset, 0x0714u);
  EXPECT_EQ(tables::kRegMaxFeaturesReset, 1024u);
  EXPECT_EQ(tables::kRegMaxFeaturesMask, 0xFFFu);
  EXPECT_EQ(tables::kRegImageStrideMask, 0xFFFFu);
  EXPECT_EQ(tables::kRegErrorFlagsMask, 0x3FFu);
  EXPECT_EQ(tables::kRegMatchErrorFlagsMask, 0x7FFu);
  EXPECT_EQ(tables::kRegFastThresholdFallbackMask, 0xFF00u);
}

TEST(Generator, DeterministicAndEqualToCheckedInTables) {
  const gen::Tables a = gen::generate_tables();
  const gen::Tables b = gen::generate_tables();
  ASSERT_EQ(a.constants.size(), b.constants.size());
  for (size_t i = 0; i < a.constants.size(); ++i) {
    EXPECT_EQ(a.constants[i].name, b.constants[i].name);
    EXPECT_EQ(a.constants[i].value, b.constants[i].value);
    EXPECT_EQ(a.constants[i].doc, b.constants[i].doc);
  }
  EXPECT_EQ(a.rsbrief_seed, b.rsbrief_seed);
  EXPECT_EQ(a.orb_seed, b.orb_seed);
  EXPECT_TRUE(a.rsbrief == b.rsbrief);
  EXPECT_EQ(a.orient_tan_q12, b.orient_tan_q12);
  EXPECT_EQ(a.gauss_weights, b.gauss_weights);
  EXPECT_TRUE(a.orb == b.orb);
  EXPECT_EQ(a.orb_boundary_q14, b.orb_boundary_q14);
  ASSERT_EQ(a.feature_record.size(), b.feature_record.size());
  for (size_t i = 0; i < a.feature_record.size(); ++i) {
    EXPECT_EQ(a.feature_record[i].name, b.feature_record[i].name);
    EXPECT_EQ(a.feature_record[i].bits, b.feature_record[i].bits);
  }
  ASSERT_EQ(a.match_record.size(), b.match_record.size());
  for (size_t i = 0; i < a.match_record.size(); ++i) {
    EXPECT_EQ(a.match_record[i].name, b.match_record[i].name);
    EXPECT_EQ(a.match_record[i].bits, b.match_record[i].bits);
  }

  // The model reads common/tables.h: it holds these very numbers.
  ASSERT_EQ(a.rsbrief.size(), 256u);
  for (int i = 0; i < 256; ++i) {
    const auto& t = tables::kRsBriefTests[i];
    EXPECT_TRUE((a.rsbrief[i] == gen::Test{t[0], t[1], t[2], t[3]})) << "RS-BRIEF test " << i;
  }
  ASSERT_EQ(a.orb.size(), 30u);
  for (int bin = 0; bin < 30; ++bin) {
    ASSERT_EQ(a.orb[bin].size(), 256u);
    for (int i = 0; i < 256; ++i) {
      const auto& t = tables::kOrbTests[bin][i];
      ASSERT_TRUE((a.orb[bin][i] == gen::Test{t[0], t[1], t[2], t[3]})) << bin << " " << i;
    }
  }
  for (int i = 0; i < 8; ++i) EXPECT_EQ(a.orient_tan_q12[i], tables::kOrientTanQ12[i]);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(a.gauss_weights[i], tables::kGaussWeights[i]);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(a.orb_boundary_q14[i][0], tables::kOrbBoundaryQ14[i][0]);
    EXPECT_EQ(a.orb_boundary_q14[i][1], tables::kOrbBoundaryQ14[i][1]);
  }
  auto constant = [&](const std::string& name) -> int64_t {
    for (const auto& c : a.constants)
      if (c.name == name) return c.value;
    ADD_FAILURE() << "no constant " << name;
    return -1;
  };
  EXPECT_EQ(constant("FEATURE_BORDER"), tables::kFeatureBorder);
  EXPECT_EQ(constant("ORIENT_RADIUS"), tables::kOrientRadius);
  EXPECT_EQ(constant("RSBRIEF_BINS"), tables::kRsbriefBins);
  EXPECT_EQ(constant("ORB_BINS"), tables::kOrbBins);
  EXPECT_EQ(constant("MAX_FEATURES"), tables::kMaxFeatures);
}

TEST(Generator, RoundSymmetric) {
  // Half away from zero, symmetric about 0.
  EXPECT_EQ(gen::round_symmetric(-2.5), -3);
  EXPECT_EQ(gen::round_symmetric(2.5), 3);
  EXPECT_EQ(gen::round_symmetric(-0.4), 0);
  EXPECT_EQ(gen::round_symmetric(0.4), 0);
  EXPECT_EQ(gen::round_symmetric(0.5), 1);
  EXPECT_EQ(gen::round_symmetric(-0.5), -1);
  EXPECT_EQ(gen::round_symmetric(1.4999), 1);
  EXPECT_EQ(gen::round_symmetric(-1.5001), -2);
  EXPECT_EQ(gen::round_symmetric(0.0), 0);
  for (double v = -20; v <= 20; v += 0.125)
    EXPECT_EQ(gen::round_symmetric(-v), -gen::round_symmetric(v)) << v;
}

TEST(Generator, SplitMix64ReferenceOutputs) {
  // The published SplitMix64 sequence for seed 0.
  gen::SplitMix64 r(0);
  EXPECT_EQ(r.next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(r.next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(r.next(), 0x06C45D188009454Full);
  gen::SplitMix64 u(123);
  for (int i = 0; i < 10000; ++i) {
    const double x = u.uniform();
    ASSERT_GT(x, 0.0);
    ASSERT_LT(x, 1.0);
  }
}

}  // namespace
}  // namespace eslam
