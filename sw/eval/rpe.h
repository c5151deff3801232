// Relative pose error (RPE) over a fixed time step, after TUM's
// evaluate_rpe.py with --fixed_delta --delta 1 --delta_unit s (offset 0,
// scale 1, and no random subsampling: every pair is used).
//
// What is computed, precisely:
//  - The estimated poses P are sorted by stamp. For each index i, j is the
//    index whose stamp is closest to t_i + delta (ties: the earlier one). As in
//    the script, the pair is dropped when j is the LAST estimated pose (that
//    drops every i whose t_i + delta lies beyond the end).
//  - The ground-truth pose G_i (G_j) is the ground-truth sample nearest in time
//    to t_i (t_j), not a one-to-one association; the pair is dropped when either
//    is more than 2 x the median ground-truth interval away (the script's rule;
//    20 ms for TUM's 100 Hz ground truth).
//  - E = (G_i^-1 G_j)^-1 (P_i^-1 P_j), the definition of Sturm et al. (IROS
//    2012, eq. 1). translational error = |trans(E)| in metres, rotational
//    error = angle(E) in degrees.
//    Note: evaluate_rpe.py computes E' = (P_j^-1 P_i)^-1 (G_j^-1 G_i) =
//    X E X^-1 with X = P_i^-1 P_j. E and E' have the same rotation angle; their
//    translations have different lengths when the estimate rotates between i
//    and j and is wrong (equal e.g. for an estimate that stands still, where
//    both reduce to |t_gt_j - t_gt_i|).
#pragma once

#include <vector>

#include "eval/error_stats.h"
#include "eval/trajectory.h"

namespace eslam {

struct RpeOptions {
  double delta_s = 1.0;  // time step, seconds
};

struct RpePair {
  size_t est_i, est_j;  // indices into the estimate as given
  size_t gt_i, gt_j;    // indices into the ground truth as given
  double translation_m, rotation_deg;
};

struct RpeResult {
  size_t pairs = 0;
  ErrorStats translation_m;
  ErrorStats rotation_deg;
  std::vector<RpePair> details;
};

// pairs == 0 (all statistics zero) when the estimate spans less than delta or
// lies outside the ground truth. Throws std::runtime_error for delta <= 0 or
// fewer than 2 ground-truth poses.
RpeResult compute_rpe(const std::vector<StampedPose>& groundtruth,
                      const std::vector<StampedPose>& estimate, const RpeOptions& options = {});

// Rotation angle of a rotation matrix in radians, in [0, pi].
double rotation_angle(const Eigen::Matrix3d& R);

}  // namespace eslam
