// PO's two residuals (reprojection_error.h: ReprojectionError, DepthError)
// as Ceres cost functions with hand-written Jacobians: autodiff of the 7
// pose parameters was a good part of PO's time (docs/performance.md, SLAM
// speed). The residuals are the functors' own (evaluated through them); the
// Jacobians are those of the same formulas, with p_c = q * g + t written as
// Eigen evaluates q * g for the 4 stored coefficients (x, y, z, w) = (u, w):
//   p_c = g + 2 w (u x g) + 2 u x (u x g) + t,
//   d p_c / d w = 2 (u x g),
//   d p_c / d u = -2 w [g]x + 2 (u g^T + (u . g) I - 2 g u^T),
//   d p_c / d t = I,
// then the chain rule through the residual; Ceres applies the quaternion
// manifold's Plus Jacobian on top, as for the autodiff functors.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>

#include "slam/reprojection_error.h"

namespace eslam::slam {

// What both costs share: the residual is the functor's, and each Jacobian
// block is d r / d p_c (the cost's own, d_residual) times d p_c / d q or
// d p_c / d t = I.
template <class Functor, int R>
class AnalyticPoseCost : public ceres::SizedCostFunction<R, 4, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const final;

 protected:
  using PointJacobian = Eigen::Matrix<double, R, 3, Eigen::RowMajor>;

  AnalyticPoseCost(const Functor& functor, const Eigen::Vector3d& g_w)
      : functor_(functor), g_w_(g_w) {}

 private:
  // d r / d p_c at the camera point p_c.
  virtual PointJacobian d_residual(const Eigen::Vector3d& p_c) const = 0;

  Functor functor_;
  Eigen::Vector3d g_w_;
};

class AnalyticReprojectionError : public AnalyticPoseCost<ReprojectionError, 2> {
 public:
  AnalyticReprojectionError(const Eigen::Vector2d& c, const Eigen::Vector3d& g_w, double sigma,
                            const Intrinsics& K)
      : AnalyticPoseCost(ReprojectionError(c, g_w, sigma, K), g_w),
        inv_sigma_(1.0 / sigma),
        K_(K) {}

 private:
  PointJacobian d_residual(const Eigen::Vector3d& p_c) const override;

  double inv_sigma_;
  Intrinsics K_;
};

class AnalyticDepthError : public AnalyticPoseCost<DepthError, 1> {
 public:
  AnalyticDepthError(double z, const Eigen::Vector3d& g_w, double sigma, double fx_b)
      : AnalyticPoseCost(DepthError(z, g_w, sigma, fx_b), g_w), scale_(fx_b / sigma) {}

 private:
  PointJacobian d_residual(const Eigen::Vector3d& p_c) const override;

  double scale_;
};

}  // namespace eslam::slam
