#include "slam/local_bundle_adjuster.h"

#include <algorithm>
#include <memory>
#include <unordered_map>

#include "slam/analytic_costs.h"
#include "slam/covisibility.h"
#include "slam/reprojection_error.h"

namespace eslam::slam {

namespace {

constexpr size_t kPoseSize = 7;  // q_c_w (x, y, z, w), t_c_w

void pose_to_params(const Pose& T_w_c, double* params) {
  const Pose T_c_w = T_w_c.inverse();
  Eigen::Quaterniond q(T_c_w.rotation());
  q.normalize();
  std::copy(q.coeffs().data(), q.coeffs().data() + 4, params);
  std::copy(T_c_w.translation().data(), T_c_w.translation().data() + 3, params + 4);
}

Pose params_to_pose(const double* params) {
  const Eigen::Quaterniond q = Eigen::Map<const Eigen::Quaterniond>(params).normalized();
  Pose T_c_w = Pose::Identity();
  T_c_w.linear() = q.toRotationMatrix();
  T_c_w.translation() = Eigen::Map<const Eigen::Vector3d>(params + 4);
  return T_c_w.inverse();
}

}  // namespace

LocalBundleStats adjust_local_map(Map& map, const Camera& camera,
                                  const LocalBundleConfig& config) {
  LocalBundleStats stats;
  std::vector<KeyFrame>& kfs = map.keyframes();
  std::vector<MapPoint>& points = map.points();
  if (config.window <= 0 || kfs.size() < 2) return stats;
  std::unordered_map<uint64_t, size_t> index_of;
  index_of.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) index_of.emplace(points[i].id, i);
  const auto point_index = [&](const Observation& o) -> long {
    const auto it = index_of.find(o.point_id);
    return it == index_of.end() ? -1 : static_cast<long>(it->second);
  };

  // The window: the `window` most recent key frames, or the newest and its
  // covisible key frames.
  const size_t newest = kfs.size() - 1;
  std::vector<char> moving(kfs.size(), 0);
  if (config.covisible) {
    moving[newest] = 1;
    const Covisibility graph = build_covisibility(map);
    if (config.window > 1)
      for (int k : covisible_keyframes(graph, static_cast<int>(newest), config.min_shared,
                                       static_cast<size_t>(config.window - 1)))
        moving[static_cast<size_t>(k)] = 1;
  } else {
    for (size_t k = kfs.size() - std::min(kfs.size(), static_cast<size_t>(config.window));
         k < kfs.size(); ++k)
      moving[k] = 1;
  }

  // The points the window observes, then how many key frames of the problem
  // (the window and any other) observe each.
  constexpr int kNotLocal = -1;
  std::vector<int> observers(points.size(), kNotLocal);
  for (size_t k = 0; k < kfs.size(); ++k)
    if (moving[k])
      for (const Observation& o : kfs[k].observations) {
        const long p = point_index(o);
        if (p >= 0) observers[static_cast<size_t>(p)] = 0;
      }
  const auto local_point = [&](const Observation& o) -> long {
    const long p = point_index(o);
    return p >= 0 && observers[static_cast<size_t>(p)] != kNotLocal ? p : -1;
  };
  for (const KeyFrame& kf : kfs)
    for (const Observation& o : kf.observations) {
      const long p = local_point(o);
      if (p >= 0) ++observers[static_cast<size_t>(p)];
    }
  const auto in_problem = [&](long p) {
    return p >= 0 && observers[static_cast<size_t>(p)] >= config.min_observations;
  };

  // The residuals of the problem: (key frame, observation), in order.
  struct Entry {
    size_t kf, obs, point;
    bool inlier = true;
  };
  std::vector<Entry> entries;
  std::vector<char> pose_used(kfs.size(), 0), point_used(points.size(), 0);
  for (size_t k = 0; k < kfs.size(); ++k)
    for (size_t j = 0; j < kfs[k].observations.size(); ++j) {
      const long p = local_point(kfs[k].observations[j]);
      if (!in_problem(p)) continue;
      entries.push_back({k, j, static_cast<size_t>(p)});
      pose_used[k] = 1;
      point_used[static_cast<size_t>(p)] = 1;
    }
  // The gauge: some pose must stay. With no key frame outside the window in
  // the problem, the oldest of the window is held.
  const auto held = [&](size_t k) { return pose_used[k] && !moving[k]; };
  bool any_held = false;
  for (size_t k = 0; k < kfs.size(); ++k) any_held |= held(k);
  if (!any_held)
    for (size_t k = 0; k < newest; ++k)
      if (pose_used[k]) {
        moving[k] = 0;
        break;
      }
  for (size_t k = 0; k < kfs.size(); ++k)
    if (pose_used[k]) ++(moving[k] ? stats.keyframes : stats.fixed_keyframes);
  for (char used : point_used) stats.points += used;
  stats.observations = static_cast<int>(entries.size());
  if (stats.keyframes == 0 || stats.points == 0) return LocalBundleStats{};

  std::vector<double> pose_params(kfs.size() * kPoseSize);
  std::vector<double> point_params(points.size() * 3);
  for (size_t k = 0; k < kfs.size(); ++k)
    if (pose_used[k]) pose_to_params(kfs[k].T_w_c, &pose_params[k * kPoseSize]);
  for (size_t i = 0; i < points.size(); ++i)
    if (point_used[i]) std::copy(points[i].p_w.data(), points[i].p_w.data() + 3, &point_params[i * 3]);
  const Intrinsics K{camera.fx, camera.fy, camera.cx, camera.cy};
  const double fx_b = camera.fx * config.depth_baseline_m;

  const auto whitened_sq_above_threshold = [&](const Entry& e) {
    const Observation& o = kfs[e.kf].observations[e.obs];
    const double* pose = &pose_params[e.kf * kPoseSize];
    const Eigen::Vector3d p_c =
        to_camera(pose, pose + 4, static_cast<const double*>(&point_params[e.point * 3]));
    if (p_c.z() <= 1e-6) return true;
    const Eigen::Vector2d h(K.fx * p_c.x() / p_c.z() + K.cx, K.fy * p_c.y() / p_c.z() + K.cy);
    double e2 = (o.uv - h).squaredNorm();
    const bool depth = fx_b > 0 && o.depth_m > 0;
    if (depth) {
      const double d = fx_b * (1.0 / o.depth_m - 1.0 / p_c.z());
      e2 += d * d;
    }
    e2 /= o.sigma_px * o.sigma_px;
    return e2 > (depth ? config.chi2_threshold_depth : config.chi2_threshold);
  };

  // Each observation's residual is made once and shared by both rounds'
  // problems (a round's problem holds the inliers, in entry order).
  std::vector<std::unique_ptr<AnalyticPointObservationError>> residual(entries.size());
  for (size_t i = 0; i < entries.size(); ++i) {
    const Observation& o = kfs[entries[i].kf].observations[entries[i].obs];
    residual[i] =
        std::make_unique<AnalyticPointObservationError>(o.uv, o.depth_m, o.sigma_px, K, fx_b);
  }
  ceres::HuberLoss huber(config.huber_delta);
  ceres::EigenQuaternionManifold quaternion;
  const ceres::Problem::Options problem_options = borrowing_problem_options();
  // The reduced camera system is 6 x (moving key frames) wide: dense up to
  // dense_max_keyframes, sparse beyond (the whole-map BA of a long sequence;
  // Ceres's default sparse library, SuiteSparse in Debian's build).
  stats.sparse = stats.keyframes > config.dense_max_keyframes;
  const ceres::Solver::Options options =
      lm_options(config.iterations, stats.sparse ? ceres::SPARSE_SCHUR : ceres::DENSE_SCHUR);

  bool changed = true;  // inlier set differs from the last solve's (or none yet)
  for (int round = 0; round < config.rounds; ++round) {
    // A round is solved again only when its problem differs from the last:
    // new outliers, or the loss dropped.
    if (!changed && round != config.robust_rounds) break;
    ceres::Problem problem(problem_options);
    ceres::LossFunction* loss = round < config.robust_rounds ? &huber : nullptr;
    std::vector<char> pose_added(kfs.size(), 0);
    for (size_t i = 0; i < entries.size(); ++i) {
      const Entry& e = entries[i];
      if (!e.inlier) continue;
      double* pose = &pose_params[e.kf * kPoseSize];
      double* point = &point_params[e.point * 3];
      problem.AddResidualBlock(residual[i].get(), loss, pose, pose + 4, point);
      if (pose_added[e.kf]) continue;
      pose_added[e.kf] = 1;
      problem.SetManifold(pose, &quaternion);
      if (!moving[e.kf]) {
        problem.SetParameterBlockConstant(pose);
        problem.SetParameterBlockConstant(pose + 4);
      }
    }
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    changed = false;
    for (Entry& e : entries) {
      const bool inlier = e.inlier && !whitened_sq_above_threshold(e);
      changed |= inlier != e.inlier;
      e.inlier = inlier;
    }
  }

  for (size_t k = 0; k < kfs.size(); ++k)
    if (pose_used[k] && moving[k]) kfs[k].T_w_c = params_to_pose(&pose_params[k * kPoseSize]);
  for (size_t i = 0; i < points.size(); ++i)
    if (point_used[i]) points[i].p_w = Eigen::Map<const Eigen::Vector3d>(&point_params[i * 3]);

  // Outlier observations leave their key frames (entries are in key-frame and
  // observation order, so each key frame's list is compacted once).
  std::vector<std::vector<char>> drop(kfs.size());
  for (const Entry& e : entries) {
    if (e.inlier) continue;
    if (drop[e.kf].empty()) drop[e.kf].assign(kfs[e.kf].observations.size(), 0);
    drop[e.kf][e.obs] = 1;
    ++stats.outliers;
  }
  for (size_t k = 0; k < kfs.size(); ++k) {
    if (drop[k].empty()) continue;
    std::vector<Observation> kept;
    kept.reserve(kfs[k].observations.size());
    for (size_t j = 0; j < kfs[k].observations.size(); ++j)
      if (!drop[k][j]) kept.push_back(kfs[k].observations[j]);
    kfs[k].observations.swap(kept);
  }
  return stats;
}

}  // namespace eslam::slam
