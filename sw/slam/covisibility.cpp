#include "slam/covisibility.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace eslam::slam {

Covisibility build_covisibility(const Map& map) {
  const std::vector<MapPoint>& pts = map.points();
  const std::vector<KeyFrame>& kfs = map.keyframes();
  std::unordered_map<uint64_t, int> index_of;
  index_of.reserve(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) index_of.emplace(pts[i].id, static_cast<int>(i));
  Covisibility g;
  g.observers.resize(pts.size());
  g.points.resize(kfs.size());
  g.neighbours.resize(kfs.size());
  for (size_t k = 0; k < kfs.size(); ++k) {
    std::vector<int>& mine = g.points[k];
    for (const Observation& o : kfs[k].observations) {
      const auto it = index_of.find(o.point_id);
      if (it != index_of.end()) mine.push_back(it->second);
    }
    std::sort(mine.begin(), mine.end());
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    for (int p : mine) g.observers[static_cast<size_t>(p)].push_back(static_cast<int>(k));
  }
  std::vector<int> shared(kfs.size(), 0);
  std::vector<int> touched;
  for (size_t k = 0; k < kfs.size(); ++k) {
    touched.clear();
    for (int p : g.points[k])
      for (int other : g.observers[static_cast<size_t>(p)]) {
        if (other == static_cast<int>(k)) continue;
        if (shared[static_cast<size_t>(other)]++ == 0) touched.push_back(other);
      }
    std::vector<std::pair<int, int>>& n = g.neighbours[k];
    for (int other : touched) {
      n.emplace_back(other, shared[static_cast<size_t>(other)]);
      shared[static_cast<size_t>(other)] = 0;
    }
    std::sort(n.begin(), n.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
  }
  return g;
}

std::vector<int> covisible_keyframes(const Covisibility& graph, int kf, int min_shared,
                                     size_t max_count) {
  if (kf < 0 || static_cast<size_t>(kf) >= graph.neighbours.size())
    throw std::runtime_error("covisible_keyframes: key frame " + std::to_string(kf) + " of " +
                             std::to_string(graph.neighbours.size()));
  const std::vector<std::pair<int, int>>& n = graph.neighbours[static_cast<size_t>(kf)];
  std::vector<int> out;
  for (const auto& [other, shared] : n) {
    if (shared < min_shared) break;
    if (max_count > 0 && out.size() >= max_count) break;
    out.push_back(other);
  }
  if (out.empty() && !n.empty()) out.push_back(n.front().first);
  return out;
}

}  // namespace eslam::slam
