// The host's side of the guided mode (docs/spec.md 9.1): the grid for an
// image size, and a guided map made of predicted points: each one's
// descriptor, its predicted position rounded to level-0 pixels and the levels
// it may match, dropped when it falls outside the grid, sorted by cell
// (sort_guided_map). What `eslam sim` matches a frame against (the previous
// frame's features where they were) and what the tracker builds from its
// projected map points.
#pragma once

#include <array>
#include <vector>

#include "feature/feature.h"
#include "match/guided_matcher.h"

namespace eslam {

// Cells of 32 pixels, or the smallest larger power of two whose grid over a
// width x height image holds at most tables::kMatchMaxCells cells.
GuidedGrid guided_grid(int width, int height);

// One predicted point: its descriptor, where it is expected (level-0 pixels,
// fractional) and the levels it may match.
struct Prediction {
  Descriptor descriptor{};
  double u = 0, v = 0;
  int level_lo = 0, level_hi = 3;
};

// The predictions inside the grid (rounded to the nearest pixel), in cell
// order; source[k] = the index in `predictions` of entry k. At most
// tables::kMatchCacheSize entries: further ones throw std::runtime_error (keep
// the nearest points).
GuidedMap guided_map(const std::vector<Prediction>& predictions, const GuidedGrid& grid);

// The features of a frame where they were, levels level - 1 .. level + 1.
std::vector<Prediction> predictions_at(const std::vector<Feature>& features);

// Radii of the tracker's window: round(window_px * 1.2^level), at most 255.
std::array<uint8_t, 4> guided_radii(double window_px);

}  // namespace eslam
