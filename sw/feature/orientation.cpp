#include "feature/orientation.h"

#include <cstdlib>

#include "common/tables.h"
#include "feature/vector_clones.h"

namespace eslam {

int orientation_patch_half_width(int dy) { return tables::kOrientHalfWidth[std::abs(dy)]; }

namespace {

// The patch row at |dy| as two weight rows over dx = -16 .. 15 (32 columns,
// dx = -16 always outside): 1 and dx inside the patch, 0 outside, so that a
// row's sum and first moment are two fixed-length dot products.
constexpr int kPatchColumns = 32;
struct PatchWeights {
  int16_t one[16][kPatchColumns];
  int16_t dx[16][kPatchColumns];
};

constexpr PatchWeights make_patch_weights() {
  PatchWeights p{};
  for (int a = 0; a < 16; ++a)
    for (int k = 0; k < kPatchColumns; ++k) {
      const int dx = k - kPatchColumns / 2;
      const bool inside = -tables::kOrientHalfWidth[a] <= dx && dx <= tables::kOrientHalfWidth[a];
      p.one[a][k] = inside ? 1 : 0;
      p.dx[a][k] = static_cast<int16_t>(inside ? dx : 0);
    }
  return p;
}
constexpr PatchWeights kPatch = make_patch_weights();
static_assert(tables::kOrientRadius == 15 && tables::kOrientHalfWidth[0] < kPatchColumns / 2);

}  // namespace

ESLAM_VECTOR_CLONES Moments centroid_moments(const GreyImage& smoothed, int x, int y) {
  constexpr int r = tables::kOrientRadius;
  // |m10|, |m01| < 2^21 and every row sum < 2^13, so 32 bits hold them.
  int32_t m10 = 0, m01 = 0;
  for (int dy = -r; dy <= r; ++dy) {
    const uint8_t* row = smoothed.row(y + dy) + x - kPatchColumns / 2;
    const int16_t* one = kPatch.one[std::abs(dy)];
    const int16_t* wx = kPatch.dx[std::abs(dy)];
    int32_t row_sum = 0, row_x = 0;
    for (int k = 0; k < kPatchColumns; ++k) {
      const int16_t v = row[k];
      row_sum += one[k] * v;
      row_x += wx[k] * v;
    }
    m10 += row_x;
    m01 += dy * row_sum;
  }
  Moments m;
  m.m10 = m10;
  m.m01 = m01;
  return m;
}

int rsbrief_orientation_bin(const Moments& m) {
  const int64_t u = m.m10, v = m.m01;
  if (u == 0 && v == 0) return 0;
  int q;
  int64_t a, b;
  if (u > 0 && v >= 0) {
    q = 0, a = u, b = v;
  } else if (u <= 0 && v > 0) {
    q = 1, a = v, b = -u;
  } else if (u < 0 && v <= 0) {
    q = 2, a = -u, b = -v;
  } else {
    q = 3, a = -v, b = u;
  }
  int r = 0;
  for (int i = 0; i < 8; ++i) r += (b * 4096 >= a * tables::kOrientTanQ12[i]) ? 1 : 0;
  return (8 * q + r) % tables::kRsbriefBins;
}

int steered_orientation_bin(const Moments& m) {
  if (m.m10 == 0 && m.m01 == 0) return 0;
  constexpr int n = tables::kOrbBins;
  auto cross = [&](int i) {
    const auto& bnd = tables::kOrbBoundaryQ14[i % n];
    return bnd[0] * m.m01 - bnd[1] * m.m10;
  };
  for (int i = 0; i < n; ++i)
    if (cross(i) >= 0 && cross(i + 1) < 0) return (i + 1) % n;
  return 0;  // unreachable: consecutive boundary rays partition the plane
}

}  // namespace eslam
