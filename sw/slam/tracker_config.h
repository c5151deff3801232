// Every parameter of the ARM-side SLAM, grouped by stage. Filled at the edge
// (CLI, tests); the stages only ever see their own struct.
#pragma once

#include "slam/keyframe_policy.h"
#include "slam/local_bundle_adjuster.h"
#include "slam/local_map_matcher.h"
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
  LocalBundleConfig bundle;  // local BA at the end of MU
  double min_depth_m = 0.1;  // depth readings outside [min, max] are ignored
  double max_depth_m = 4.0;
  int min_tracked = 20;       // PO inliers for a frame to count as tracked
  int reinit_after_lost = 5;  // consecutive lost frames before the map restarts
};

}  // namespace eslam::slam
