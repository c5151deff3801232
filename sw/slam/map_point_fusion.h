// Map point fusion (ORB-SLAM's Fuse / SearchInNeighbors, for the new key
// frame): before MU creates new points, the points of the key frame's local
// map that it did not match are projected into it and searched for among its
// features: within window_px * 1.2^l of the projection, at the pyramid level l
// the point's distance predicts (or the one below), with a reprojection (and,
// with a depth reading, a virtual-disparity) error within the chi2 bounds of
// PO, and a descriptor within max_distance; the closest descriptor wins.
//   * a feature with no point yet takes the point: one more observation, not a
//     new point;
//   * a feature that already has a point (from tracking), or that two searched
//     points both claim, marks them as one point seen twice: they are merged,
//     the point observed by more key frames (then the older one) kept, the
//     other's observations and counters moved to it (a key frame observing
//     both keeps one observation).
// Deterministic: points are taken in index order, ties broken by index.
#pragma once

#include <vector>

#include "camera/camera.h"
#include "slam/frame.h"
#include "slam/map.h"

namespace eslam::slam {

struct FusionConfig {
  bool enabled = true;
  double window_px = 3;   // search radius at level 0, times 1.2^level
  int max_distance = 50;  // descriptor distance (of 256), ORB-SLAM's TH_LOW
  bool merge = true;      // merge duplicates (else they are only left alone)
  double chi2_threshold = 5.991;
  double chi2_threshold_depth = 7.815;
  double depth_baseline_m = 0.08;  // as OptimizerConfig; 0: reprojection only
};

struct FusionStats {
  int searched = 0;  // points projected into the key frame
  int joined = 0;    // features that took a point
  int merged = 0;    // points removed into another
};

// point_of: per feature of `frame`, the index of its point or -1; on return
// also the joined features' points, with every index valid for the map as it
// is then (merged points are gone). `candidates`: point indices to search.
FusionStats fuse_map_points(Map& map, const Frame& frame, const Pose& T_w_c,
                            std::vector<int>& point_of, const std::vector<int>& candidates,
                            const Camera& camera, const FusionConfig& config);

// The pyramid level at which a point with max_distance_m is expected at
// distance `distance_m` (ORB-SLAM's PredictScale), clamped to [0, levels - 1];
// `fallback` when max_distance_m is 0.
int predicted_level(double max_distance_m, double distance_m, int levels, int fallback);

}  // namespace eslam::slam
