// The SLAM on the first 60 real fr1/rpy frames: every frame has a pose, none
// is lost, and the trajectory error against the ground truth is bounded.
#include <gtest/gtest.h>

#include "eval/ate.h"
#include "eval/rpe.h"
#include "slam/front_end.h"
#include "slam/runner.h"
#include "slam/tum_frame_source.h"
#include "slam_data.h"

namespace eslam::slam {
namespace {

struct Case {
  const char* backend;
  DescriptorKind descriptor;
  double max_ate_m;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.backend << (c.descriptor == DescriptorKind::kRsBrief ? "/rsbrief" : "/orb");
}

class EndToEnd : public ::testing::TestWithParam<Case> {};

TEST_P(EndToEnd, First60FramesOfFr1Rpy) {
  ESLAM_REQUIRE_SEQUENCE(seq, test::kRpy);
  ASSERT_TRUE(seq->has_groundtruth());
  const Camera cam = camera_for_sequence(*seq);
  TumFrameSource source(*seq, cam, 60);
  ExtractorConfig extractor;
  extractor.descriptor = GetParam().descriptor;
  const std::unique_ptr<FrontEnd> fe = make_front_end(GetParam().backend, extractor);
  const RunResult run = run_slam(source, *fe, cam, TrackerConfig{}, RunOptions{});

  ASSERT_EQ(run.frames.size(), 60u);
  for (const FrameResult& f : run.frames) {
    EXPECT_NE(f.state, TrackState::kLost) << "frame " << f.index;
    EXPECT_TRUE(f.T_w_c.matrix().allFinite());
  }
  const std::vector<StampedPose> est = trajectory_of(run);
  const AteResult ate = compute_ate(seq->groundtruth(), est);
  EXPECT_EQ(ate.count, 60u);
  EXPECT_LT(ate.rmse, GetParam().max_ate_m);
  // Standing still over 1 s scores tens of degrees on this sequence.
  const RpeResult rpe = compute_rpe(seq->groundtruth(), est);
  EXPECT_GT(rpe.pairs, 0u);
  EXPECT_LT(rpe.rotation_deg.rmse, 5.0);
  std::cout << GetParam().backend << ": ATE RMSE " << ate.rmse << " m, RPE(1 s) rotation RMSE "
            << rpe.rotation_deg.rmse << " deg, translation RMSE " << rpe.translation_m.rmse
            << " m\n";
}

INSTANTIATE_TEST_SUITE_P(BackEnds, EndToEnd,
                         ::testing::Values(Case{"golden", DescriptorKind::kRsBrief, 0.035},
                                           Case{"golden", DescriptorKind::kSteeredBrief, 0.04},
                                           Case{"opencv", DescriptorKind::kRsBrief, 0.045}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.backend) +
                                  (info.param.descriptor == DescriptorKind::kRsBrief ? "_rsbrief"
                                                                                     : "_orb");
                         });

}  // namespace
}  // namespace eslam::slam
