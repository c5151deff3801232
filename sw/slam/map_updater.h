// MU, on key frames only: culling of points that have not been matched for a
// long time or are rarely matched when visible; new map points from the key
// frame's features that have depth and no map point yet; and, for the
// features matched to a point that have depth, the point moved to the mean of
// its depth observations (fuse_observations). With refresh_descriptors a
// matched point takes the key frame's descriptor (its latest look). The key
// frame joins the map with one Observation per matched or new point, for
// local bundle adjustment (local_bundle_adjuster.h).
#pragma once

#include <vector>

#include "camera/camera.h"
#include "slam/frame.h"
#include "slam/map.h"

namespace eslam::slam {

struct MapUpdateConfig {
  int cull_after_frames = 60;    // unmatched for more frames than this: removed
  int min_visible = 8;           // judge the match ratio only after this many views
  double min_match_ratio = 0.2;  // matched / visible below this: removed
  bool fuse_observations = true;
  bool refresh_descriptors = false;
};

struct MapUpdateStats {
  int added = 0;
  int culled = 0;
  int fused = 0;
};

// point_of[i]: the index in map.points() of the point feature i of `frame` is
// an inlier of, or -1.
MapUpdateStats update_map(Map& map, const Frame& frame, const Pose& T_w_c,
                          const std::vector<int>& point_of, const Camera& camera,
                          const MapUpdateConfig& config);

// The culling rule alone (exposed for tests).
bool should_cull(const MapPoint& p, int frame_index, const MapUpdateConfig& config);

}  // namespace eslam::slam
