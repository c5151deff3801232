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

ReprojectionJacobian::Matrix ReprojectionJacobian::operator()(const Eigen::Vector3d& p_c) const {
  const double inv_z = 1.0 / p_c.z();
  // r = (c - (fx X / Z + cx, fy Y / Z + cy)) / sigma.
  Matrix d_p;
  d_p << -K.fx * inv_z, 0, K.fx * p_c.x() * inv_z * inv_z,  //
      0, -K.fy * inv_z, K.fy * p_c.y() * inv_z * inv_z;
  return d_p * inv_sigma;
}

DepthJacobian::Matrix DepthJacobian::operator()(const Eigen::Vector3d& p_c) const {
  return Matrix(0, 0, scale / (p_c.z() * p_c.z()));
}

ObservationJacobian::Matrix ObservationJacobian::operator()(const Eigen::Vector3d& p_c) const {
  Matrix d_p;
  d_p.topRows<2>() = reprojection(p_c);
  d_p.row(2) = has_depth ? depth(p_c) : DepthJacobian::Matrix::Zero();
  return d_p;
}

template <class Functor, class Jacobian, int R>
bool AnalyticPoseCost<Functor, Jacobian, R>::Evaluate(double const* const* parameters,
                                                      double* residuals, double** jacobians) const {
  functor_(parameters[0], parameters[1], residuals);
  if (!jacobians) return true;
  const Transformed x = transform(parameters[0], parameters[1], g_w_);
  write_pose_jacobians<R>(jacobian_(x.p_c), x, jacobians);
  return true;
}

template <class Functor, class Jacobian, int R>
bool AnalyticPointCost<Functor, Jacobian, R>::Evaluate(double const* const* parameters,
                                                       double* residuals,
                                                       double** jacobians) const {
  functor_(parameters[0], parameters[1], parameters[2], residuals);
  if (!jacobians) return true;
  const Transformed x =
      transform(parameters[0], parameters[1], Eigen::Map<const Eigen::Vector3d>(parameters[2]));
  const Eigen::Matrix<double, R, 3, Eigen::RowMajor> d_p = jacobian_(x.p_c);
  write_pose_jacobians<R>(d_p, x, jacobians);
  if (jacobians[2]) {
    Eigen::Map<Eigen::Matrix<double, R, 3, Eigen::RowMajor>> j_g(jacobians[2]);
    j_g = d_p * d_point(parameters[0]);
  }
  return true;
}

template class AnalyticPoseCost<ReprojectionError, ReprojectionJacobian, 2>;
template class AnalyticPoseCost<DepthError, DepthJacobian, 1>;
template class AnalyticPointCost<PointObservationError, ObservationJacobian, 3>;

}  // namespace eslam::slam
