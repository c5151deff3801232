// The SLAM on the built-in synthetic sequence (eslam synth: exact depth and
// ground truth): the ATE is below 1 cm; and the run survives abuse. Each case
// checks the exact warning on exactly the frames that deserve one (its wording,
// the frame index and time stamp it names), that the frames that can still be
// tracked are tracked, and the accuracy of their poses against the ground
// truth, not merely that every pose is finite:
//  - textureless (flat grey) frames: lost, with the motion-model pose
//    (tracker.h), and tracking resumes on the next textured frame;
//  - all-zero depth (the first frame included): the frame adds no map points,
//    the map starts at the first frame with depth, depthless frames later on
//    are still tracked;
//  - a duplicated and a backwards time stamp: reported, and the tracking is
//    not disturbed (time stamps do not enter it);
//  - frames missing from the middle (a time gap and a jump in the motion):
//    reported on the frame after the gap, which is still tracked.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "dataset/tum_sequence.h"
#include "eval/ate.h"
#include "slam/front_end.h"
#include "slam/runner.h"
#include "slam/tum_frame_source.h"
#include "support/temp_dir.h"
#include "synth/writer.h"

namespace eslam::slam {
namespace {

constexpr size_t kFrames = 40;

// One synthetic sequence for every test of this file (40 frames, seed 4),
// written on first use and removed with its folder when the tests end.
class SyntheticSequence : public ::testing::Environment {
 public:
  const std::string& dir() {
    if (!folder_) {
      folder_ = std::make_unique<test::TempDir>("slam_synth");
      dir_ = folder_->path().string();
      synth::SequenceOptions o;
      o.frames = static_cast<int>(kFrames);
      o.seed = 4;
      synth::write_sequence(dir_, o);
    }
    return dir_;
  }
  void TearDown() override { folder_.reset(); }

 private:
  std::unique_ptr<test::TempDir> folder_;
  std::string dir_;
};
SyntheticSequence* const kSequence = static_cast<SyntheticSequence*>(
    ::testing::AddGlobalTestEnvironment(new SyntheticSequence));

const std::string& sequence_dir() { return kSequence->dir(); }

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
  RunResult run;              // poses as written (refined by local BA)
  std::vector<Pose> tracked;  // T_w_c of each frame as tracked (RunOptions::on_frame)
  std::vector<size_t> order;  // the synthetic frame each run frame shows
};

Outcome run_altered(std::vector<size_t> order, AlteredSource::Alter alter) {
  const TumSequence seq(sequence_dir());
  const Camera cam = load_camera_settings(sequence_dir() + "/settings.yaml");
  TumFrameSource base(seq, cam);
  AlteredSource source(base, order, std::move(alter));
  const std::unique_ptr<FrontEnd> fe = make_front_end("golden", ExtractorConfig{});
  Outcome o;
  o.order = std::move(order);
  RunOptions options;
  options.on_frame = [&](const FrameResult& f, size_t, size_t) { o.tracked.push_back(f.T_w_c); };
  o.run = run_slam(source, *fe, cam, TrackerConfig{}, options);
  return o;
}

std::vector<size_t> all_frames() {
  std::vector<size_t> v(kFrames);
  for (size_t i = 0; i < v.size(); ++i) v[i] = i;
  return v;
}

// The stamp of synthetic frame i as rgb.txt writes it.
std::string stamp_text(size_t i) { return synth::frame_stamp(static_cast<int>(i), 30); }

// How the runner and the tracker begin a warning: the run's frame index and
// the time stamp the frame came with.
std::string warning_prefix(size_t index, const std::string& stamp) {
  return "frame " + std::to_string(index) + " (" + stamp + "): ";
}

// The ATE of the run frames `keep` selects, each at the time stamp of the
// synthetic frame it shows (so altered time stamps do not change which ground
// truth pose it is compared with).
AteResult ate_of(const Outcome& o, const std::function<bool(size_t)>& keep) {
  const TumSequence seq(sequence_dir());
  const std::vector<StampedPose> all = trajectory_of(o.run);
  std::vector<StampedPose> est;
  for (size_t k = 0; k < all.size(); ++k) {
    if (!keep(k)) continue;
    StampedPose p = all[k];
    p.timestamp = seq.frames()[o.order[k]].timestamp;
    p.timestamp_text = seq.frames()[o.order[k]].timestamp_text;
    est.push_back(p);
  }
  return compute_ate(seq.groundtruth(), est);
}

// The distance of run frame k from the truth under the alignment `ate`
// found for other frames.
double error_under(const AteResult& ate, const Outcome& o, size_t k) {
  const TumSequence seq(sequence_dir());
  const StampedPose& gt = seq.groundtruth().at(o.order[k]);
  EXPECT_EQ(gt.timestamp, seq.frames()[o.order[k]].timestamp);
  return (ate.R_gt_est * o.run.frames[k].T_w_c.translation() + ate.t_gt_est - gt.t).norm();
}

void expect_a_pose_for_every_frame(const Outcome& o, size_t frames) {
  ASSERT_EQ(o.run.frames.size(), frames);
  ASSERT_EQ(o.tracked.size(), frames);
  for (const FrameResult& f : o.run.frames) EXPECT_TRUE(f.T_w_c.matrix().allFinite()) << f.index;
}

// Every frame `altered` holds for warns `message` (after the frame's
// prefix); every other frame has no warning.
void expect_warnings(const Outcome& o, const std::function<bool(size_t)>& altered,
                     const std::string& message) {
  for (const FrameResult& f : o.run.frames) {
    const size_t k = static_cast<size_t>(f.index);
    EXPECT_EQ(f.warning, altered(k) ? warning_prefix(k, stamp_text(k)) + message : "") << k;
  }
}

bool is_tracking(TrackState s) {
  return s == TrackState::kTracked || s == TrackState::kRelocalised;
}

TEST(SlamOnSynthetic, AteBelowOneCentimetre) {
  const Outcome o = run_altered(all_frames(), nullptr);
  expect_a_pose_for_every_frame(o, kFrames);
  const TumSequence seq(sequence_dir());
  const AteResult ate = compute_ate(seq.groundtruth(), slam::trajectory_of(o.run));
  EXPECT_EQ(ate.count, kFrames);
  EXPECT_LT(ate.rmse, 0.01) << "ATE RMSE " << ate.rmse << " m";
  std::cout << "unaltered: ATE RMSE " << ate.rmse << " m\n";
  for (const FrameResult& f : o.run.frames) {
    EXPECT_EQ(f.warning, "") << f.index;
    EXPECT_NE(f.state, TrackState::kLost) << f.index;
  }
}

TEST(SlamOnSynthetic, TexturelessFramesAreReportedAndTrackedThrough) {
  const auto grey = [](size_t i) { return i >= 15 && i < 18; };
  const Outcome o = run_altered(all_frames(), [&](size_t i, SlamInput& in) {
    if (grey(i)) std::fill(in.grey.pixels.begin(), in.grey.pixels.end(), uint8_t{128});
  });
  expect_a_pose_for_every_frame(o, kFrames);
  expect_warnings(o, grey,
                  "no usable features, tracking and relocalisation failed; motion-model pose used");
  for (const FrameResult& f : o.run.frames) {
    const size_t k = static_cast<size_t>(f.index);
    if (grey(k)) {
      EXPECT_EQ(f.state, TrackState::kLost) << k;
      EXPECT_EQ(f.features, 0) << k;
    } else if (k > 0) {
      // From the first textured frame after them on, tracked against the
      // same map (a restart would be kInitialised).
      EXPECT_TRUE(is_tracking(f.state)) << k << ": " << to_string(f.state);
    }
  }
  // A lost frame gets the constant-velocity prediction from the two frames
  // before it, T_c_w(k) = V T_c_w(k-1) with V = T_c_w(k-1) T_c_w(k-2)^-1, the
  // poses as tracked. (Exact when neither is a key frame, whose pose local BA
  // moves in the motion model before the prediction; lost frames never are, so
  // frame 17, after two lost frames, is always checked.)
  for (size_t k = 15; k < 18; ++k) {
    if (o.run.frames[k - 1].keyframe || o.run.frames[k - 2].keyframe) continue;
    const Pose T1 = o.tracked[k - 1].inverse(), T2 = o.tracked[k - 2].inverse();
    const Pose predicted = (T1 * T2.inverse() * T1).inverse();
    EXPECT_LT((o.tracked[k].translation() - predicted.translation()).norm(), 1e-9) << k;
    EXPECT_LT(rotation_angle(o.tracked[k].inverse() * predicted), 1e-9) << k;
  }
  ASSERT_FALSE(o.run.frames[15].keyframe);
  ASSERT_FALSE(o.run.frames[16].keyframe);
  // Measured: ATE RMSE of the 37 textured frames 2.07 mm (the unaltered run:
  // 2.25 mm); the lost frames, under that alignment, 5.1, 10.0, 16.1 mm off.
  const AteResult tracked = ate_of(o, [&](size_t k) { return !grey(k); });
  EXPECT_EQ(tracked.count, kFrames - 3);
  EXPECT_LT(tracked.rmse, 0.005);
  for (size_t k = 15; k < 18; ++k) {
    const double e = error_under(tracked, o, k);
    std::cout << "textureless: frame " << k << " (lost) " << e << " m from the truth\n";
    EXPECT_LT(e, 0.03) << k;
  }
  std::cout << "textureless: ATE RMSE of the 37 tracked frames " << tracked.rmse << " m\n";
}

TEST(SlamOnSynthetic, AllZeroDepthIsReportedAndTrackedThrough) {
  const auto no_depth = [](size_t i) { return i == 0 || (i >= 20 && i < 24); };
  const Outcome o = run_altered(all_frames(), [&](size_t i, SlamInput& in) {
    if (no_depth(i)) in.depth_m.setTo(0.0f);
  });
  expect_a_pose_for_every_frame(o, kFrames);
  expect_warnings(o, no_depth,
                  "no depth reading in the whole depth image: the frame adds no map points");
  // Frame 0 starts a map that gets no point, so frame 1 starts it again.
  EXPECT_EQ(o.run.frames[0].state, TrackState::kInitialised);
  EXPECT_EQ(o.run.frames[0].map_points, 0);
  EXPECT_EQ(o.run.frames[1].state, TrackState::kInitialised);
  EXPECT_GT(o.run.frames[1].map_points, 0);
  // Frames 20..23 still see the map's points: tracked, no point added.
  for (size_t k = 2; k < kFrames; ++k) {
    const TrackState state = o.run.frames[k].state;
    EXPECT_TRUE(is_tracking(state)) << k << ": " << to_string(state);
    if (no_depth(k)) {
      EXPECT_LE(o.run.frames[k].map_points, o.run.frames[k - 1].map_points) << k;
    }
  }
  // Frame 0 cannot be placed (no map, no motion yet: it stays at the pose the
  // map then starts from), so it is left out.
  const AteResult ate = ate_of(o, [](size_t k) { return k > 0; });
  std::cout << "all-zero depth: ATE RMSE of frames 1..39 " << ate.rmse << " m, of frames 20..23 "
            << ate_of(o, [&](size_t k) { return k > 0 && no_depth(k); }).rmse << " m\n";
  // Measured: 2.09 mm (frames 20..23 alone 1.08 mm).
  EXPECT_EQ(ate.count, kFrames - 1);
  EXPECT_LT(ate.rmse, 0.005);
}

TEST(SlamOnSynthetic, DuplicatedAndNonMonotonicTimestamps) {
  const std::string stamp10 = stamp_text(10), stamp20 = stamp_text(20);
  const Outcome o = run_altered(all_frames(), [&](size_t i, SlamInput& in) {
    if (i == 11) {  // repeats 10's stamp
      in.timestamp = std::stod(stamp10);
      in.timestamp_text = stamp10;
    }
    if (i == 25) {  // goes back in time, to frame 20's stamp
      in.timestamp = std::stod(stamp20);
      in.timestamp_text = stamp20;
    }
  });
  expect_a_pose_for_every_frame(o, kFrames);
  EXPECT_EQ(o.run.frames[11].warning,
            warning_prefix(11, stamp10) + "time stamp " + stamp10 +
                " is not after the previous frame's " + stamp10 +
                " (duplicated or out of order); tracked as the next frame");
  EXPECT_EQ(o.run.frames[25].warning,
            warning_prefix(25, stamp20) + "time stamp " + stamp20 +
                " is not after the previous frame's " + stamp_text(24) +
                " (duplicated or out of order); tracked as the next frame");
  for (const FrameResult& f : o.run.frames) {
    if (f.index == 11 || f.index == 25) continue;
    // Frame 26 is one interval after frame 24, the newest stamp before it: no
    // gap warning (measured from frame 25's stray stamp it would be 6 intervals).
    EXPECT_EQ(f.warning, "") << f.index;
  }
  for (const FrameResult& f : o.run.frames) {
    if (f.index > 0) {
      EXPECT_TRUE(is_tracking(f.state)) << f.index << ": " << to_string(f.state);
    }
  }
  const AteResult ate = ate_of(o, [](size_t) { return true; });
  std::cout << "time stamps: ATE RMSE " << ate.rmse << " m\n";
  // Measured: 2.25 mm, the unaltered run's.
  EXPECT_EQ(ate.count, kFrames);
  EXPECT_LT(ate.rmse, 0.005);
}

TEST(SlamOnSynthetic, FramesMissingFromTheMiddle) {
  std::vector<size_t> order;
  for (size_t i = 0; i < kFrames; ++i)
    if (i < 12 || i >= 18) order.push_back(i);  // 6 frames (0.2 s) gone
  const Outcome o = run_altered(order, nullptr);
  expect_a_pose_for_every_frame(o, order.size());
  // The frame after the gap (run frame 12, synthetic frame 18): 7 intervals.
  EXPECT_EQ(o.run.frames[12].warning,
            warning_prefix(12, stamp_text(18)) +
                "a gap of 0.233 s after the previous frame, 7.0 times the interval before it "
                "(frames missing?)");
  for (const FrameResult& f : o.run.frames) {
    if (f.index != 12) {
      EXPECT_EQ(f.warning, "") << f.index;
    }
    if (f.index > 0) {
      EXPECT_TRUE(is_tracking(f.state)) << f.index << ": " << to_string(f.state);
    }
  }
  const AteResult ate = ate_of(o, [](size_t) { return true; });
  const AteResult after = ate_of(o, [](size_t k) { return k >= 12; });
  std::cout << "gap: ATE RMSE " << ate.rmse << " m, after the gap " << after.rmse << " m\n";
  // Measured: 1.99 mm (the 22 frames after the gap: 1.68 mm).
  EXPECT_EQ(ate.count, order.size());
  EXPECT_LT(ate.rmse, 0.005) << "lost after the gap";
  EXPECT_LT(after.rmse, 0.005) << "lost after the gap";
}

}  // namespace
}  // namespace eslam::slam
