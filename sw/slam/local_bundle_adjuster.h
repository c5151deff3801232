// Local bundle adjustment, the last step of MU (ORB-SLAM's local BA, with the
// RGB-D depth term of PO): right after a key frame joins the map, the poses of
// the `window` most recent key frames (or, with `covisible`, the new key frame
// and those covisible with it) and the map points they observe are
// refined together by Levenberg-Marquardt on the reprojection error of every
// key-frame observation (map.h: Observation) plus, where the key frame had a
// depth reading, the virtual-disparity term of DepthError, under a Huber
// loss in the first round (robust_rounds) and plain least squares after.
// Older key frames that observe those points take part with their poses
// held; when none does (the map is no longer than the window), the oldest key
// frame of the window is held (it fixes the gauge). Points observed by fewer
// than min_observations key frames of the problem stay as they are. After each
// solve, observations whose whitened squared error is above the chi2 threshold
// (as PO's) are left out of the next (as ORB-SLAM's two-pass local BA), and in
// the end removed from their key frames, so later adjustments do not see them.
//
// Cost: up to `rounds` Ceres solves (a round with the loss of the last one is
// skipped when that one found no new outlier) of `iterations` at most, each
// with a Schur complement on the window's poses (DENSE_SCHUR, 6 x window
// unknowns; SPARSE_SCHUR above dense_max_keyframes); the residuals'
// Jacobians are hand-written (analytic_costs.h). On fr1/rpy about 10 ms
// a key frame over 5 key frames (docs/performance.md); MU about 41 ms over 10
// (docs/accuracy.md, issue 19).
#pragma once

#include "camera/camera.h"
#include "slam/map.h"

namespace eslam::slam {

struct LocalBundleConfig {
  int window = 10;  // key frames whose poses move; 0 turns local BA off
  // ORB-SLAM's window instead of the most recent: the new key frame and the
  // key frames sharing at least min_shared points with it (covisibility.h; the
  // best one when none does), at most `window` in all; every other key frame
  // observing their points is held, so the map holds the gauge.
  bool covisible = false;
  int min_shared = 15;
  int rounds = 2;  // solves; each after the first leaves the last one's outliers out
  int iterations = 10;  // LM iterations per round
  // Rounds with the Huber loss, the first ones (ORB-SLAM2's
  // LocalBundleAdjustment: its second pass, on the inliers, has no robust
  // kernel); a round without it is solved even when the last one found no
  // new outlier.
  int robust_rounds = 1;
  int min_observations = 2;
  // Huber's delta, in sigmas, on each observation's whole whitened error
  // (reprojection and depth together: PointObservationError). ORB-SLAM's
  // sqrt(7.815) for the 3-row ones made the seven runs worse (0.0255 m mean
  // ATE against 0.0238, docs/accuracy.md).
  double huber_delta = 2.4477;  // sqrt(5.991)
  double chi2_threshold = 5.991;
  double chi2_threshold_depth = 7.815;
  double depth_baseline_m = 0.08;  // as OptimizerConfig; 0: reprojection only
  // Above this many moving key frames the Schur complement is solved as a
  // sparse matrix (its dense form grows with the square of the key frames and
  // its factorisation with the cube): the whole-map BA of a long sequence. At
  // 178 key frames dense was still twice as fast (docs/accuracy.md).
  int dense_max_keyframes = 300;
};

struct LocalBundleStats {
  int keyframes = 0;        // poses refined
  int fixed_keyframes = 0;  // poses held
  int points = 0;
  int observations = 0;  // reprojection residuals
  int outliers = 0;      // observations removed afterwards
  bool sparse = false;   // solved with the sparse Schur complement (dense_max_keyframes)
};

LocalBundleStats adjust_local_map(Map& map, const Camera& camera, const LocalBundleConfig& config);

}  // namespace eslam::slam
