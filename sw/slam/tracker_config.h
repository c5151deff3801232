// Every parameter of the ARM-side SLAM, grouped by stage. Filled at the edge
// (CLI, tests); the stages only ever see their own struct.
#pragma once

#include "slam/keyframe_policy.h"
#include "slam/local_bundle_adjuster.h"
#include "slam/local_map.h"
#include "slam/local_map_matcher.h"
#include "slam/map_point_fusion.h"
#include "slam/map_updater.h"
#include "slam/pose_estimator.h"
#include "slam/pose_optimizer.h"

namespace eslam::slam {

struct TrackerConfig {
  MatcherConfig matcher;
  // The second search after PO (tracker.h): points projected with the
  // optimised pose, searched in a small window; window_px 0 turns it off.
  MatcherConfig refine_matcher{64, 0.8, 8, 80};
  PnpConfig pnp;
  OptimizerConfig optimizer;
  // PO before the second search only needs a pose good to a few pixels.
  OptimizerConfig coarse_optimizer{2, 6};
  KeyFrameConfig keyframe;
  MapUpdateConfig map;
  FusionConfig fusion;       // MU: unmatched features searched against the local map first
  LocalBundleConfig bundle;  // local BA at the end of MU
  // After the last frame, one bundle adjustment of every key frame of the
  // map (Tracker::adjust_whole_map; its window is the map, the first key
  // frame held). Its depth term is four times local BA's and PO's virtual
  // baseline (0.32 m, weight x 16: a depth sigma of 6 mm at 1 m, against the
  // 0.08 m term's 2.4 cm; a Kinect's own noise is about 1.4 mm at 1 m):
  // chosen on the fr1/rpy excerpt and its cuts, where 0.08 -> 0.32 m made
  // every run better, smoothly (docs/accuracy.md, issue 19). Tracking keeps
  // 0.08, where a stronger term did not give a smooth response.
  bool final_bundle_enabled = true;
  LocalBundleConfig final_bundle = [] {
    LocalBundleConfig c;
    c.depth_baseline_m = 0.32;
    return c;
  }();
  // The key frames whose points FM, fusion and relocalisation search.
  LocalMapConfig local_map;
  // A frame FM does not track is searched again (software matcher) with this
  // wider window, from the constant-velocity prediction and from the last
  // pose, before relocalisation; window_px 0 turns the retry off. Tiles: at
  // this window a guided run would hold only MATCH_CACHE_SIZE of the points.
  MatcherConfig retry_matcher{64, 0.8, 80, 80, false};
  // PnP of the retry and of relocalisation (more RANSAC iterations: their
  // matches hold more outliers than FM's).
  PnpConfig retry_pnp{1000, 4.0, 0.99, 15};
  // Relocalisation (local_map.h, relocalisation_order): first the search of
  // the retry from the poses of the last key frame and its most covisible
  // ones, this many in all (0: none); then the frame's features against what
  // each key frame saw (match_keyframe): those, then the other key frames of
  // the map, the newest first, relocalisation_max_keyframes in all; the most
  // inliers win. Last, every point of the local map (mutual nearest only).
  int relocalisation_keyframes = 5;
  int relocalisation_max_keyframes = 100;
  bool relocalisation_cross_check = true;  // mutual nearest neighbours only
  double min_depth_m = 0.1;  // depth readings outside [min, max] are ignored
  double max_depth_m = 4.0;
  int min_tracked = 20;       // PO inliers for a frame to count as tracked
  int reinit_after_lost = 30;  // consecutive lost frames before the map restarts
};

// FM by tiles instead of the guided run (`eslam run --tiled-fm`; cv::ORB's
// front end takes the tiles either way): the tiles' window was chosen at
// 40 px, the guided run's at 35 (docs/accuracy.md).
inline void use_tiled_fm(TrackerConfig& config) {
  config.matcher.guided = false;
  config.refine_matcher.guided = false;
  config.matcher.window_px = 40;
}

}  // namespace eslam::slam
