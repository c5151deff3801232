// The hand-written Jacobians of PO's and bundle adjustment's costs against the
// autodiff ones of the same functors (which test_reprojection_error checks
// against central differences), and the residuals against autodiff's, at
// seeded random poses and points. The
// residuals may differ in the last bit: ceres::Jet divides as a * (1 / b).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <tuple>

#include "slam/analytic_costs.h"

namespace eslam::slam {
namespace {

const Intrinsics kK{517.3, 516.5, 318.6, 255.3};

struct Case {
  Eigen::Vector4d q;  // x, y, z, w
  Eigen::Vector3d t, g_w;
  Eigen::Vector2d c;
  double sigma, depth;
};

// Poses of any rotation, points 0.3-4 m in front of the camera; every fifth
// quaternion off the unit sphere by up to 1 % (Ceres evaluates on it, but
// the formula holds off it too).
std::vector<Case> cases() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Case> out;
  for (int i = 0; i < 200; ++i) {
    Case k;
    const Eigen::Vector3d axis = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    const Eigen::Quaterniond q(Eigen::AngleAxisd(3.1 * unit(rng), axis));
    k.q = q.coeffs() * (i % 5 == 0 ? 1 + 0.01 * unit(rng) : 1.0);
    k.t = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    const Eigen::Vector3d p_c(unit(rng), unit(rng), 2.15 + 1.85 * unit(rng));
    k.g_w = q.inverse() * (p_c - k.t);
    k.c = Eigen::Vector2d(320 + 300 * unit(rng), 240 + 220 * unit(rng));
    k.sigma = std::pow(1.2, i % 8);
    k.depth = p_c.z() * (1 + 0.05 * unit(rng));
    out.push_back(k);
  }
  return out;
}

// Residuals and both Jacobian blocks of `cost` (R residuals) at case k.
// With the point as a third parameter block (bundle adjustment's costs) also
// d r / d g.
template <int R>
struct Evaluated {
  double r[R], jq[R * 4], jt[R * 3], jg[R * 3];
};
template <int R>
Evaluated<R> evaluate(const ceres::CostFunction& cost, const Case& k) {
  Evaluated<R> e{};
  const double* params[3] = {k.q.data(), k.t.data(), k.g_w.data()};
  double* jac[3] = {e.jq, e.jt, e.jg};
  EXPECT_TRUE(cost.Evaluate(params, e.r, jac));
  return e;
}

template <int R>
void expect_same(const Evaluated<R>& got, const Evaluated<R>& want, int i) {
  const auto near = [&](double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(b)); };
  for (int j = 0; j < R; ++j)
    EXPECT_NEAR(got.r[j], want.r[j], 1e-13 * (1 + std::abs(want.r[j]))) << "case " << i;
  for (int j = 0; j < R * 4; ++j)
    EXPECT_PRED2(near, got.jq[j], want.jq[j]) << "case " << i << ", d/dq entry " << j;
  for (int j = 0; j < R * 3; ++j)
    EXPECT_PRED2(near, got.jt[j], want.jt[j]) << "case " << i << ", d/dt entry " << j;
  for (int j = 0; j < R * 3; ++j)
    EXPECT_PRED2(near, got.jg[j], want.jg[j]) << "case " << i << ", d/dg entry " << j;
}

// The analytic cost against the autodiff one at every case, both built from
// the same arguments, the tuple args(k).
template <int R, class Analytic, class Functor, class Args>
void expect_matches_autodiff(const Args& args) {
  const std::vector<Case> all = cases();
  for (size_t i = 0; i < all.size(); ++i) {
    const Case& k = all[i];
    const auto a = args(k);
    const Analytic analytic = std::make_from_tuple<Analytic>(a);
    const std::unique_ptr<ceres::CostFunction> autodiff(std::apply(Functor::Create, a));
    expect_same(evaluate<R>(analytic, k), evaluate<R>(*autodiff, k), static_cast<int>(i));
  }
}

TEST(AnalyticPoseCosts, ReprojectionMatchesAutodiff) {
  expect_matches_autodiff<2, AnalyticReprojectionError, ReprojectionError>(
      [](const Case& k) { return std::make_tuple(k.c, k.g_w, k.sigma, kK); });
}

TEST(AnalyticPoseCosts, DepthMatchesAutodiff) {
  const double fx_b = kK.fx * 0.08;
  expect_matches_autodiff<1, AnalyticDepthError, DepthError>(
      [&](const Case& k) { return std::make_tuple(k.depth, k.g_w, k.sigma, fx_b); });
}

TEST(AnalyticPointCosts, ObservationWithDepthMatchesAutodiff) {
  const double fx_b = kK.fx * 0.32;
  expect_matches_autodiff<3, AnalyticPointObservationError, PointObservationError>(
      [&](const Case& k) { return std::make_tuple(k.c, k.depth, k.sigma, kK, fx_b); });
}

TEST(AnalyticPointCosts, ObservationWithoutDepthMatchesAutodiff) {
  const double fx_b = kK.fx * 0.08;
  expect_matches_autodiff<3, AnalyticPointObservationError, PointObservationError>(
      [&](const Case& k) { return std::make_tuple(k.c, 0.0, k.sigma, kK, fx_b); });
}

// Its rows are PO's two residuals (test_reprojection_error checks those
// against their formulas); without a reading the depth row and its
// Jacobian are 0.
TEST(AnalyticPointCosts, ObservationRowsArePosesResiduals) {
  const double fx_b = kK.fx * 0.08;
  for (const Case& k : cases()) {
    const Evaluated<3> both =
        evaluate<3>(AnalyticPointObservationError(k.c, k.depth, k.sigma, kK, fx_b), k);
    const Evaluated<2> reprojection =
        evaluate<2>(AnalyticReprojectionError(k.c, k.g_w, k.sigma, kK), k);
    const Evaluated<1> depth = evaluate<1>(AnalyticDepthError(k.depth, k.g_w, k.sigma, fx_b), k);
    EXPECT_DOUBLE_EQ(both.r[0], reprojection.r[0]);
    EXPECT_DOUBLE_EQ(both.r[1], reprojection.r[1]);
    EXPECT_DOUBLE_EQ(both.r[2], depth.r[0]);
    for (int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(both.jq[8 + j], depth.jq[j]);
    const Evaluated<3> none =
        evaluate<3>(AnalyticPointObservationError(k.c, 0, k.sigma, kK, fx_b), k);
    EXPECT_EQ(none.r[2], 0);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(none.jq[8 + j], 0);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(none.jg[6 + j], 0);
  }
}

// d r / d g is not R(q) off the unit sphere: the cases there must agree too.
TEST(AnalyticPointCosts, OffUnitQuaternionsAreAmongTheCases) {
  int off = 0;
  for (const Case& k : cases()) off += std::abs(k.q.norm() - 1) > 1e-4;
  EXPECT_GE(off, 20);
}

TEST(AnalyticPoseCosts, ResidualsWithoutJacobians) {
  const Case k = cases().front();
  const AnalyticReprojectionError analytic(k.c, k.g_w, k.sigma, kK);
  const double* params[2] = {k.q.data(), k.t.data()};
  double r[2], jt[6];
  double* only_t[2] = {nullptr, jt};
  EXPECT_TRUE(analytic.Evaluate(params, r, nullptr));
  EXPECT_TRUE(analytic.Evaluate(params, r, only_t));
  EXPECT_EQ(jt[0], evaluate<2>(analytic, k).jt[0]);
  const AnalyticPointObservationError point(k.c, k.depth, k.sigma, kK, kK.fx * 0.08);
  const double* point_params[3] = {k.q.data(), k.t.data(), k.g_w.data()};
  double point_r[3], jg[9];
  double* only_g[3] = {nullptr, nullptr, jg};
  EXPECT_TRUE(point.Evaluate(point_params, point_r, nullptr));
  EXPECT_TRUE(point.Evaluate(point_params, point_r, only_g));
  EXPECT_EQ(jg[8], evaluate<3>(point, k).jg[8]);
}

}  // namespace
}  // namespace eslam::slam
