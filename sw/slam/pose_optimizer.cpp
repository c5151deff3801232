#include "slam/pose_optimizer.h"

#include <memory>
#include <stdexcept>

#include "slam/analytic_costs.h"
#include "slam/reprojection_error.h"

namespace eslam::slam {

OptimizerResult optimize_pose(const Pose& T_c_w_initial, const std::vector<Eigen::Vector2d>& uv,
                              const std::vector<double>& sigma_px,
                              const std::vector<Eigen::Vector3d>& p_w, const Camera& camera,
                              const OptimizerConfig& config) {
  return optimize_pose(T_c_w_initial, uv, sigma_px, std::vector<double>(uv.size(), 0.0), p_w,
                       camera, config);
}

OptimizerResult optimize_pose(const Pose& T_c_w_initial, const std::vector<Eigen::Vector2d>& uv,
                              const std::vector<double>& sigma_px,
                              const std::vector<double>& depth_m,
                              const std::vector<Eigen::Vector3d>& p_w, const Camera& camera,
                              const OptimizerConfig& config) {
  const size_t n = uv.size();
  if (p_w.size() != n || sigma_px.size() != n || depth_m.size() != n)
    throw std::runtime_error("optimize_pose: pixels, sigmas, depths and points differ in number");
  const double fx_b = camera.fx * config.depth_baseline_m;
  const auto has_depth = [&](size_t i) { return fx_b > 0 && depth_m[i] > 0; };
  const Intrinsics K{camera.fx, camera.fy, camera.cx, camera.cy};

  Eigen::Quaterniond q(T_c_w_initial.rotation());
  q.normalize();
  Eigen::Vector3d t = T_c_w_initial.translation();
  OptimizerResult out;
  out.inlier.assign(n, true);

  const auto whitened_sq = [&](size_t i) {
    const Eigen::Vector3d p_c = q * p_w[i] + t;
    if (p_c.z() <= 1e-6) return 1e30;
    const Eigen::Vector2d h(K.fx * p_c.x() / p_c.z() + K.cx, K.fy * p_c.y() / p_c.z() + K.cy);
    double e2 = (uv[i] - h).squaredNorm();
    if (has_depth(i)) {
      const double d = fx_b * (1.0 / depth_m[i] - 1.0 / p_c.z());
      e2 += d * d;
    }
    return e2 / (sigma_px[i] * sigma_px[i]);
  };
  const auto threshold = [&](size_t i) {
    return has_depth(i) ? config.chi2_threshold_depth : config.chi2_threshold;
  };

  // The residuals are made once and shared by every round's problem (each
  // round's problem holds the inliers only, in match order, as if built anew).
  std::vector<std::unique_ptr<ceres::CostFunction>> reprojection(n), depth(n);
  for (size_t i = 0; i < n; ++i) {
    reprojection[i] = std::make_unique<AnalyticReprojectionError>(uv[i], p_w[i], sigma_px[i], K);
    if (has_depth(i))
      depth[i] = std::make_unique<AnalyticDepthError>(depth_m[i], p_w[i], sigma_px[i], fx_b);
  }
  ceres::HuberLoss huber(config.huber_delta);
  ceres::EigenQuaternionManifold quaternion;
  const ceres::Problem::Options problem_options = borrowing_problem_options();
  const ceres::Solver::Options options = lm_options(config.iterations, ceres::DENSE_QR);

  for (int round = 0; round < config.rounds; ++round) {
    ceres::Problem problem(problem_options);
    int used = 0;
    for (size_t i = 0; i < n; ++i) {
      if (!out.inlier[i]) continue;
      problem.AddResidualBlock(reprojection[i].get(), &huber, q.coeffs().data(), t.data());
      if (depth[i]) problem.AddResidualBlock(depth[i].get(), &huber, q.coeffs().data(), t.data());
      ++used;
    }
    if (used < 3) break;
    problem.SetManifold(q.coeffs().data(), &quaternion);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    q.normalize();
    bool changed = false;
    for (size_t i = 0; i < n; ++i) {
      const bool inlier = whitened_sq(i) < threshold(i);
      changed |= inlier != out.inlier[i];
      out.inlier[i] = inlier;
    }
    if (!changed) break;  // the next round would solve this one again
  }
  out.inliers = 0;
  for (bool b : out.inlier) out.inliers += b ? 1 : 0;
  out.T_c_w = Pose::Identity();
  out.T_c_w.linear() = q.toRotationMatrix();
  out.T_c_w.translation() = t;
  return out;
}

}  // namespace eslam::slam
