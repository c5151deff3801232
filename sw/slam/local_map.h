// The local map (ORB-SLAM's UpdateLocalKeyFrames / UpdateLocalPoints): the key
// frames around a view and the points they observe. FM searches these points
// (Map::local_points) instead of every point of the map, MU searches them for
// the key frame's unmatched features (map_point_fusion.h), and relocalisation
// matches against them.
#pragma once

#include <vector>

#include "slam/covisibility.h"

namespace eslam::slam {

struct LocalMapConfig {
  bool enabled = true;  // false: FM searches the whole map (the old behaviour)
  int max_keyframes = 80;
  int neighbours_per_keyframe = 1;  // best covisible key frames added for each of K1
};

// K1: the key frames observing any of `seed_points` (point indices), the
// most seed points first (then the lower index); then, for each of K1 in that
// order, its best covisible key frames not yet taken (K2), at most
// neighbours_per_keyframe each; at most max_keyframes in all.
std::vector<int> local_keyframes(const Covisibility& graph, const std::vector<int>& seed_points,
                                 const LocalMapConfig& config);

// The key frames relocalisation tries, in order: `newest`, then the
// key frames most covisible with it (covisible - 1 of them, any shared point),
// then every other one, the newest first; at most max_total (0: none).
std::vector<int> relocalisation_order(const Covisibility& graph, int newest, int covisible,
                                      int max_total);

// Every point the key frames observe: indices, ascending, each once.
std::vector<int> points_of(const Covisibility& graph, const std::vector<int>& keyframes);

}  // namespace eslam::slam
