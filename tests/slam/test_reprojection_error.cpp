// The Ceres reprojection residual: its value against a hand projection and
// its autodiff Jacobian against central differences.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "slam/reprojection_error.h"

namespace eslam::slam {
namespace {

const Intrinsics kK{517.3, 516.5, 318.6, 255.3};

TEST(ReprojectionError, ValueIsObservedMinusProjectedOverSigma) {
  const Eigen::Quaterniond q_c_w(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d t_c_w(0.1, -0.2, 0.5);
  const Eigen::Vector3d g_w(0.4, 0.3, 2.0);
  const Eigen::Vector3d p_c = q_c_w * g_w + t_c_w;
  const double u = kK.fx * p_c.x() / p_c.z() + kK.cx;
  const double v = kK.fy * p_c.y() / p_c.z() + kK.cy;
  const Eigen::Vector2d c(u + 3.0, v - 1.5);
  const double sigma = 1.44;

  std::unique_ptr<ceres::CostFunction> cost(ReprojectionError::Create(c, g_w, sigma, kK));
  const double* params[2] = {q_c_w.coeffs().data(), t_c_w.data()};
  double r[2];
  ASSERT_TRUE(cost->Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], 3.0 / sigma, 1e-9);
  EXPECT_NEAR(r[1], -1.5 / sigma, 1e-9);
}

TEST(ReprojectionError, JacobianMatchesCentralDifferences) {
  Eigen::Vector4d q =
      Eigen::Quaterniond(Eigen::AngleAxisd(-0.7, Eigen::Vector3d(0.2, 1, -0.4).normalized()))
          .coeffs();
  Eigen::Vector3d t(-0.3, 0.1, 1.2);
  const Eigen::Vector3d g_w(-0.5, 0.2, 1.5);
  const Eigen::Vector2d c(300, 200);
  std::unique_ptr<ceres::CostFunction> cost(ReprojectionError::Create(c, g_w, 1.2, kK));

  const double* params[2] = {q.data(), t.data()};
  double r[2];
  double jq[2 * 4], jt[2 * 3];
  double* jac[2] = {jq, jt};
  ASSERT_TRUE(cost->Evaluate(params, r, jac));

  const double h = 1e-6;
  const auto residual = [&](const Eigen::Vector4d& qq, const Eigen::Vector3d& tt) {
    const double* p[2] = {qq.data(), tt.data()};
    Eigen::Vector2d out;
    EXPECT_TRUE(cost->Evaluate(p, out.data(), nullptr));
    return out;
  };
  // The 2 x n row-major Jacobian `j` of the parameter block `x` (named `name`)
  // against central differences of residual_at(x) in each coordinate.
  const auto expect_block = [&](const char* name, const auto& x, const double* j,
                                const auto& residual_at) {
    const int n = static_cast<int>(x.size());
    for (int k = 0; k < n; ++k) {
      auto xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      const Eigen::Vector2d d = (residual_at(xp) - residual_at(xm)) / (2 * h);
      EXPECT_NEAR(j[0 * n + k], d[0], 1e-4 * (1 + std::abs(d[0]))) << name << k;
      EXPECT_NEAR(j[1 * n + k], d[1], 1e-4 * (1 + std::abs(d[1]))) << name << k;
    }
  };
  expect_block("q", q, jq, [&](const Eigen::Vector4d& qq) { return residual(qq, t); });
  expect_block("t", t, jt, [&](const Eigen::Vector3d& tt) { return residual(q, tt); });
}

}  // namespace
}  // namespace eslam::slam
