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

class AnalyticReprojectionError : public ceres::SizedCostFunction<2, 4, 3> {
 public:
  AnalyticReprojectionError(const Eigen::Vector2d& c, const Eigen::Vector3d& g_w, double sigma,
                            const Intrinsics& K)
      : functor_(c, g_w, sigma, K), g_w_(g_w), inv_sigma_(1.0 / sigma), K_(K) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  ReprojectionError functor_;
  Eigen::Vector3d g_w_;
  double inv_sigma_;
  Intrinsics K_;
};

class AnalyticDepthError : public ceres::SizedCostFunction<1, 4, 3> {
 public:
  AnalyticDepthError(double z, const Eigen::Vector3d& g_w, double sigma, double fx_b)
      : functor_(z, g_w, sigma, fx_b), g_w_(g_w), scale_(fx_b / sigma) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  DepthError functor_;
  Eigen::Vector3d g_w_;
  double scale_;
};

}  // namespace eslam::slam
