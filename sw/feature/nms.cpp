#include "feature/nms.h"

#include <cstddef>
#include <limits>

namespace eslam {

std::vector<Corner> suppress_non_maxima(const std::vector<Corner>& corners, int width, int height,
                                        int margin) {
  constexpr int64_t kNone = std::numeric_limits<int64_t>::min();
  // Score grid with a one-pixel frame so neighbours never leave it.
  const int gw = width + 2;
  std::vector<int64_t> grid(static_cast<size_t>(gw) * (height + 2), kNone);
  auto cell = [&](int x, int y) -> int64_t& { return grid[static_cast<size_t>(y + 1) * gw + x + 1]; };
  // key = strong * 2^32 + score: orders (strong, score) lexicographically.
  auto key = [](const Corner& c) { return (c.strong ? (int64_t{1} << 32) : 0) + c.score; };
  for (const Corner& c : corners) cell(c.x, c.y) = key(c);

  std::vector<Corner> out;
  for (const Corner& c : corners) {
    if (c.x < margin || c.y < margin || c.x >= width - margin || c.y >= height - margin) continue;
    const int64_t s = key(c);
    bool keep = true;
    for (int dy = -1; dy <= 1 && keep; ++dy)
      for (int dx = -1; dx <= 1 && keep; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int64_t q = cell(c.x + dx, c.y + dy);
        if (q == kNone) continue;
        const bool before = dy < 0 || (dy == 0 && dx < 0);
        keep = before ? s > q : s >= q;
      }
    if (keep) out.push_back(c);
  }
  return out;
}

}  // namespace eslam
