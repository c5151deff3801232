#include "feature/nms.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace eslam {

std::vector<Corner> suppress_non_maxima(const std::vector<Corner>& corners, int width, int height,
                                        int margin) {
  // key = strong * 2^32 + score: orders (strong, score) lexicographically.
  auto key = [](const Corner& c) { return (c.strong ? (int64_t{1} << 32) : 0) + c.score; };
  // Below every key, so that a pixel without a corner never suppresses.
  constexpr int64_t kNone = std::numeric_limits<int64_t>::min();
  // Corners come in raster order, so each row is a run. The keys of the runs
  // of rows y - 1, y and y + 1 are written into three dense rows (row r in
  // slot r mod 3, one column of kNone either side), so that the 8 neighbours
  // of a corner are 8 loads and the test has no branch; a run's keys are
  // cleared again when the run is no longer next to the row being tested.
  struct Run {
    size_t begin, end;
    int y;
  };
  std::vector<Run> runs;
  runs.reserve(static_cast<size_t>(height));
  for (size_t i = 0; i < corners.size();) {
    size_t e = i;
    while (e < corners.size() && corners[e].y == corners[i].y) ++e;
    runs.push_back({i, e, corners[i].y});
    i = e;
  }
  const size_t stride = static_cast<size_t>(width) + 2;
  std::vector<int64_t> dense(3 * stride, kNone);
  auto row_keys = [&](int y) { return &dense[static_cast<size_t>((y % 3 + 3) % 3) * stride + 1]; };
  auto write = [&](const Run& r, bool set) {
    int64_t* k = row_keys(r.y);
    for (size_t i = r.begin; i < r.end; ++i) k[corners[i].x] = set ? key(corners[i]) : kNone;
  };
  std::vector<size_t> live;  // runs whose keys are written, in order (at most 3)

  std::vector<Corner> out(corners.size());
  size_t kept_corners = 0;  // survivors are listed without a branch
  for (size_t r = 0; r < runs.size(); ++r) {
    const int y = runs[r].y;
    // Clear the runs above row y - 1, then write rows y and y + 1.
    size_t kept = 0;
    for (size_t j : live) {
      if (runs[j].y < y - 1)
        write(runs[j], false);
      else
        live[kept++] = j;
    }
    live.resize(kept);
    if (live.empty() || live.back() != r) {
      write(runs[r], true);
      live.push_back(r);
    }
    if (r + 1 < runs.size() && runs[r + 1].y == y + 1) {
      write(runs[r + 1], true);
      live.push_back(r + 1);
    }
    if (y < margin || y >= height - margin) continue;
    const int64_t* up = row_keys(y - 1);
    const int64_t* mid = row_keys(y);
    const int64_t* dn = row_keys(y + 1);
    for (size_t i = runs[r].begin; i < runs[r].end; ++i) {
      const Corner& c = corners[i];
      if (c.x < margin || c.x >= width - margin) continue;
      const int x = c.x;
      const int64_t s = key(c);
      // Before p in raster order: strictly greater; after: greater or equal.
      const bool keep = (s > up[x - 1]) & (s > up[x]) & (s > up[x + 1]) & (s > mid[x - 1]) &
                        (s >= mid[x + 1]) & (s >= dn[x - 1]) & (s >= dn[x]) & (s >= dn[x + 1]);
      out[kept_corners] = c;
      kept_corners += keep;
    }
  }
  out.resize(kept_corners);
  return out;
}

}  // namespace eslam
