// The SLAM on the first 60 real fr1/rpy frames: every frame has a pose, none
// is lost, and the trajectory error against the ground truth is bounded
// relative to a trajectory that never moves.
//
// fr1/rpy turns a lot and moves little: a trajectory pinned at one point
// already scores an ATE of 4.4 cm on these 60 frames, so a fixed bound near
// that (the 0.045 m this test once had) cannot tell a tracker that lost the
// translation from one that works. The bounds are therefore fractions of that
// standing-still baseline, computed here for the same frames and the same
// evaluation (compute_ate, compute_rpe over 1 s): the ATE, the translational
// RPE and the rotational RPE of each front end must be well below those of a
// camera that stays at the first ground-truth pose. A tracker that keeps the
// rotation but drops the translation scores exactly the baseline ATE (the
// ATE uses positions only); one that freezes the pose scores the baseline
// everywhere.
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "eval/ate.h"
#include "eval/rpe.h"
#include "slam/front_end.h"
#include "slam/runner.h"
#include "slam/tum_frame_source.h"
#include "slam_data.h"

namespace eslam::slam {
namespace {

constexpr size_t kFrames = 60;

// Each bound is a fraction of the standing-still figure; the measured
// fractions are next to the cases below.
struct Case {
  const char* backend;
  DescriptorKind descriptor;
  double max_ate;    // ATE RMSE / the standing-still ATE RMSE
  double max_rpe_t;  // RPE(1 s) translation RMSE / standing still's
  double max_rpe_r;  // RPE(1 s) rotation RMSE / standing still's
};

std::string name_of(const Case& c) {
  return std::string(c.backend) + (c.descriptor == DescriptorKind::kRsBrief ? "_rsbrief" : "_orb");
}

void PrintTo(const Case& c, std::ostream* os) { *os << name_of(c); }

// The trajectory of a camera that never moves: the stamps of `est`, every
// pose the first ground-truth pose.
std::vector<StampedPose> standing_still(const std::vector<StampedPose>& groundtruth,
                                        const std::vector<StampedPose>& est) {
  std::vector<StampedPose> still = est;
  for (StampedPose& p : still) {
    p.t = groundtruth.front().t;
    p.q = groundtruth.front().q;
  }
  return still;
}

class EndToEnd : public ::testing::TestWithParam<Case> {};

TEST_P(EndToEnd, First60FramesOfFr1Rpy) {
  ESLAM_REQUIRE_SEQUENCE(seq, test::kRpy);
  ASSERT_TRUE(seq->has_groundtruth());
  const Camera cam = camera_for_sequence(*seq);
  TumFrameSource source(*seq, cam, kFrames);
  ExtractorConfig extractor;
  extractor.descriptor = GetParam().descriptor;
  const std::unique_ptr<FrontEnd> fe = make_front_end(GetParam().backend, extractor);
  const RunResult run = run_slam(source, *fe, cam, TrackerConfig{}, RunOptions{});

  ASSERT_EQ(run.frames.size(), kFrames);
  for (const FrameResult& f : run.frames) {
    EXPECT_NE(f.state, TrackState::kLost) << "frame " << f.index;
    EXPECT_TRUE(f.T_w_c.matrix().allFinite());
  }
  const std::vector<StampedPose> est = trajectory_of(run);
  const std::vector<StampedPose> still = standing_still(seq->groundtruth(), est);

  const AteResult ate = compute_ate(seq->groundtruth(), est);
  const AteResult still_ate = compute_ate(seq->groundtruth(), still);
  EXPECT_EQ(ate.count, kFrames);
  ASSERT_EQ(still_ate.count, kFrames);
  const RpeResult rpe = compute_rpe(seq->groundtruth(), est);
  const RpeResult still_rpe = compute_rpe(seq->groundtruth(), still);
  EXPECT_GT(rpe.pairs, 0u);
  ASSERT_EQ(still_rpe.pairs, rpe.pairs);
  // The baseline itself, so that a change of data or evaluation that makes
  // standing still score (close to) nothing cannot make the fractions vacuous.
  ASSERT_GT(still_ate.rmse, 0.03);
  ASSERT_GT(still_rpe.translation_m.rmse, 0.03);
  ASSERT_GT(still_rpe.rotation_deg.rmse, 20.0);

  const double ate_f = ate.rmse / still_ate.rmse;
  const double rpe_t_f = rpe.translation_m.rmse / still_rpe.translation_m.rmse;
  const double rpe_r_f = rpe.rotation_deg.rmse / still_rpe.rotation_deg.rmse;
  std::cout << name_of(GetParam()) << ": ATE RMSE " << ate.rmse << " m (standing still "
            << still_ate.rmse << " m, fraction " << ate_f << "); RPE(1 s, " << rpe.pairs
            << " pairs) translation RMSE " << rpe.translation_m.rmse << " m (standing still "
            << still_rpe.translation_m.rmse << " m, fraction " << rpe_t_f
            << "), rotation RMSE " << rpe.rotation_deg.rmse << " deg (standing still "
            << still_rpe.rotation_deg.rmse << " deg, fraction " << rpe_r_f << ")\n";
  EXPECT_LE(ate_f, GetParam().max_ate) << "ATE " << ate.rmse << " m vs standing still "
                                       << still_ate.rmse << " m";
  EXPECT_LE(rpe_t_f, GetParam().max_rpe_t)
      << "RPE translation " << rpe.translation_m.rmse << " m vs standing still "
      << still_rpe.translation_m.rmse << " m";
  EXPECT_LE(rpe_r_f, GetParam().max_rpe_r)
      << "RPE rotation " << rpe.rotation_deg.rmse << " deg vs standing still "
      << still_rpe.rotation_deg.rmse << " deg";
}

// Measured with this code (60 frames, 29 RPE pairs); standing still
// scores ATE 0.0436 m, RPE translation 0.0830 m, RPE rotation 58.09 deg:
//   golden/rsbrief  ATE 0.0123 m = 0.281, RPE t 0.0252 m = 0.304, RPE r 2.09 deg = 0.0360
//   golden/orb      ATE 0.0119 m = 0.273, RPE t 0.0279 m = 0.337, RPE r 2.14 deg = 0.0368
//   opencv/rsbrief  ATE 0.0111 m = 0.255, RPE t 0.0261 m = 0.314, RPE r 2.00 deg = 0.0345
// (with the freiburg1 preset's rolling-shutter rectification; without it:
// 0.497 / 0.570, 0.720 / 0.711, 0.643 / 0.665, docs/accuracy.md.) The bounds
// leave about 10 % on the ATE and the translational RPE, and 25 % on the
// rotational RPE (0.045 of standing still = 2.6 deg).
INSTANTIATE_TEST_SUITE_P(
    BackEnds, EndToEnd,
    ::testing::Values(Case{"golden", DescriptorKind::kRsBrief, 0.31, 0.34, 0.045},
                      Case{"golden", DescriptorKind::kSteeredBrief, 0.30, 0.37, 0.046},
                      Case{"opencv", DescriptorKind::kRsBrief, 0.28, 0.35, 0.043}),
    [](const ::testing::TestParamInfo<Case>& info) { return name_of(info.param); });

}  // namespace
}  // namespace eslam::slam
