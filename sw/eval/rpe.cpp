#include "eval/rpe.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace eslam {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<size_t> order_by_stamp(const std::vector<StampedPose>& poses) {
  std::vector<size_t> order(poses.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return poses[a].timestamp < poses[b].timestamp; });
  return order;
}

// Position in `sorted` of the value closest to t (ties: the earlier).
size_t closest(const std::vector<double>& sorted, double t) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), t);
  if (it == sorted.begin()) return 0;
  if (it == sorted.end()) return sorted.size() - 1;
  const size_t k = static_cast<size_t>(it - sorted.begin());
  return (t - sorted[k - 1] <= sorted[k] - t) ? k - 1 : k;
}

}  // namespace

double rotation_angle(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return 2 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

RpeResult compute_rpe(const std::vector<StampedPose>& groundtruth,
                      const std::vector<StampedPose>& estimate, const RpeOptions& options) {
  if (!(options.delta_s > 0))
    throw std::runtime_error("RPE: delta must be > 0 s, got " + std::to_string(options.delta_s));
  if (groundtruth.size() < 2)
    throw std::runtime_error("RPE: needs at least 2 ground-truth poses, got " +
                             std::to_string(groundtruth.size()));
  const std::vector<size_t> order_est = order_by_stamp(estimate);
  const std::vector<size_t> order_gt = order_by_stamp(groundtruth);
  std::vector<double> t_est, t_gt;
  for (const size_t k : order_est) t_est.push_back(estimate[k].timestamp);
  for (const size_t k : order_gt) t_gt.push_back(groundtruth[k].timestamp);

  std::vector<double> intervals;
  for (size_t k = 1; k < t_gt.size(); ++k) intervals.push_back(t_gt[k] - t_gt[k - 1]);
  const double max_gt_dt = 2 * summarize_errors(intervals).median;

  RpeResult r;
  std::vector<double> trans, rot;
  for (size_t i = 0; i < t_est.size(); ++i) {
    const size_t j = closest(t_est, t_est[i] + options.delta_s);
    if (j == t_est.size() - 1) continue;
    const size_t gi = closest(t_gt, t_est[i]);
    const size_t gj = closest(t_gt, t_est[j]);
    if (std::abs(t_gt[gi] - t_est[i]) > max_gt_dt || std::abs(t_gt[gj] - t_est[j]) > max_gt_dt)
      continue;
    RpePair p{order_est[i], order_est[j], order_gt[gi], order_gt[gj], 0, 0};
    const Eigen::Isometry3d X =
        to_isometry(estimate[p.est_i]).inverse() * to_isometry(estimate[p.est_j]);
    const Eigen::Isometry3d Y =
        to_isometry(groundtruth[p.gt_i]).inverse() * to_isometry(groundtruth[p.gt_j]);
    const Eigen::Isometry3d E = Y.inverse() * X;
    p.translation_m = E.translation().norm();
    p.rotation_deg = rotation_angle(E.linear()) * 180 / kPi;
    trans.push_back(p.translation_m);
    rot.push_back(p.rotation_deg);
    r.details.push_back(p);
  }
  r.pairs = r.details.size();
  r.translation_m = summarize_errors(trans);
  r.rotation_deg = summarize_errors(rot);
  return r;
}

}  // namespace eslam
