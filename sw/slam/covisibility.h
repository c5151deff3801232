// Covisibility (ORB-SLAM's covisibility graph): which key frames observe which
// map points, and how many points two key frames both observe (the weight of
// their edge). Built from the key frames' observations (map.h) when MU needs
// it, so it always agrees with the map; a function of the map alone.
#pragma once

#include <utility>
#include <vector>

#include "slam/map.h"

namespace eslam::slam {

struct Covisibility {
  // Per point (index into map.points()): the key frames observing it
  // (indices into map.keyframes()), ascending.
  std::vector<std::vector<int>> observers;
  // Per key frame: the points it observes (indices), ascending; observations
  // of points no longer in the map are left out.
  std::vector<std::vector<int>> points;
  // Per key frame: (other key frame, shared points), the most shared first,
  // then the lower index.
  std::vector<std::vector<std::pair<int, int>>> neighbours;
};

Covisibility build_covisibility(const Map& map);

// Key frames sharing at least min_shared points with key frame `kf`, the most
// shared first; when none does, the one sharing the most (as ORB-SLAM connects
// a key frame to its best neighbour when no edge reaches the threshold).
// At most max_count (0: no limit).
std::vector<int> covisible_keyframes(const Covisibility& graph, int kf, int min_shared,
                                     size_t max_count);

}  // namespace eslam::slam
