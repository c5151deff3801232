#include "slam/analytic_costs.h"

#include <Eigen/Geometry>

namespace eslam::slam {
namespace {

// [v]x, the cross-product matrix: [v]x w = v x w.
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// p_c and d p_c / d (x, y, z, w) of the formula in the header.
struct Transformed {
  Eigen::Vector3d p_c;
  Eigen::Matrix<double, 3, 4> d_q;
};

Transformed transform(const double* q_c_w, const double* t_c_w, const Eigen::Vector3d& g) {
  const Eigen::Map<const Eigen::Quaterniond> q(q_c_w);
  const Eigen::Map<const Eigen::Vector3d> t(t_c_w);
  const Eigen::Vector3d u = q.vec();
  const double w = q.w();
  Transformed out;
  out.p_c = q * g + t;
  out.d_q.leftCols<3>() =
      -2 * w * cross_matrix(g) +
      2 * (u * g.transpose() + u.dot(g) * Eigen::Matrix3d::Identity() - 2 * g * u.transpose());
  out.d_q.col(3) = 2 * u.cross(g);
  return out;
}

// d p_c / d g of the formula in the header.
Eigen::Matrix3d d_point(const double* q_c_w) {
  const Eigen::Map<const Eigen::Quaterniond> q(q_c_w);
  const Eigen::Matrix3d u = cross_matrix(q.vec());
  return Eigen::Matrix3d::Identity() + 2 * q.w() * u + 2 * u * u;
}

// r = (c - (fx X / Z + cx, fy Y / Z + cy)) inv_sigma.
Eigen::Matrix<double, 2, 3, Eigen::RowMajor> reprojection_d_residual(const Eigen::Vector3d& p_c,
                                                                     double inv_sigma,
                                                                     const Intrinsics& K) {
  const double inv_z = 1.0 / p_c.z();
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> d_p;
  d_p << -K.fx * inv_z, 0, K.fx * p_c.x() * inv_z * inv_z,  //
      0, -K.fy * inv_z, K.fy * p_c.y() * inv_z * inv_z;
  return d_p * inv_sigma;
}

// r = (1 / z - 1 / Z) scale.
Eigen::Matrix<double, 1, 3, Eigen::RowMajor> depth_d_residual(const Eigen::Vector3d& p_c,
                                                              double scale) {
  return {0, 0, scale / (p_c.z() * p_c.z())};
}

// The pose blocks both kinds of cost share: d r / d q and d r / d t.
template <int R>
void write_pose_jacobians(const Eigen::Matrix<double, R, 3, Eigen::RowMajor>& d_p,
                          const Transformed& x, double** jacobians) {
  if (jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, R, 4, Eigen::RowMajor>> j_q(jacobians[0]);
    j_q = d_p * x.d_q;
  }
  if (jacobians[1]) {
    Eigen::Map<Eigen::Matrix<double, R, 3, Eigen::RowMajor>> j_t(jacobians[1]);
    j_t = d_p;
  }
}

}  // namespace

Eigen::Matrix<double, 2, 3, Eigen::RowMajor> ReprojectionError::d_residual(
    const Eigen::Vector3d& p_c) const {
  return reprojection_d_residual(p_c, inv_sigma_, K_);
}

Eigen::Matrix<double, 1, 3, Eigen::RowMajor> DepthError::d_residual(
    const Eigen::Vector3d& p_c) const {
  return depth_d_residual(p_c, scale_);
}

Eigen::Matrix<double, 3, 3, Eigen::RowMajor> PointObservationError::d_residual(
    const Eigen::Vector3d& p_c) const {
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> d_p;
  d_p.topRows<2>() = reprojection_d_residual(p_c, inv_sigma_, K_);
  if (depth_)
    d_p.row(2) = depth_d_residual(p_c, scale_);
  else
    d_p.row(2).setZero();
  return d_p;
}

template <class Functor, int R>
bool AnalyticPoseCost<Functor, R>::Evaluate(double const* const* parameters, double* residuals,
                                            double** jacobians) const {
  functor_(parameters[0], parameters[1], residuals);
  if (!jacobians) return true;
  const Transformed x = transform(parameters[0], parameters[1], g_w_);
  write_pose_jacobians<R>(functor_.d_residual(x.p_c), x, jacobians);
  return true;
}

template <class Functor, int R>
bool AnalyticPointCost<Functor, R>::Evaluate(double const* const* parameters, double* residuals,
                                             double** jacobians) const {
  functor_(parameters[0], parameters[1], parameters[2], residuals);
  if (!jacobians) return true;
  const Transformed x =
      transform(parameters[0], parameters[1], Eigen::Map<const Eigen::Vector3d>(parameters[2]));
  const Eigen::Matrix<double, R, 3, Eigen::RowMajor> d_p = functor_.d_residual(x.p_c);
  write_pose_jacobians<R>(d_p, x, jacobians);
  if (jacobians[2]) {
    Eigen::Map<Eigen::Matrix<double, R, 3, Eigen::RowMajor>> j_g(jacobians[2]);
    j_g = d_p * d_point(parameters[0]);
  }
  return true;
}

template class AnalyticPoseCost<ReprojectionError, 2>;
template class AnalyticPoseCost<DepthError, 1>;
template class AnalyticPointCost<PointObservationError, 3>;

}  // namespace eslam::slam
