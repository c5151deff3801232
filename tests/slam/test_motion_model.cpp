// The constant-velocity motion model.
#include <gtest/gtest.h>

#include "slam/motion_model.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

TEST(MotionModel, NothingKnownNoPrediction) {
  MotionModel m;
  EXPECT_FALSE(m.predict(0, 0).has_value());
}

TEST(MotionModel, LastIsTheConstantPosePrediction) {
  MotionModel m;
  EXPECT_FALSE(m.last(0).has_value());
  const Pose A = test::make_pose(0.3, {1, 1, 0}, {1, 2, 3});
  const Pose B = test::make_pose(0.1, {0, 1, 0}, {0, 2, 3});
  m.push(A);
  m.push(B);
  EXPECT_TRUE(m.last(2)->isApprox(B));
  EXPECT_TRUE(m.last(1)->isApprox(A));
  EXPECT_THROW(m.last(3), std::runtime_error);
}

TEST(MotionModel, OnePoseStandsStill) {
  MotionModel m;
  const Pose T = test::make_pose(0.3, {1, 1, 0}, {1, 2, 3});
  m.push(T);
  EXPECT_TRUE(m.predict(1, 1)->isApprox(T));
  EXPECT_TRUE(m.predict(3, 1)->isApprox(T));
}

TEST(MotionModel, ConstantVelocityIsExtrapolatedExactly) {
  const Pose V = test::make_pose(0.05, {0.2, 1, 0.1}, {0.01, -0.02, 0.03});
  const Pose T0 = test::make_pose(0.3, {1, 1, 0}, {1, 2, 3});
  MotionModel m;
  Pose T = T0;
  for (int k = 0; k < 4; ++k) {
    m.push(T);
    T = V * T;
  }
  // Frame 4 from all four poses, frame 5 from the first four (two steps), and
  // frame 4 from the first three only.
  EXPECT_TRUE(m.predict(4, 4)->isApprox(V * V * V * V * T0, 1e-9));
  EXPECT_TRUE(m.predict(5, 4)->isApprox(V * V * V * V * V * T0, 1e-9));
  EXPECT_TRUE(m.predict(4, 3)->isApprox(V * V * V * V * T0, 1e-9));
  EXPECT_TRUE(m.velocity(4).isApprox(V, 1e-9));
}

TEST(MotionModel, CorrectingTheLastPoseKeepsTheVelocity) {
  const Pose V = test::make_pose(0.05, {0.2, 1, 0.1}, {0.01, -0.02, 0.03});
  const Pose T0 = test::make_pose(0.3, {1, 1, 0}, {1, 2, 3});
  MotionModel m;
  m.push(T0);
  m.push(V * T0);
  // Local BA moved the last camera by W in the world: T_c_w' = T_c_w W^-1.
  const Pose W = test::make_pose(0.02, {0, 0, 1}, {0.05, 0, 0});
  const Pose corrected = V * T0 * W.inverse();
  m.correct_last(corrected);
  EXPECT_TRUE(m.velocity(2).isApprox(V, 1e-9));
  EXPECT_TRUE(m.predict(2, 2)->isApprox(V * corrected, 1e-9));
  MotionModel empty;
  EXPECT_THROW(empty.correct_last(T0), std::runtime_error);
}

// A frame that is lost pushes the model's own prediction; a long run of them
// (the camera covered, a blank wall) feeds the model its own output frame
// after frame. The rounding error of the rotation then doubled every frame or
// two, and after about 60 frames the poses ran to inf and NaN (found with a
// rolling-shutter readout of the wrong sign that lost 219 of 250 frames).
TEST(MotionModel, ALongRunOfPredictionsStaysARigidMotion) {
  const Pose V = test::make_pose(0.07, {0.3, 1, -0.2}, {0.02, -0.01, 0.03});
  Pose T = test::make_pose(0.3, {1, 1, 0}, {1, 2, 3});
  MotionModel m;
  m.push(T);
  m.push(V * T);
  for (size_t k = 2; k < 500; ++k) m.push(*m.predict(k, k));
  const Pose last = *m.last(500);
  ASSERT_TRUE(last.matrix().allFinite());
  const Eigen::Matrix3d R = last.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-8);
  EXPECT_NEAR(R.determinant(), 1, 1e-8);
  EXPECT_LT((m.velocity(500).linear() - V.linear()).norm(), 1e-6);
  // A screw motion stays on its helix: about 500 x 3.7 cm along its axis at most.
  EXPECT_LT(last.translation().norm(), 25);
}

TEST(MotionModel, AskingBeyondTheKnownPosesThrows) {
  MotionModel m;
  m.push(Pose::Identity());
  EXPECT_THROW(m.predict(1, 2), std::runtime_error);
  EXPECT_THROW(m.predict(0, 1), std::runtime_error);
}

}  // namespace
}  // namespace eslam::slam
