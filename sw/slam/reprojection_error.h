// Ceres residuals of pose optimisation. ReprojectionError is the paper's eq. 1:
// the reprojection error of one matched map point, whitened by the feature's
// level sigma,
//   r = (c - h(g, p)) / sigma,   h(g, p) = pi(K (q_c_w * g + t_c_w)),
// with pi(x, y, z) = (x / z, y / z). Parameters: q_c_w as 4 doubles in Eigen's
// order (x, y, z, w; use ceres::EigenQuaternionManifold), then t_c_w (3).
// DepthError adds, for a feature with a depth reading, the RGB-D camera's
// measurement along the ray (same parameters). PointObservationError is both
// with the point a parameter, for bundle adjustment.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace eslam::slam {

struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

class ReprojectionError {
 public:
  ReprojectionError(const Eigen::Vector2d& c, const Eigen::Vector3d& g_w, double sigma,
                    const Intrinsics& K)
      : c_(c), g_w_(g_w), inv_sigma_(1.0 / sigma), K_(K) {}

  template <typename T>
  bool operator()(const T* const q_c_w, const T* const t_c_w, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(q_c_w);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(t_c_w);
    const Eigen::Matrix<T, 3, 1> p_c = q * g_w_.cast<T>() + t;
    const T u = T(K_.fx) * p_c.x() / p_c.z() + T(K_.cx);
    const T v = T(K_.fy) * p_c.y() / p_c.z() + T(K_.cy);
    residual[0] = (T(c_.x()) - u) * T(inv_sigma_);
    residual[1] = (T(c_.y()) - v) * T(inv_sigma_);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& c, const Eigen::Vector3d& g_w,
                                     double sigma, const Intrinsics& K) {
    return new ceres::AutoDiffCostFunction<ReprojectionError, 2, 4, 3>(
        new ReprojectionError(c, g_w, sigma, K));
  }
  // d residual / d p_c at the camera point p_c (analytic_costs.cpp).
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> d_residual(const Eigen::Vector3d& p_c) const;

 private:
  Eigen::Vector2d c_;
  Eigen::Vector3d g_w_;
  double inv_sigma_;
  Intrinsics K_;
};

// The depth reading of a feature as a virtual disparity, as for a stereo pair
// of baseline b (an RGB-D camera's depth error grows with z^2, like a stereo
// camera's; the disparity error stays about constant):
//   r = fx b (1 / z - 1 / z(g, p)) / sigma,   z(g, p) = (q_c_w * g + t_c_w).z
class DepthError {
 public:
  DepthError(double z, const Eigen::Vector3d& g_w, double sigma, double fx_b)
      : inv_z_(1.0 / z), g_w_(g_w), scale_(fx_b / sigma) {}

  template <typename T>
  bool operator()(const T* const q_c_w, const T* const t_c_w, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(q_c_w);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(t_c_w);
    const Eigen::Matrix<T, 3, 1> p_c = q * g_w_.cast<T>() + t;
    residual[0] = (T(inv_z_) - T(1.0) / p_c.z()) * T(scale_);
    return true;
  }

  static ceres::CostFunction* Create(double z, const Eigen::Vector3d& g_w, double sigma,
                                     double fx_b) {
    return new ceres::AutoDiffCostFunction<DepthError, 1, 4, 3>(
        new DepthError(z, g_w, sigma, fx_b));
  }
  Eigen::Matrix<double, 1, 3, Eigen::RowMajor> d_residual(const Eigen::Vector3d& p_c) const;

 private:
  double inv_z_;
  Eigen::Vector3d g_w_;
  double scale_;
};

// The residuals of ReprojectionError / DepthError at a camera point p_c.
template <typename T>
void reprojection_residual(const Eigen::Matrix<T, 3, 1>& p_c, const Eigen::Vector2d& c,
                           double inv_sigma, const Intrinsics& K, T* residual) {
  residual[0] = (T(c.x()) - (T(K.fx) * p_c.x() / p_c.z() + T(K.cx))) * T(inv_sigma);
  residual[1] = (T(c.y()) - (T(K.fy) * p_c.y() / p_c.z() + T(K.cy))) * T(inv_sigma);
}

template <typename T>
Eigen::Matrix<T, 3, 1> to_camera(const T* const q_c_w, const T* const t_c_w, const T* const g_w) {
  const Eigen::Map<const Eigen::Quaternion<T>> q(q_c_w);
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(t_c_w);
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> g(g_w);
  return q * g + t;
}

// Bundle adjustment's residual of one key-frame observation: both of the
// above with the point g_w a third parameter block (3 doubles), as one
// residual of 3 rows (reprojection, then depth; the depth row is 0 where the
// key frame had no reading). Every observation is then one residual block of
// one shape, and Ceres's Schur eliminator runs its fixed-size code (blocks of
// 2 and 1 rows mixed take its dynamic-size one): half the instructions of
// local BA (docs/performance.md). A robust loss then acts on the
// observation's whole whitened error, as on ORB-SLAM's RGB-D edges. PO keeps
// its two residuals apart: one 3-row block there made the seven runs of
// docs/accuracy.md worse (mean ATE 0.0250 m against 0.0238).
class PointObservationError {
 public:
  // z <= 0 or fx_b <= 0: no depth term.
  PointObservationError(const Eigen::Vector2d& c, double z, double sigma, const Intrinsics& K,
                        double fx_b)
      : c_(c),
        inv_sigma_(1.0 / sigma),
        K_(K),
        depth_(z > 0 && fx_b > 0),
        inv_z_(depth_ ? 1.0 / z : 0.0),
        scale_(fx_b / sigma) {}

  template <typename T>
  bool operator()(const T* const q_c_w, const T* const t_c_w, const T* const g_w,
                  T* residual) const {
    const Eigen::Matrix<T, 3, 1> p_c = to_camera(q_c_w, t_c_w, g_w);
    reprojection_residual(p_c, c_, inv_sigma_, K_, residual);
    residual[2] = depth_ ? (T(inv_z_) - T(1.0) / p_c.z()) * T(scale_) : T(0);
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& c, double z, double sigma,
                                     const Intrinsics& K, double fx_b) {
    return new ceres::AutoDiffCostFunction<PointObservationError, 3, 4, 3, 3>(
        new PointObservationError(c, z, sigma, K, fx_b));
  }
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> d_residual(const Eigen::Vector3d& p_c) const;

 private:
  Eigen::Vector2d c_;
  double inv_sigma_;
  Intrinsics K_;
  bool depth_;
  double inv_z_;
  double scale_;
};

// The solver settings PO and local BA share: Levenberg-Marquardt, one thread,
// silent, at most `iterations`, with the given linear solver.
inline ceres::Solver::Options lm_options(int iterations, ceres::LinearSolverType solver) {
  ceres::Solver::Options options;
  options.linear_solver_type = solver;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.max_num_iterations = iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  return options;
}

// The problem settings PO and local BA share: the caller owns the residuals,
// losses and manifolds (made once a call, used by every round's problem).
inline ceres::Problem::Options borrowing_problem_options() {
  ceres::Problem::Options o;
  o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  o.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  o.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return o;
}

}  // namespace eslam::slam
