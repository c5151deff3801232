#include "slam/analytic_pose_costs.h"

#include <Eigen/Geometry>

namespace eslam::slam {
namespace {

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
  Eigen::Matrix3d g_cross;
  g_cross << 0, -g.z(), g.y(), g.z(), 0, -g.x(), -g.y(), g.x(), 0;
  out.d_q.leftCols<3>() = -2 * w * g_cross + 2 * (u * g.transpose() +
                                                   u.dot(g) * Eigen::Matrix3d::Identity() -
                                                   2 * g * u.transpose());
  out.d_q.col(3) = 2 * u.cross(g);
  return out;
}

}  // namespace

template <class Functor, int R>
bool AnalyticPoseCost<Functor, R>::Evaluate(double const* const* parameters, double* residuals,
                                            double** jacobians) const {
  functor_(parameters[0], parameters[1], residuals);
  if (!jacobians) return true;
  const Transformed x = transform(parameters[0], parameters[1], g_w_);
  const PointJacobian d_p = d_residual(x.p_c);
  if (jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, R, 4, Eigen::RowMajor>> j_q(jacobians[0]);
    j_q = d_p * x.d_q;
  }
  if (jacobians[1]) {
    Eigen::Map<PointJacobian> j_t(jacobians[1]);
    j_t = d_p;
  }
  return true;
}

template class AnalyticPoseCost<ReprojectionError, 2>;
template class AnalyticPoseCost<DepthError, 1>;

AnalyticReprojectionError::PointJacobian AnalyticReprojectionError::d_residual(
    const Eigen::Vector3d& p_c) const {
  const double inv_z = 1.0 / p_c.z();
  // r = (c - (fx X / Z + cx, fy Y / Z + cy)) / sigma.
  PointJacobian d_p;
  d_p << -K_.fx * inv_z, 0, K_.fx * p_c.x() * inv_z * inv_z,  //
      0, -K_.fy * inv_z, K_.fy * p_c.y() * inv_z * inv_z;
  return d_p * inv_sigma_;
}

AnalyticDepthError::PointJacobian AnalyticDepthError::d_residual(
    const Eigen::Vector3d& p_c) const {
  // r = (1 / z - 1 / Z) scale.
  return PointJacobian(0, 0, scale_ / (p_c.z() * p_c.z()));
}

}  // namespace eslam::slam
