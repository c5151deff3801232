// The runner on real frames: the pipelined order and the sequential order give
// the same trajectory, bit for bit, and every frame gets a pose. Bad frames
// (a file missing, corrupt, of the wrong kind or size: ../dataset/bad_sequence.h)
// are skipped the same way in both orders, as if they were not in the
// sequence, or with `strict` end the run there; other errors stop it.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "../dataset/bad_sequence.h"
#include "slam/front_end.h"
#include "slam/runner.h"
#include "slam/tum_frame_source.h"
#include "slam_data.h"
#include "support/images.h"
#include "support/temp_dir.h"

namespace eslam::slam {
namespace {

RunResult run(const TumSequence& seq, size_t frames, bool pipeline, const std::string& backend,
              const TrackerConfig& config = TrackerConfig{},
              std::vector<FrameResult>* as_tracked = nullptr, bool strict = false) {
  const Camera cam = camera_for_sequence(seq);
  TumFrameSource source(seq, cam, frames);
  const std::unique_ptr<FrontEnd> fe = make_front_end(backend, ExtractorConfig{});
  RunOptions options;
  options.pipeline = pipeline;
  options.strict = strict;
  if (as_tracked)
    options.on_frame = [&](const FrameResult& f, size_t, size_t) { as_tracked->push_back(f); };
  return run_slam(source, *fe, cam, config, options);
}

void expect_identical(const RunResult& a, const RunResult& b, bool same_indices = true) {
  ASSERT_EQ(a.frames.size(), b.frames.size());
  int keyframes = 0;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    const FrameResult& x = a.frames[i];
    const FrameResult& y = b.frames[i];
    EXPECT_EQ(x.timestamp_text, y.timestamp_text);
    if (same_indices) {
      EXPECT_EQ(x.index, y.index);
    }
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

  // Without local BA and the final one the trajectory is the tracked poses.
  TrackerConfig no_ba;
  no_ba.bundle.window = 0;
  no_ba.final_bundle_enabled = false;
  tracked.clear();
  const RunResult plain = run(*seq, 20, false, "golden", no_ba, &tracked);
  for (size_t i = 0; i < tracked.size(); ++i)
    EXPECT_TRUE(plain.frames[i].T_w_c.isApprox(tracked[i].T_w_c, 1e-12)) << "frame " << i;
}

// The bundle adjustment of the whole map after the last frame moves every key
// frame but the first, and each other frame with its reference key frame; it
// changes nothing that tracking saw.
TEST(Runner, TheFinalBundleAdjustmentMovesTheKeyFramesAndTheirFrames) {
  ESLAM_REQUIRE_SEQUENCE(seq, test::kRpy);
  TrackerConfig off;
  off.final_bundle_enabled = false;
  std::vector<FrameResult> tracked_on, tracked_off;
  const RunResult on = run(*seq, 40, false, "golden", TrackerConfig{}, &tracked_on);
  const RunResult plain = run(*seq, 40, false, "golden", off, &tracked_off);
  EXPECT_EQ(plain.final_bundle.keyframes, 0);
  ASSERT_EQ(on.frames.size(), plain.frames.size());
  ASSERT_EQ(tracked_on.size(), tracked_off.size());
  for (size_t i = 0; i < tracked_on.size(); ++i)
    EXPECT_TRUE(tracked_on[i].T_w_c.matrix() == tracked_off[i].T_w_c.matrix()) << "frame " << i;

  int keyframes = 0, moved = 0, followed = 0;
  size_t reference = 0;
  for (size_t i = 0; i < on.frames.size(); ++i) {
    const Pose& a = on.frames[i].T_w_c;
    const Pose& b = plain.frames[i].T_w_c;
    if (on.frames[i].keyframe) {
      reference = i;
      ++keyframes;
      if (i == 0) {
        EXPECT_TRUE(a.matrix() == b.matrix()) << "the first key frame holds the gauge";
      } else {
        moved += (a.translation() - b.translation()).norm() > 1e-5 ? 1 : 0;
      }
      continue;
    }
    const Pose rel_on = on.frames[reference].T_w_c.inverse() * a;
    const Pose rel_off = plain.frames[reference].T_w_c.inverse() * b;
    EXPECT_TRUE(rel_on.isApprox(rel_off, 1e-9)) << "frame " << i;
    ++followed;
  }
  EXPECT_EQ(on.final_bundle.keyframes, keyframes - 1);
  EXPECT_EQ(on.final_bundle.fixed_keyframes, 1);
  EXPECT_GT(on.final_bundle.points, 100);
  EXPECT_GT(moved, keyframes / 2);
  EXPECT_GT(followed, 20);
  EXPECT_GE(on.final_bundle_ms, 0);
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

// Each software back end extracts with the configuration it was made with.
TEST(Runner, FrontEndsExtractWithTheirConfig) {
  const GreyImage image = eslam::test::block_noise_image(640, 480, 7);
  ExtractorConfig few;
  few.max_features = 20;
  few.descriptor = DescriptorKind::kSteeredBrief;
  EXPECT_EQ(make_front_end("golden", few)->name(), "golden/orb");
  for (const char* backend : {"golden", "opencv"}) {
    EXPECT_GT(make_front_end(backend, ExtractorConfig{})->extract(image).size(), 20u) << backend;
    EXPECT_LE(make_front_end(backend, few)->extract(image).size(), 20u) << backend;
  }
}

// ------------------------------------------------------------------ bad frames

// Synthetic frames: one textured image seen from a standing camera (a wall
// 1 m away), blank (featureless) for those in `blank`; those in `bad` throw
// BadFrameError, `broken` a plain std::runtime_error (not about one frame's
// files).
class FaultySource : public BlankSource {
 public:
  FaultySource(size_t frames, std::set<size_t> bad, size_t broken = static_cast<size_t>(-1),
               std::set<size_t> blank = {})
      : frames_(frames), bad_(std::move(bad)), broken_(broken), blank_(std::move(blank)) {}
  size_t size() const override { return frames_; }
  SlamInput load(size_t index) override {
    if (bad_.count(index))
      throw BadFrameError("cannot decode depth image d/" + std::to_string(index) + ".png",
                          std::to_string(index));
    if (index == broken_) throw std::runtime_error("the disk is on fire");
    SlamInput in = BlankSource::load(index);
    if (!blank_.count(index)) in.grey = eslam::test::block_noise_image(640, 480, 7);
    return in;
  }

 private:
  size_t frames_;
  std::set<size_t> bad_;
  size_t broken_;
  std::set<size_t> blank_;
};

TEST(Runner, BadFramesAreSkippedInOrderWithAWarning) {
  const std::unique_ptr<FrontEnd> fe = make_front_end("golden", ExtractorConfig{});
  for (bool pipeline : {true, false}) {
    SCOPED_TRACE(pipeline ? "pipeline" : "sequential");
    // Bad: the first, two in a row, the last; 6 has no features (lost).
    FaultySource source(8, {0, 3, 4, 7}, static_cast<size_t>(-1), {6});
    RunOptions options;
    options.pipeline = pipeline;
    std::vector<std::pair<int, bool>> seen;  // (index, skipped) as on_frame saw them
    std::vector<size_t> done;
    options.on_frame = [&](const FrameResult& f, size_t d, size_t total) {
      seen.emplace_back(f.index, f.skipped);
      done.push_back(d);
      EXPECT_EQ(total, 8u);
    };
    const RunResult r = run_slam(source, *fe, camera_preset("freiburg1"), TrackerConfig{}, options);
    EXPECT_EQ(seen, (std::vector<std::pair<int, bool>>{
                        {0, true}, {1, false}, {2, false}, {3, true}, {4, true}, {5, false},
                        {6, false}, {7, true}}));
    EXPECT_EQ(done, (std::vector<size_t>{1, 2, 3, 4, 5, 6, 7, 8}));
    ASSERT_EQ(r.frames.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(r.frames[i].index, (std::vector<int>{1, 2, 5, 6})[i]);
      EXPECT_FALSE(r.frames[i].skipped);
      EXPECT_TRUE(r.frames[i].T_w_c.matrix().allFinite());
    }
    // Every warning names the frame by its index in the source, the
    // tracker's too (it counts frame 6 as its 3rd, 0-based).
    EXPECT_EQ(r.frames[2].warning,
              "frame 5 (5): a gap of 3.000 s after the previous frame, 3.0 times the interval "
              "before it (frames missing?)");
    EXPECT_EQ(r.frames[3].warning,
              "frame 6 (6): no usable features, tracking and relocalisation failed; "
              "motion-model pose used");
    ASSERT_EQ(r.skipped.size(), 4u);
    for (const FrameResult& f : r.skipped) {
      const std::string k = std::to_string(f.index);
      EXPECT_TRUE(f.skipped);
      EXPECT_EQ(f.timestamp_text, k);
      EXPECT_EQ(f.warning, "frame " + k + " (" + k + "): skipped, no pose: cannot decode depth "
                           "image d/" + k + ".png");
    }
    EXPECT_EQ(r.stopped, "");
    EXPECT_EQ(trajectory_of(r).size(), 4u);
  }
}

TEST(Runner, StrictStopsBeforeTheFirstBadFrame) {
  const std::unique_ptr<FrontEnd> fe = make_front_end("golden", ExtractorConfig{});
  for (bool pipeline : {true, false}) {
    SCOPED_TRACE(pipeline ? "pipeline" : "sequential");
    for (size_t first_bad : {0u, 2u, 5u}) {
      FaultySource source(6, {first_bad, 5});
      RunOptions options;
      options.pipeline = pipeline;
      options.strict = true;
      const RunResult r =
          run_slam(source, *fe, camera_preset("freiburg1"), TrackerConfig{}, options);
      const std::string k = std::to_string(first_bad);
      EXPECT_EQ(r.stopped,
                "frame " + k + " (" + k + "): cannot decode depth image d/" + k + ".png");
      EXPECT_EQ(r.frames.size(), first_bad);
      EXPECT_TRUE(r.skipped.empty());
    }
  }
}

TEST(Runner, OtherLoadErrorsStopTheRun) {
  const std::unique_ptr<FrontEnd> fe = make_front_end("golden", ExtractorConfig{});
  for (bool pipeline : {true, false}) {
    for (size_t broken : {0u, 3u}) {
      FaultySource source(6, {1}, broken);
      RunOptions options;
      options.pipeline = pipeline;
      try {
        run_slam(source, *fe, camera_preset("freiburg1"), TrackerConfig{}, options);
        ADD_FAILURE() << "no error, pipeline " << pipeline << ", frame " << broken;
      } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "the disk is on fire");
      }
    }
  }
}

// The real fr1/rpy frames with every kind of bad frame among them: in both
// orders each is skipped with a warning naming its file, every other frame
// has a pose, and the trajectory is bit for bit the one of the same sequence
// with the bad frames left out of its lists.
class RunnerBadFrames : public ::testing::Test {
 protected:
  static constexpr size_t kFrames = 36;
  // A sequence folder of its own (the name tells the camera, freiburg1).
  std::string folder(const std::string& name) {
    return (dir_.path() / name / test::kRpy).string();
  }
  eslam::test::TempDir dir_{"runner_bad_frames"};
};

TEST_F(RunnerBadFrames, EveryKindIsSkippedAndTheOtherFramesTracked) {
  ESLAM_REQUIRE_SEQUENCE(real, test::kRpy);
  using eslam::test::BadKind;
  // The first frame, two in a row, the last, and every kind.
  const std::map<size_t, BadKind> bad = {
      {0, BadKind::kMissingDepth},   {4, BadKind::kGarbageDepth},  {8, BadKind::kRgbSize},
      {11, BadKind::kTruncatedRgb},  {14, BadKind::kMissingRgb},   {17, BadKind::kDepthSize},
      {20, BadKind::kDepth8Bit},     {21, BadKind::kTruncatedDepth}, {25, BadKind::kRgbSizeOnly},
      {35, BadKind::kGarbageRgb}};
  std::set<size_t> bad_set;
  for (const auto& b : bad) bad_set.insert(b.first);
  ASSERT_EQ(bad.size(), eslam::test::kAllBadKinds.size());
  const eslam::test::BadSequence with_bad =
      eslam::test::write_bad_sequence(*real, folder("bad"), kFrames, bad);
  const eslam::test::BadSequence without =
      eslam::test::write_bad_sequence(*real, folder("omitted"), kFrames, {}, bad_set);
  const TumSequence seq(with_bad.dir), omitted(without.dir);
  ASSERT_EQ(seq.frames().size(), kFrames);
  ASSERT_EQ(omitted.frames().size(), kFrames - bad.size());

  const RunResult piped = run(seq, 0, true, "golden");
  const RunResult sequential = run(seq, 0, false, "golden");
  expect_identical(piped, sequential);
  expect_identical(piped, run(omitted, 0, false, "golden"), /*same_indices=*/false);
  for (const RunResult* r : {&piped, &sequential}) {
    EXPECT_EQ(r->stopped, "");
    ASSERT_EQ(r->frames.size() + r->skipped.size(), kFrames);
    size_t next_good = 0;
    for (const FrameResult& f : r->frames) {
      while (bad_set.count(next_good)) ++next_good;
      EXPECT_EQ(f.index, static_cast<int>(next_good));
      EXPECT_EQ(f.timestamp_text, with_bad.stamps[next_good]);
      EXPECT_NE(f.state, TrackState::kLost) << f.index;
      // After skipped frames the runner may see a gap (2.5 intervals: always
      // after two in a row, after one when the interval before was short).
      if (next_good >= 2 && bad_set.count(next_good - 1) && bad_set.count(next_good - 2))
        EXPECT_NE(f.warning.find("a gap of"), std::string::npos) << f.index << ": " << f.warning;
      else if (next_good >= 1 && bad_set.count(next_good - 1) && !f.warning.empty())
        EXPECT_NE(f.warning.find("a gap of"), std::string::npos) << f.index << ": " << f.warning;
      else
        EXPECT_EQ(f.warning, "") << f.index;
      ++next_good;
    }
    ASSERT_EQ(r->skipped.size(), bad.size());
    auto b = bad.begin();
    for (const FrameResult& f : r->skipped) {
      const size_t k = b->first;
      ++b;
      EXPECT_EQ(f.index, static_cast<int>(k));
      EXPECT_EQ(f.timestamp_text, with_bad.stamps[k]);
      const std::string prefix =
          "frame " + std::to_string(k) + " (" + with_bad.stamps[k] + "): skipped, no pose: ";
      EXPECT_EQ(f.warning.rfind(prefix, 0), 0u) << f.warning;
      EXPECT_NE(f.warning.find(with_bad.bad_file[k]), std::string::npos) << f.warning;
    }
  }
  // What each kind says (one frame of each).
  const auto warning_of = [&](size_t k) {
    for (const FrameResult& f : piped.skipped)
      if (f.index == static_cast<int>(k)) return f.warning;
    return std::string();
  };
  EXPECT_NE(warning_of(0).find("cannot open depth image"), std::string::npos) << warning_of(0);
  EXPECT_NE(warning_of(4).find("cannot decode depth image"), std::string::npos) << warning_of(4);
  EXPECT_NE(warning_of(8).find("is 320x240 but camera 'freiburg1' and the frames before it are "
                               "640x480"),
            std::string::npos)
      << warning_of(8);
  EXPECT_NE(warning_of(11).find("cannot decode image"), std::string::npos) << warning_of(11);
  EXPECT_NE(warning_of(14).find("cannot open image"), std::string::npos) << warning_of(14);
  EXPECT_NE(warning_of(17).find("is 320x240 but its RGB image"), std::string::npos)
      << warning_of(17);
  EXPECT_NE(warning_of(20).find("8 bits; a TUM depth map is a 16-bit"), std::string::npos)
      << warning_of(20);
  EXPECT_NE(warning_of(21).find("cannot decode depth image"), std::string::npos) << warning_of(21);
  EXPECT_NE(warning_of(25).find("is 640x480 but its RGB image"), std::string::npos)
      << warning_of(25);
  EXPECT_NE(warning_of(35).find("cannot decode image"), std::string::npos) << warning_of(35);
}

// Strict: the run ends before the first bad frame, in both orders, with the
// poses a run of the frames before it gives.
TEST_F(RunnerBadFrames, StrictStopsAtTheFirstBadFrame) {
  ESLAM_REQUIRE_SEQUENCE(real, test::kRpy);
  using eslam::test::BadKind;
  const eslam::test::BadSequence s = eslam::test::write_bad_sequence(
      *real, folder("strict"), 30, {{20, BadKind::kTruncatedDepth}, {24, BadKind::kRgbSize}});
  const TumSequence seq(s.dir);
  const RunResult before = run(seq, 20, false, "golden");
  for (bool pipeline : {true, false}) {
    SCOPED_TRACE(pipeline ? "pipeline" : "sequential");
    const RunResult r = run(seq, 0, pipeline, "golden", TrackerConfig{}, nullptr, /*strict=*/true);
    EXPECT_EQ(r.stopped.rfind("frame 20 (" + s.stamps[20] + "): cannot decode depth image " +
                                  s.bad_file[20],
                              0),
              0u)
        << r.stopped;
    EXPECT_TRUE(r.skipped.empty());
    expect_identical(r, before);
  }
}

// The first frame that loads decides the size: of another size than the
// camera, it is the settings' fault and the run stops, in both orders.
TEST_F(RunnerBadFrames, FirstFrameOfAnotherSizeThanTheCameraStopsTheRun) {
  ESLAM_REQUIRE_SEQUENCE(real, test::kRpy);
  using eslam::test::BadKind;
  const eslam::test::BadSequence s = eslam::test::write_bad_sequence(
      *real, folder("size"), 4, {{0, BadKind::kMissingRgb}, {1, BadKind::kRgbSize}});
  const TumSequence seq(s.dir);
  for (bool pipeline : {true, false}) {
    try {
      run(seq, 0, pipeline, "golden");
      ADD_FAILURE() << "no error, pipeline " << pipeline;
    } catch (const BadFrameError& e) {
      ADD_FAILURE() << "skipped as a bad frame: " << e.what();
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(s.bad_file[1] + " is 320x240 but camera 'freiburg1' is 640x480"),
                std::string::npos)
          << m;
      EXPECT_NE(m.find("check --settings"), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace eslam::slam
