// Key-frame decision rules: translation, rotation, too few tracked points,
// too long since the last key frame.
#include <gtest/gtest.h>

#include "slam/keyframe_policy.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

KeyFrameInputs steady() {
  KeyFrameInputs in;
  in.T_w_kf = test::make_pose(0.5, {0, 1, 0}, {1, 2, 3});
  in.T_w_c = in.T_w_kf;
  in.tracked = 500;
  in.frames_since_keyframe = 1;
  return in;
}

// Each test: the default config and steady() inputs, changed as the test needs.
class KeyFramePolicy : public ::testing::Test {
 protected:
  const KeyFrameConfig config;
  KeyFrameInputs in = steady();
};

TEST_F(KeyFramePolicy, SmallMotionWithManyPointsIsNormal) {
  in.T_w_c = in.T_w_kf * test::make_pose(0.5 * config.min_rotation_rad, {1, 0, 0},
                                         {0.5 * config.min_translation_m, 0, 0});
  EXPECT_FALSE(is_keyframe(in, config));
}

TEST_F(KeyFramePolicy, TranslationAboveThreshold) {
  // Measured in the key frame: the same offset along the key frame's z.
  in.T_w_c = in.T_w_kf * test::make_pose(0, {1, 0, 0}, {0, 0, 1.1 * config.min_translation_m});
  EXPECT_TRUE(is_keyframe(in, config));
  in.T_w_c = in.T_w_kf * test::make_pose(0, {1, 0, 0}, {0, 0, 0.9 * config.min_translation_m});
  EXPECT_FALSE(is_keyframe(in, config));
}

TEST_F(KeyFramePolicy, RotationAboveThreshold) {
  in.T_w_c = in.T_w_kf * test::make_pose(1.1 * config.min_rotation_rad, {0, 0, 1}, {0, 0, 0});
  EXPECT_TRUE(is_keyframe(in, config));
  in.T_w_c = in.T_w_kf * test::make_pose(0.9 * config.min_rotation_rad, {0, 0, 1}, {0, 0, 0});
  EXPECT_FALSE(is_keyframe(in, config));
}

TEST_F(KeyFramePolicy, TooFewTrackedPoints) {
  in.tracked = config.min_tracked - 1;
  EXPECT_TRUE(is_keyframe(in, config));
  in.tracked = config.min_tracked;
  EXPECT_FALSE(is_keyframe(in, config));
}

TEST_F(KeyFramePolicy, TooLongSinceTheLastKeyFrame) {
  in.frames_since_keyframe = config.max_interval - 1;
  EXPECT_FALSE(is_keyframe(in, config));
  in.frames_since_keyframe = config.max_interval;
  EXPECT_TRUE(is_keyframe(in, config));
}

}  // namespace
}  // namespace eslam::slam
