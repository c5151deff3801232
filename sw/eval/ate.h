// Absolute trajectory error (ATE), as TUM's evaluate_ate.py defines it
// (Sturm et al., IROS 2012, section V-B) with its defaults (offset 0, scale 1,
// max_difference 0.02 s):
//  1. estimate and ground-truth stamps are paired with associate_stamps
//     (eval/associate.h; ground truth as the first list, as the script does);
//  2. the estimated positions are aligned to the ground-truth positions by the
//     rigid motion (rotation + translation, NO scale) minimising the sum of
//     squared distances, in closed form (Horn / Umeyama; Eigen::umeyama);
//  3. the error of a pair is |R * t_est + t - t_gt| in metres. Orientations do
//     not enter the ATE.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "eval/associate.h"
#include "eval/error_stats.h"
#include "eval/trajectory.h"

namespace eslam {

struct AteOptions {
  double max_difference = kTumMaxDifference;  // s
};

// count = the number of associated pairs; rmse ... max in metres.
struct AteResult : ErrorStats {
  Eigen::Matrix3d R_gt_est = Eigen::Matrix3d::Identity();  // p_gt = R_gt_est * p_est + t_gt_est
  Eigen::Vector3d t_gt_est = Eigen::Vector3d::Zero();
  std::vector<StampPair> matches;  // first: ground-truth index, second: estimate index
  std::vector<double> errors_m;    // per match, same order
};

// Throws std::runtime_error when no stamp pairs up (wrong files, or the
// estimate written with other time stamps than the sequence's).
AteResult compute_ate(const std::vector<StampedPose>& groundtruth,
                      const std::vector<StampedPose>& estimate, const AteOptions& options = {});

}  // namespace eslam
