// The runner on real frames: the pipelined order and the sequential order give
// the same trajectory, bit for bit, and every frame gets a pose.
#include <gtest/gtest.h>

#include "slam/front_end.h"
#include "slam/runner.h"
#include "slam/tum_frame_source.h"
#include "slam_data.h"

namespace eslam::slam {
namespace {

RunResult run(const TumSequence& seq, size_t frames, bool pipeline, const std::string& backend,
              const TrackerConfig& config = TrackerConfig{},
              std::vector<FrameResult>* as_tracked = nullptr) {
  const Camera cam = camera_for_sequence(seq);
  TumFrameSource source(seq, cam, frames);
  const std::unique_ptr<FrontEnd> fe = make_front_end(backend, ExtractorConfig{});
  RunOptions options;
  options.pipeline = pipeline;
  if (as_tracked)
    options.on_frame = [&](const FrameResult& f, size_t, size_t) { as_tracked->push_back(f); };
  return run_slam(source, *fe, cam, config, options);
}

void expect_identical(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  int keyframes = 0;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    const FrameResult& x = a.frames[i];
    const FrameResult& y = b.frames[i];
    EXPECT_EQ(x.timestamp_text, y.timestamp_text);
    EXPECT_TRUE(x.T_w_c.matrix() == y.T_w_c.matrix()) << "frame " << i;
    EXPECT_EQ(x.keyframe, y.keyframe) << "frame " << i;
    EXPECT_EQ(x.state, y.state) << "frame " << i;
    EXPECT_EQ(x.matches, y.matches) << "frame " << i;
    EXPECT_EQ(x.inliers, y.inliers) << "frame " << i;
    EXPECT_EQ(x.map_points, y.map_points) << "frame " << i;
    keyframes += x.keyframe ? 1 : 0;
  }
  // The check means something only if both kinds of frames occurred.
  EXPECT_GT(keyframes, 1);
  EXPECT_LT(keyframes, static_cast<int>(a.frames.size()) - 1);
}

TEST(Runner, PipelineAndSequentialGiveTheSameTrajectory) {
  ESLAM_REQUIRE_SEQUENCE(seq, test::kRpy);
  const RunResult piped = run(*seq, 40, true, "golden");
  const RunResult sequential = run(*seq, 40, false, "golden");
  expect_identical(piped, sequential);
  for (const FrameResult& f : piped.frames) EXPECT_NE(f.state, TrackState::kLost) << f.index;
}

TEST(Runner, OpenCvBackEndPipelineAndSequentialAgreeToo) {
  ESLAM_REQUIRE_SEQUENCE(seq, test::kRpy);
  expect_identical(run(*seq, 25, true, "opencv"), run(*seq, 25, false, "opencv"));
}

// Local BA moves key frames after the frames that follow them were tracked;
// the trajectory carries each key frame's correction over to its frames.
TEST(Runner, FramesFollowTheCorrectionsOfTheirKeyFrame) {
  ESLAM_REQUIRE_SEQUENCE(seq, test::kRpy);
  std::vector<FrameResult> tracked;
  const RunResult result = run(*seq, 40, false, "golden", TrackerConfig{}, &tracked);
  ASSERT_EQ(tracked.size(), result.frames.size());
  Pose correction = Pose::Identity();  // of the frames since the last key frame
  bool have_correction = false;
  int corrected = 0, checked = 0;
  for (size_t i = 0; i < tracked.size(); ++i) {
    if (tracked[i].keyframe) {
      have_correction = false;
      continue;
    }
    const Pose c = result.frames[i].T_w_c * tracked[i].T_w_c.inverse();
    if (!have_correction) {
      correction = c;
      have_correction = true;
      corrected += c.isApprox(Pose::Identity(), 1e-9) ? 0 : 1;
      continue;
    }
    EXPECT_TRUE(c.isApprox(correction, 1e-9)) << "frame " << i;
    ++checked;
  }
  EXPECT_GT(corrected, 2);
  EXPECT_GT(checked, 10);

  // Without local BA the trajectory is the tracked poses.
  TrackerConfig no_ba;
  no_ba.bundle.window = 0;
  tracked.clear();
  const RunResult plain = run(*seq, 20, false, "golden", no_ba, &tracked);
  for (size_t i = 0; i < tracked.size(); ++i)
    EXPECT_TRUE(plain.frames[i].T_w_c.isApprox(tracked[i].T_w_c, 1e-12)) << "frame " << i;
}

// Synthetic source: a blank frame has no features, and the run goes on.
class BlankSource : public FrameSource {
 public:
  size_t size() const override { return 3; }
  SlamInput load(size_t index) override {
    SlamInput in;
    in.timestamp = static_cast<double>(index);
    in.timestamp_text = std::to_string(index);
    in.grey = GreyImage(640, 480, 128);
    in.depth_m = cv::Mat(480, 640, CV_32F, cv::Scalar(1.0f));
    return in;
  }
};

TEST(Runner, FramesWithoutFeaturesAreTrackedThrough) {
  BlankSource source;
  const std::unique_ptr<FrontEnd> fe = make_front_end("golden", ExtractorConfig{});
  const Camera cam = camera_preset("freiburg1");
  for (bool pipeline : {true, false}) {
    RunOptions options;
    options.pipeline = pipeline;
    const RunResult r = run_slam(source, *fe, cam, TrackerConfig{}, options);
    ASSERT_EQ(r.frames.size(), 3u);
    for (const FrameResult& f : r.frames) {
      EXPECT_EQ(f.features, 0);
      EXPECT_TRUE(f.T_w_c.matrix().allFinite());
    }
  }
}

TEST(Runner, WrongDepthTypeIsAnError) {
  class BadDepth : public BlankSource {
    SlamInput load(size_t index) override {
      SlamInput in = BlankSource::load(index);
      in.depth_m = cv::Mat(480, 640, CV_16U, cv::Scalar(5000));
      return in;
    }
  } source;
  const std::unique_ptr<FrontEnd> fe = make_front_end("golden", ExtractorConfig{});
  for (bool pipeline : {true, false}) {
    RunOptions options;
    options.pipeline = pipeline;
    EXPECT_THROW(run_slam(source, *fe, camera_preset("freiburg1"), TrackerConfig{}, options),
                 std::runtime_error);
  }
}

TEST(Runner, UnknownBackEndIsAnError) {
  EXPECT_THROW(make_front_end("fpga", ExtractorConfig{}), std::runtime_error);
}

}  // namespace
}  // namespace eslam::slam
