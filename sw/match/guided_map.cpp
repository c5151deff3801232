#include "match/guided_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/tables.h"
#include "feature/pyramid.h"

namespace eslam {

GuidedGrid guided_grid(int width, int height) {
  if (width < 1 || height < 1)
    throw std::runtime_error("guided_grid: an image of " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixels has no grid");
  for (int shift = 5; shift <= 7; ++shift) {
    const int cx = (width + (1 << shift) - 1) >> shift;
    const int cy = (height + (1 << shift) - 1) >> shift;
    if (cx <= 255 && cy <= 255 && cx * cy <= tables::kMatchMaxCells) return {shift, cx, cy};
  }
  throw std::runtime_error("guided_grid: an image of " + std::to_string(width) + " x " +
                           std::to_string(height) + " pixels needs more than " +
                           std::to_string(tables::kMatchMaxCells) + " cells of 128 pixels");
}

GuidedMap guided_map(const std::vector<Prediction>& predictions, const GuidedGrid& grid) {
  const double w = grid.cells_x << grid.cell_shift, h = grid.cells_y << grid.cell_shift;
  std::vector<GuidedEntry> entries;
  std::vector<int> index;
  for (size_t k = 0; k < predictions.size(); ++k) {
    const Prediction& p = predictions[k];
    const double u = std::floor(p.u + 0.5), v = std::floor(p.v + 0.5);
    if (!(u >= 0 && v >= 0 && u < w && v < h)) continue;  // NaN too
    GuidedEntry e;
    e.descriptor = p.descriptor;
    e.u = static_cast<uint16_t>(u);
    e.v = static_cast<uint16_t>(v);
    e.level_lo = static_cast<uint8_t>(std::clamp(p.level_lo, 0, 3));
    e.level_hi = static_cast<uint8_t>(std::clamp(p.level_hi, int{e.level_lo}, 3));
    entries.push_back(e);
    index.push_back(static_cast<int>(k));
  }
  if (entries.size() > static_cast<size_t>(tables::kMatchCacheSize))
    throw std::runtime_error("guided_map: " + std::to_string(entries.size()) +
                             " points inside the view exceed MATCH_CACHE_SIZE = " +
                             std::to_string(tables::kMatchCacheSize) +
                             "; keep the nearest ones");
  GuidedMap out = sort_guided_map(std::move(entries), grid);
  for (int& s : out.source) s = index[static_cast<size_t>(s)];
  return out;
}

std::vector<Prediction> predictions_at(const std::vector<Feature>& features) {
  std::vector<Prediction> out;
  out.reserve(features.size());
  for (const Feature& f : features) {
    Prediction p;
    p.descriptor = f.descriptor;
    p.u = level0_index(f.x, f.level);
    p.v = level0_index(f.y, f.level);
    p.level_lo = std::max(0, f.level - 1);
    p.level_hi = std::min(3, f.level + 1);
    out.push_back(p);
  }
  return out;
}

std::array<uint8_t, 4> guided_radii(double window_px) {
  std::array<uint8_t, 4> r{};
  for (int l = 0; l < 4; ++l)
    r[static_cast<size_t>(l)] = static_cast<uint8_t>(
        std::clamp(std::floor(window_px * std::pow(1.2, l) + 0.5), 0.0, 255.0));
  return r;
}

}  // namespace eslam
