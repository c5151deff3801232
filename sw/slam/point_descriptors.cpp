#include "slam/point_descriptors.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "match/brief_matcher.h"

namespace eslam::slam {

Descriptor distinctive_descriptor(const std::vector<Descriptor>& looks) {
  if (looks.empty()) throw std::runtime_error("distinctive_descriptor: no descriptor given");
  const size_t n = looks.size();
  if (n <= 2) return looks.front();
  std::vector<int> d(n * n, 0);
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      d[a * n + b] = d[b * n + a] = hamming_distance(looks[a], looks[b]);
  size_t best = 0;
  int best_median = 1 << 30;
  std::vector<int> row(n);
  for (size_t a = 0; a < n; ++a) {
    std::copy(d.begin() + static_cast<std::ptrdiff_t>(a * n),
              d.begin() + static_cast<std::ptrdiff_t>((a + 1) * n), row.begin());
    std::nth_element(row.begin(), row.begin() + static_cast<std::ptrdiff_t>((n - 1) / 2),
                     row.end());
    const int median = row[(n - 1) / 2];
    if (median < best_median) {
      best_median = median;
      best = a;
    }
  }
  return looks[best];
}

int update_descriptors(Map& map, const std::vector<uint64_t>& ids) {
  std::unordered_map<uint64_t, std::vector<Descriptor>> looks;
  for (uint64_t id : ids) looks.emplace(id, std::vector<Descriptor>{});
  for (const KeyFrame& kf : map.keyframes())
    for (const Observation& o : kf.observations) {
      const auto it = looks.find(o.point_id);
      if (it != looks.end()) it->second.push_back(o.descriptor);
    }
  int changed = 0;
  for (MapPoint& p : map.points()) {
    const auto it = looks.find(p.id);
    if (it == looks.end() || it->second.empty()) continue;
    const Descriptor d = distinctive_descriptor(it->second);
    changed += d != p.descriptor;
    p.descriptor = d;
  }
  return changed;
}

}  // namespace eslam::slam
