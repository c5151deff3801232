#include "slam/analytic_pose_costs.h"

#include <Eigen/Geometry>

namespace eslam::slam {
namespace {

using RowMajor23 = Eigen::Matrix<double, 2, 3, Eigen::RowMajor>;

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

bool AnalyticReprojectionError::Evaluate(double const* const* parameters, double* residuals,
                                         double** jacobians) const {
  functor_(parameters[0], parameters[1], residuals);
  if (!jacobians) return true;
  const Transformed x = transform(parameters[0], parameters[1], g_w_);
  const double inv_z = 1.0 / x.p_c.z();
  // d r / d p_c, r = (c - (fx X / Z + cx, fy Y / Z + cy)) / sigma.
  RowMajor23 d_p;
  d_p << -K_.fx * inv_z, 0, K_.fx * x.p_c.x() * inv_z * inv_z,  //
      0, -K_.fy * inv_z, K_.fy * x.p_c.y() * inv_z * inv_z;
  d_p *= inv_sigma_;
  if (jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, 2, 4, Eigen::RowMajor>> j_q(jacobians[0]);
    j_q = d_p * x.d_q;
  }
  if (jacobians[1]) {
    Eigen::Map<RowMajor23> j_t(jacobians[1]);
    j_t = d_p;
  }
  return true;
}

bool AnalyticDepthError::Evaluate(double const* const* parameters, double* residuals,
                                  double** jacobians) const {
  functor_(parameters[0], parameters[1], residuals);
  if (!jacobians) return true;
  const Transformed x = transform(parameters[0], parameters[1], g_w_);
  // d r / d p_c = (0, 0, scale / Z^2), r = (1 / z - 1 / Z) scale.
  const double d_z = scale_ / (x.p_c.z() * x.p_c.z());
  if (jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, 1, 4>> j_q(jacobians[0]);
    j_q = d_z * x.d_q.row(2);
  }
  if (jacobians[1]) {
    jacobians[1][0] = 0;
    jacobians[1][1] = 0;
    jacobians[1][2] = d_z;
  }
  return true;
}

}  // namespace eslam::slam
