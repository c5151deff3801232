// The SLAM on the built-in synthetic sequence (eslam synth: exact depth and
// ground truth): the ATE is below 1 cm; and the run survives abuse, each case
// giving a warning where something is wrong, a finite pose for every frame and
// no crash: textureless (flat grey) frames, all-zero depth, duplicated and
// non-monotonic time stamps, frames missing from the middle (a time gap and a
// jump in the motion).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "dataset/tum_sequence.h"
#include "eval/ate.h"
#include "slam/front_end.h"
#include "slam/runner.h"
#include "slam/tum_frame_source.h"
#include "synth/writer.h"

namespace eslam::slam {
namespace {

namespace fs = std::filesystem;

// One synthetic sequence for every test of this file (40 frames, seed 4).
const std::string& sequence_dir() {
  static const std::string dir = [] {
    const fs::path d = fs::temp_directory_path() / ("eslam_slam_synth_" + std::to_string(::getpid()));
    fs::remove_all(d);
    synth::SequenceOptions o;
    o.frames = 40;
    o.seed = 4;
    synth::write_sequence(d.string(), o);
    return d.string();
  }();
  return dir;
}

// The synthetic frames with a change applied to some of them.
class AlteredSource : public FrameSource {
 public:
  using Alter = std::function<void(size_t index, SlamInput&)>;
  AlteredSource(FrameSource& inner, std::vector<size_t> order, Alter alter)
      : inner_(inner), order_(std::move(order)), alter_(std::move(alter)) {}
  size_t size() const override { return order_.size(); }
  SlamInput load(size_t index) override {
    SlamInput in = inner_.load(order_[index]);
    if (alter_) alter_(index, in);
    return in;
  }

 private:
  FrameSource& inner_;
  std::vector<size_t> order_;
  Alter alter_;
};

struct Outcome {
  RunResult run;
  int warnings = 0;
};

Outcome run_altered(std::vector<size_t> order, AlteredSource::Alter alter) {
  const TumSequence seq(sequence_dir());
  const Camera cam = load_camera_settings(sequence_dir() + "/settings.yaml");
  TumFrameSource base(seq, cam);
  AlteredSource source(base, std::move(order), std::move(alter));
  const std::unique_ptr<FrontEnd> fe = make_front_end("golden", ExtractorConfig{});
  Outcome o;
  RunOptions options;
  options.on_frame = [&](const FrameResult& f, size_t, size_t) {
    if (!f.warning.empty()) ++o.warnings;
  };
  o.run = run_slam(source, *fe, cam, TrackerConfig{}, options);
  return o;
}

std::vector<size_t> all_frames() {
  std::vector<size_t> v(40);
  for (size_t i = 0; i < v.size(); ++i) v[i] = i;
  return v;
}

void expect_a_pose_for_every_frame(const Outcome& o, size_t frames) {
  ASSERT_EQ(o.run.frames.size(), frames);
  for (const FrameResult& f : o.run.frames) EXPECT_TRUE(f.T_w_c.matrix().allFinite()) << f.index;
}

TEST(SlamOnSynthetic, AteBelowOneCentimetre) {
  const Outcome o = run_altered(all_frames(), nullptr);
  expect_a_pose_for_every_frame(o, 40);
  const TumSequence seq(sequence_dir());
  const AteResult ate = compute_ate(seq.groundtruth(), slam::trajectory_of(o.run));
  EXPECT_EQ(ate.count, 40u);
  EXPECT_LT(ate.rmse, 0.01) << "ATE RMSE " << ate.rmse << " m";
  EXPECT_EQ(o.warnings, 0);
  for (const FrameResult& f : o.run.frames) EXPECT_NE(f.state, TrackState::kLost) << f.index;
}

TEST(SlamOnSynthetic, TexturelessFramesAreReportedAndTrackedThrough) {
  const Outcome o = run_altered(all_frames(), [](size_t i, SlamInput& in) {
    if (i >= 15 && i < 18) std::fill(in.grey.pixels.begin(), in.grey.pixels.end(), uint8_t{128});
  });
  expect_a_pose_for_every_frame(o, 40);
  EXPECT_GE(o.warnings, 3);
  EXPECT_NE(o.run.frames.back().state, TrackState::kLost);
}

TEST(SlamOnSynthetic, AllZeroDepthIsReportedAndTrackedThrough) {
  const Outcome o = run_altered(all_frames(), [](size_t i, SlamInput& in) {
    if (i == 0 || (i >= 20 && i < 24)) in.depth_m.setTo(0.0f);
  });
  expect_a_pose_for_every_frame(o, 40);
  EXPECT_GE(o.warnings, 1);
}

TEST(SlamOnSynthetic, DuplicatedAndNonMonotonicTimestamps) {
  const Outcome o = run_altered(all_frames(), [](size_t i, SlamInput& in) {
    if (i == 10 || i == 11) {  // 11 repeats 10's stamp
      in.timestamp = 1000000000.0 + 10.0 / 30;
      in.timestamp_text = "1000000000.333333";
    }
    if (i == 25) {  // goes back in time
      in.timestamp = 1000000000.0 + 20.0 / 30;
      in.timestamp_text = "1000000000.666667";
    }
  });
  expect_a_pose_for_every_frame(o, 40);
  EXPECT_GE(o.warnings, 2);
}

TEST(SlamOnSynthetic, FramesMissingFromTheMiddle) {
  std::vector<size_t> order;
  for (size_t i = 0; i < 40; ++i)
    if (i < 12 || i >= 18) order.push_back(i);  // 6 frames (0.2 s) gone
  const Outcome o = run_altered(order, nullptr);
  expect_a_pose_for_every_frame(o, order.size());
  EXPECT_GE(o.warnings, 1) << "no warning about the gap";
  const TumSequence seq(sequence_dir());
  const AteResult ate = compute_ate(seq.groundtruth(), slam::trajectory_of(o.run));
  EXPECT_LT(ate.rmse, 0.05) << "lost after the gap";
}

}  // namespace
}  // namespace eslam::slam
