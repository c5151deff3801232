#include "eval/ate.h"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace eslam {

AteResult compute_ate(const std::vector<StampedPose>& groundtruth,
                      const std::vector<StampedPose>& estimate, const AteOptions& options) {
  AteResult r;
  r.matches = associate_stamps(stamps_of(groundtruth), stamps_of(estimate), options.max_difference);
  if (r.matches.empty())
    throw std::runtime_error(
        "ATE: none of the " + std::to_string(estimate.size()) + " estimated stamps is within " +
        std::to_string(options.max_difference) + " s of one of the " +
        std::to_string(groundtruth.size()) +
        " ground-truth stamps; check that both files are of the same sequence");
  const Eigen::Index n = static_cast<Eigen::Index>(r.matches.size());
  Eigen::Matrix3Xd p_est(3, n), p_gt(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    p_gt.col(k) = groundtruth[r.matches[k].first].t;
    p_est.col(k) = estimate[r.matches[k].second].t;
  }
  const Eigen::Matrix4d T_gt_est = Eigen::umeyama(p_est, p_gt, /*with_scaling=*/false);
  r.R_gt_est = T_gt_est.topLeftCorner<3, 3>();
  r.t_gt_est = T_gt_est.topRightCorner<3, 1>();
  r.errors_m.reserve(r.matches.size());
  for (Eigen::Index k = 0; k < n; ++k)
    r.errors_m.push_back((r.R_gt_est * p_est.col(k) + r.t_gt_est - p_gt.col(k)).norm());
  static_cast<ErrorStats&>(r) = summarize_errors(r.errors_m);
  return r;
}

}  // namespace eslam
