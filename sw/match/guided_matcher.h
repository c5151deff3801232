// The matcher's GUIDED mode golden model (docs/spec.md 9.1; ORB-SLAM's search
// by projection): a query is compared only with its candidates, the map
// entries whose predicted level-0 position (u, v) lies in a square window of
// radius R_level around the query's level-0 position and whose level range
// admits the query's level. Over the candidates, the result is that of the
// brute-force mode (brief_matcher.h): best = smallest (distance, index),
// second = smallest distance of the other candidates, kNoIndex / kNoDistance
// when there are none.
//
// The map must be sorted by grid cell (what lets the hardware visit only the
// cells near a query); the results never depend on the grid, only on the
// candidates. sort_guided_map is the host's sort; guided_map_error says why a
// map is refused.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "feature/feature.h"
#include "match/brief_matcher.h"

namespace eslam {

// One map entry (guided_entry_t, 40 bytes in memory): the predicted position in
// level-0 pixels and the pyramid levels it may match, level_lo..level_hi.
struct GuidedEntry {
  Descriptor descriptor{};
  uint16_t u = 0, v = 0;
  uint8_t level_lo = 0, level_hi = 3;
};

// One query: a feature's position at its level and its descriptor.
struct GuidedQuery {
  uint16_t x = 0, y = 0;
  uint8_t level = 0;
  Descriptor descriptor{};
};

// The query of a feature record; throws std::runtime_error when x, y do not fit
// 16 bits or the level is not 0..3.
GuidedQuery guided_query(const Feature& f);
// The queries of a frame's features, in order (guided_query each).
std::vector<GuidedQuery> guided_queries(const std::vector<Feature>& features);

// The cell grid over level 0: cells of 2^cell_shift pixels (3..7), cells_x by
// cells_y of them (each 1..255, product <= tables::kMatchMaxCells, 1024).
struct GuidedGrid {
  int cell_shift = 5;
  int cells_x = 20, cells_y = 15;
};

struct GuidedConfig {
  std::array<uint8_t, 4> radius{};  // window radius R_l for a query at level l, level-0 pixels
  GuidedGrid grid;
};

// (v >> cell_shift) * cells_x + (u >> cell_shift); meaningful for an entry
// inside the grid (guided_map_error checks that).
int guided_cell(const GuidedEntry& e, const GuidedGrid& grid);

// Empty when the accelerator accepts `map` with `grid`, else why not: the grid
// parameters, the entry count (at most tables::kMatchCacheSize), or the first
// entry outside the grid, with level_lo > level_hi or level_hi > 3, or out of
// cell order.
std::string guided_map_error(const std::vector<GuidedEntry>& map, const GuidedGrid& grid);

// One MatchResult per query, in order; best_index is an index into `map`.
// Throws std::runtime_error(guided_map_error(...)) for a refused map, and for a
// query whose level is above 3.
std::vector<MatchResult> match_guided(const std::vector<GuidedQuery>& queries,
                                      const std::vector<GuidedEntry>& map,
                                      const GuidedConfig& config);

// The host's step: `entries` stably sorted by cell, and source[k] = the
// caller's index of sorted entry k (so a match's best_index maps back as
// source[best_index]).
struct GuidedMap {
  std::vector<GuidedEntry> entries;
  std::vector<int> source;
};

// Throws std::runtime_error for bad grid parameters or an entry outside the grid.
GuidedMap sort_guided_map(std::vector<GuidedEntry> entries, const GuidedGrid& grid);

}  // namespace eslam
