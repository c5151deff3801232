#include "feature/nms.h"

#include <algorithm>
#include <cstddef>

namespace eslam {

std::vector<Corner> suppress_non_maxima(const std::vector<Corner>& corners, int width, int height,
                                        int margin) {
  // key = strong * 2^32 + score: orders (strong, score) lexicographically.
  auto key = [](const Corner& c) { return (c.strong ? (int64_t{1} << 32) : 0) + c.score; };
  // Corners come in raster order, so each row is a sorted run: row_begin[y]
  // is the index of the first corner of row y (or later), and the neighbours
  // of a corner are found by walking a pointer along the rows above and below.
  std::vector<size_t> row_begin(static_cast<size_t>(height) + 1, corners.size());
  for (size_t i = corners.size(); i-- > 0;) row_begin[corners[i].y] = i;
  for (int y = height - 1; y >= 0; --y) row_begin[y] = std::min(row_begin[y], row_begin[y + 1]);

  std::vector<Corner> out;
  for (int y = margin; y < height - margin; ++y) {
    const size_t begin = row_begin[y], end = row_begin[y + 1];
    // Pointers into the rows above and below, advanced monotonically with x.
    size_t up = y > 0 ? row_begin[y - 1] : begin, up_end = begin;
    size_t dn = end, dn_end = y + 1 < height ? row_begin[y + 2] : end;
    for (size_t i = begin; i < end; ++i) {
      const Corner& c = corners[i];
      if (c.x < margin || c.x >= width - margin) continue;
      const int64_t s = key(c);
      bool keep = true;
      // Left and right neighbours in the same row.
      if (i > begin && corners[i - 1].x == c.x - 1) keep = keep && s > key(corners[i - 1]);
      if (i + 1 < end && corners[i + 1].x == c.x + 1) keep = keep && s >= key(corners[i + 1]);
      // Row above (comes before: strictly greater), row below (>=).
      while (up < up_end && corners[up].x < c.x - 1) ++up;
      for (size_t j = up; keep && j < up_end && corners[j].x <= c.x + 1; ++j) keep = s > key(corners[j]);
      while (dn < dn_end && corners[dn].x < c.x - 1) ++dn;
      for (size_t j = dn; keep && j < dn_end && corners[j].x <= c.x + 1; ++j) keep = s >= key(corners[j]);
      if (keep) out.push_back(c);
    }
  }
  return out;
}

}  // namespace eslam
