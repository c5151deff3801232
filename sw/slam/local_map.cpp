#include "slam/local_map.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace eslam::slam {

std::vector<int> local_keyframes(const Covisibility& graph, const std::vector<int>& seed_points,
                                 const LocalMapConfig& config) {
  const size_t n = graph.neighbours.size();
  std::vector<int> count(n, 0);
  for (int p : seed_points) {
    if (p < 0 || static_cast<size_t>(p) >= graph.observers.size())
      throw std::runtime_error("local_keyframes: point " + std::to_string(p) + " of " +
                               std::to_string(graph.observers.size()));
    for (int k : graph.observers[static_cast<size_t>(p)]) ++count[static_cast<size_t>(k)];
  }
  std::vector<int> out;
  for (size_t k = 0; k < n; ++k)
    if (count[k] > 0) out.push_back(static_cast<int>(k));
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) {
    return count[static_cast<size_t>(a)] > count[static_cast<size_t>(b)];
  });
  const size_t cap = config.max_keyframes > 0 ? static_cast<size_t>(config.max_keyframes) : n;
  if (out.size() > cap) out.resize(cap);
  std::vector<char> taken(n, 0);
  for (int k : out) taken[static_cast<size_t>(k)] = 1;
  const size_t k1 = out.size();
  for (size_t i = 0; i < k1 && out.size() < cap; ++i) {
    int added = 0;
    for (const auto& nb : graph.neighbours[static_cast<size_t>(out[i])]) {
      if (added >= config.neighbours_per_keyframe || out.size() >= cap) break;
      if (taken[static_cast<size_t>(nb.first)]) continue;
      taken[static_cast<size_t>(nb.first)] = 1;
      out.push_back(nb.first);
      ++added;
    }
  }
  return out;
}

std::vector<int> relocalisation_order(const Covisibility& graph, int newest, int covisible,
                                      int max_total) {
  const int n = static_cast<int>(graph.neighbours.size());
  if (newest < 0 || newest >= n)
    throw std::runtime_error("relocalisation_order: key frame " + std::to_string(newest) + " of " +
                             std::to_string(n));
  std::vector<int> out;
  if (max_total <= 0) return out;
  const size_t cap = static_cast<size_t>(max_total);
  out.push_back(newest);
  std::vector<char> taken(static_cast<size_t>(n), 0);
  taken[static_cast<size_t>(newest)] = 1;
  for (const auto& nb : graph.neighbours[static_cast<size_t>(newest)]) {
    if (static_cast<int>(out.size()) >= covisible || out.size() >= cap) break;
    out.push_back(nb.first);
    taken[static_cast<size_t>(nb.first)] = 1;
  }
  for (int k = n - 1; k >= 0 && out.size() < cap; --k)
    if (!taken[static_cast<size_t>(k)]) out.push_back(k);
  return out;
}

std::vector<int> points_of(const Covisibility& graph, const std::vector<int>& keyframes) {
  std::vector<int> out;
  for (int k : keyframes) {
    if (k < 0 || static_cast<size_t>(k) >= graph.points.size())
      throw std::runtime_error("points_of: key frame " + std::to_string(k) + " of " +
                               std::to_string(graph.points.size()));
    const std::vector<int>& p = graph.points[static_cast<size_t>(k)];
    out.insert(out.end(), p.begin(), p.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace eslam::slam
