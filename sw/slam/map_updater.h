// MU, on key frames only: culling of points that have not been matched for a
// long time or are rarely matched when visible, and (keyframe_culling,
// ORB-SLAM's MapPointCulling) of recent points found in too few of the frames
// they were visible in or observed by too few key frames; new map points from the key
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
  int cull_after_frames = 0;     // unmatched for more frames than this: removed; 0: never
  int min_visible = 8;           // judge the match ratio only after this many views
  double min_match_ratio = 0.2;  // matched / visible below this: removed; 0: never
  // ORB-SLAM's rules for a point while it is recent (created fewer than
  // recent_keyframes key frames ago): removed when (matched + 1) /
  // (visible + 1) < min_found_ratio, or when observed by fewer than
  // min_observers key frames once observer_grace key frames have passed.
  bool keyframe_culling = true;
  double min_found_ratio = 0.25;
  int min_observers = 2;
  int observer_grace = 2;
  int recent_keyframes = 3;
  bool fuse_observations = true;
  bool refresh_descriptors = false;
  // After local BA, the points the key frame observes take their most
  // typical look as descriptor (point_descriptors.h).
  bool distinctive_descriptors = true;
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

// The culling rules alone (exposed for tests): by frames unmatched and match
// ratio; and keyframe_culling's, with `observers` the key frames observing p
// (the new one included) and `keyframe` the new key frame's number
// (Map::keyframes_added() before it joins).
bool should_cull(const MapPoint& p, int frame_index, const MapUpdateConfig& config);
bool should_cull_recent(const MapPoint& p, int observers, int keyframe,
                        const MapUpdateConfig& config);

}  // namespace eslam::slam
