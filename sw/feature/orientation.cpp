#include "feature/orientation.h"

#include <cstdlib>

#include "common/tables.h"

namespace eslam {

int orientation_patch_half_width(int dy) { return tables::kOrientHalfWidth[std::abs(dy)]; }

Moments centroid_moments(const GreyImage& smoothed, int x, int y) {
  constexpr int r = tables::kOrientRadius;
  Moments m;
  for (int dy = -r; dy <= r; ++dy) {
    const int u = tables::kOrientHalfWidth[std::abs(dy)];
    const uint8_t* row = smoothed.row(y + dy) + x;
    int64_t row_sum = 0, row_x = 0;
    for (int dx = -u; dx <= u; ++dx) {
      row_sum += row[dx];
      row_x += int64_t{dx} * row[dx];
    }
    m.m10 += row_x;
    m.m01 += dy * row_sum;
  }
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
