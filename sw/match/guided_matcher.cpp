#include "match/guided_matcher.h"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "common/tables.h"
#include "feature/pyramid.h"

namespace eslam {

namespace {

constexpr int kMaxCells = tables::kMatchMaxCells;
constexpr int kMinCellShift = 3, kMaxCellShift = 7;
constexpr int kMaxCellsPerAxis = 255;
constexpr int kTopLevel = 3;  // levels 0..3 (tables::kPyramidLevels - 1)
static_assert(kTopLevel == tables::kPyramidLevels - 1, "guided mode assumes a 4-level pyramid");

// Empty when the grid parameters are in range.
std::string grid_error(const GuidedGrid& g) {
  std::ostringstream m;
  if (g.cell_shift < kMinCellShift || g.cell_shift > kMaxCellShift) {
    m << "guided map: cell_shift " << g.cell_shift << " is outside " << kMinCellShift << ".."
      << kMaxCellShift << " (cells of 8..128 level-0 pixels)";
  } else if (g.cells_x < 1 || g.cells_x > kMaxCellsPerAxis) {
    m << "guided map: cells_x " << g.cells_x << " is outside 1.." << kMaxCellsPerAxis;
  } else if (g.cells_y < 1 || g.cells_y > kMaxCellsPerAxis) {
    m << "guided map: cells_y " << g.cells_y << " is outside 1.." << kMaxCellsPerAxis;
  } else if (g.cells_x * g.cells_y > kMaxCells) {
    m << "guided map: a grid of " << g.cells_x << " x " << g.cells_y << " = "
      << g.cells_x * g.cells_y << " cells exceeds MATCH_MAX_CELLS = " << kMaxCells
      << "; use a larger cell_shift or a smaller grid";
  }
  return m.str();
}

// Empty when entry k lies inside the (valid) grid.
std::string outside_error(const GuidedEntry& e, size_t k, const GuidedGrid& g) {
  const int cx = e.u >> g.cell_shift, cy = e.v >> g.cell_shift;
  if (cx < g.cells_x && cy < g.cells_y) return {};
  std::ostringstream m;
  m << "guided map entry " << k << ": (u, v) = (" << e.u << ", " << e.v << ") is outside the "
    << g.cells_x << " x " << g.cells_y << " grid of " << (1 << g.cell_shift) << "-pixel cells ("
    << (cx >= g.cells_x ? "u" : "v") << " >> " << g.cell_shift << " = " << (cx >= g.cells_x ? cx : cy)
    << ", at most " << (cx >= g.cells_x ? g.cells_x : g.cells_y) - 1
    << "); enlarge the grid or drop the entry";
  return m.str();
}

}  // namespace

GuidedQuery guided_query(const Feature& f) {
  if (f.x < 0 || f.x > 0xFFFF || f.y < 0 || f.y > 0xFFFF || f.level < 0 || f.level > kTopLevel) {
    std::ostringstream m;
    m << "guided_query: feature at (" << f.x << ", " << f.y << ") level " << f.level
      << " is not a feature record (x, y 0..65535, level 0.." << kTopLevel << ")";
    throw std::runtime_error(m.str());
  }
  GuidedQuery q;
  q.x = static_cast<uint16_t>(f.x);
  q.y = static_cast<uint16_t>(f.y);
  q.level = static_cast<uint8_t>(f.level);
  q.descriptor = f.descriptor;
  return q;
}

std::vector<GuidedQuery> guided_queries(const std::vector<Feature>& features) {
  std::vector<GuidedQuery> out;
  out.reserve(features.size());
  for (const Feature& f : features) out.push_back(guided_query(f));
  return out;
}

int guided_cell(const GuidedEntry& e, const GuidedGrid& grid) {
  return (e.v >> grid.cell_shift) * grid.cells_x + (e.u >> grid.cell_shift);
}

std::string guided_map_error(const std::vector<GuidedEntry>& map, const GuidedGrid& grid) {
  std::string err = grid_error(grid);
  if (!err.empty()) return err;
  if (map.size() > static_cast<size_t>(tables::kMatchCacheSize)) {
    std::ostringstream m;
    m << "guided map: " << map.size() << " entries exceed MATCH_CACHE_SIZE = "
      << tables::kMatchCacheSize << " (the map must be one tile); keep the nearest map points";
    return m.str();
  }
  int prev_cell = 0;
  for (size_t k = 0; k < map.size(); ++k) {
    const GuidedEntry& e = map[k];
    err = outside_error(e, k, grid);
    if (!err.empty()) return err;
    std::ostringstream m;
    if (e.level_lo > e.level_hi) {
      m << "guided map entry " << k << ": level_lo " << int(e.level_lo) << " > level_hi "
        << int(e.level_hi) << " (an empty level range)";
      return m.str();
    }
    if (e.level_hi > kTopLevel) {
      m << "guided map entry " << k << ": level_hi " << int(e.level_hi) << " > " << kTopLevel
        << " (the pyramid has levels 0.." << kTopLevel << ")";
      return m.str();
    }
    const int cell = guided_cell(e, grid);
    if (k > 0 && cell < prev_cell) {
      m << "guided map entry " << k << ": cell " << cell << " after cell " << prev_cell
        << " of entry " << k - 1 << "; the map must be sorted by cell (sort_guided_map)";
      return m.str();
    }
    prev_cell = cell;
  }
  return {};
}

std::vector<MatchResult> match_guided(const std::vector<GuidedQuery>& queries,
                                      const std::vector<GuidedEntry>& map,
                                      const GuidedConfig& config) {
  const std::string err = guided_map_error(map, config.grid);
  if (!err.empty()) throw std::runtime_error(err);
  // The cheap part of the candidate test, packed once (the descriptors stay
  // where they are: only candidates read theirs).
  const size_t n = map.size();
  std::vector<int> us(n), vs(n), los(n), his(n);
  for (size_t j = 0; j < n; ++j) {
    us[j] = map[j].u;
    vs[j] = map[j].v;
    los[j] = map[j].level_lo;
    his[j] = map[j].level_hi;
  }
  std::vector<MatchResult> out;
  out.reserve(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) {
    const GuidedQuery& q = queries[i];
    if (q.level > kTopLevel) {
      std::ostringstream m;
      m << "match_guided: query " << i << " has level " << int(q.level) << ", above "
        << kTopLevel;
      throw std::runtime_error(m.str());
    }
    // Signed level-0 position: a window may reach below 0 without wrapping.
    const int x0 = level0_index(q.x, q.level);
    const int y0 = level0_index(q.y, q.level);
    const int level = q.level;
    const int r = config.radius[level];
    MatchResult res;
    // Every entry, ascending j, with offer's strict comparisons: best = smallest (d, j).
    for (size_t j = 0; j < n; ++j) {
      const bool candidate = los[j] <= level && level <= his[j] && std::abs(x0 - us[j]) <= r &&
                             std::abs(y0 - vs[j]) <= r;
      if (!candidate) continue;
      offer(res, static_cast<uint16_t>(hamming_distance(q.descriptor, map[j].descriptor)),
            static_cast<uint32_t>(j));
    }
    out.push_back(res);
  }
  return out;
}

GuidedMap sort_guided_map(std::vector<GuidedEntry> entries, const GuidedGrid& grid) {
  std::string err = grid_error(grid);
  if (!err.empty()) throw std::runtime_error(err);
  std::vector<int> cell(entries.size());
  for (size_t k = 0; k < entries.size(); ++k) {
    err = outside_error(entries[k], k, grid);
    if (!err.empty()) throw std::runtime_error(err);
    cell[k] = guided_cell(entries[k], grid);
  }
  GuidedMap out;
  out.source.resize(entries.size());
  std::iota(out.source.begin(), out.source.end(), 0);
  std::stable_sort(out.source.begin(), out.source.end(),
                   [&](int a, int b) { return cell[a] < cell[b]; });
  out.entries.reserve(entries.size());
  for (int s : out.source) out.entries.push_back(entries[s]);
  return out;
}

}  // namespace eslam
