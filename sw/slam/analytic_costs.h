// The residuals of reprojection_error.h as Ceres cost functions with
// hand-written Jacobians: autodiff was a good part of PO's time, and then of
// local BA's (docs/performance.md, SLAM speed). PO's costs (pose only) are
// ReprojectionError / DepthError's, bundle adjustment's (pose and point)
// PointObservationError's. The residuals are the functors' own (evaluated
// through them); the Jacobians are those of the same formulas, with
// p_c = q * g + t written as Eigen evaluates q * g for the 4 stored
// coefficients (x, y, z, w) = (u, w):
//   p_c = g + 2 w (u x g) + 2 u x (u x g) + t,
//   d p_c / d w = 2 (u x g),
//   d p_c / d u = -2 w [g]x + 2 (u g^T + (u . g) I - 2 g u^T),
//   d p_c / d t = I,
//   d p_c / d g = I + 2 w [u]x + 2 [u]x [u]x   (R(q) for a unit q),
// then the chain rule through the residual; Ceres applies the quaternion
// manifold's Plus Jacobian on top, as for the autodiff functors.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>

#include "slam/reprojection_error.h"

namespace eslam::slam {

// PO's costs: the point g_w is a constant of the residual. Each Jacobian
// block is d r / d p_c (the functor's d_residual) times d p_c / d q or
// d p_c / d t = I.
template <class Functor, int R>
class AnalyticPoseCost : public ceres::SizedCostFunction<R, 4, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const final;

 protected:
  AnalyticPoseCost(const Functor& functor, const Eigen::Vector3d& g_w)
      : functor_(functor), g_w_(g_w) {}

 private:
  Functor functor_;
  Eigen::Vector3d g_w_;
};

// Bundle adjustment's costs: the point is the third parameter block, its
// Jacobian d r / d p_c times d p_c / d g.
template <class Functor, int R>
class AnalyticPointCost : public ceres::SizedCostFunction<R, 4, 3, 3> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const final;

 protected:
  explicit AnalyticPointCost(const Functor& functor) : functor_(functor) {}

 private:
  Functor functor_;
};

class AnalyticReprojectionError : public AnalyticPoseCost<ReprojectionError, 2> {
 public:
  AnalyticReprojectionError(const Eigen::Vector2d& c, const Eigen::Vector3d& g_w, double sigma,
                            const Intrinsics& K)
      : AnalyticPoseCost(ReprojectionError(c, g_w, sigma, K), g_w) {}
};

class AnalyticDepthError : public AnalyticPoseCost<DepthError, 1> {
 public:
  AnalyticDepthError(double z, const Eigen::Vector3d& g_w, double sigma, double fx_b)
      : AnalyticPoseCost(DepthError(z, g_w, sigma, fx_b), g_w) {}
};

class AnalyticPointObservationError : public AnalyticPointCost<PointObservationError, 3> {
 public:
  AnalyticPointObservationError(const Eigen::Vector2d& c, double z, double sigma,
                                const Intrinsics& K, double fx_b)
      : AnalyticPointCost(PointObservationError(c, z, sigma, K, fx_b)) {}
};

}  // namespace eslam::slam
