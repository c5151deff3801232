// The tracker's robust tracking: a frame FM cannot track (the camera moved
// beyond FM's window) is found by the retry's wider search; with the retry
// off, relocalisation against the key frames finds it; a frame nothing
// matches is lost without the map restarting at once.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "slam/golden_front_end.h"
#include "slam/rolling_shutter.h"
#include "slam/tracker.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

struct World {
  Camera cam = test::pinhole_camera();
  std::vector<Eigen::Vector3d> points;
  std::vector<Descriptor> descriptors;
};

World make_world(int n, unsigned seed) {
  World w;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-1.6, 1.6), y(-1.2, 1.2), z(2.0, 3.0);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < n; ++i) {
    w.points.emplace_back(x(rng), y(rng), z(rng));
    Descriptor d;
    for (uint8_t& b : d) b = static_cast<uint8_t>(byte(rng));
    w.descriptors.push_back(d);
  }
  return w;
}

// The frame whose point i is at camera coordinates p_c(i): one level-0
// feature per point in view, with its depth.
Frame view_of(const World& w, int index, const std::function<Eigen::Vector3d(size_t)>& p_c) {
  Frame f;
  f.index = index;
  f.timestamp = index;
  f.timestamp_text = std::to_string(index);
  f.width = w.cam.width;
  f.height = w.cam.height;
  for (size_t i = 0; i < w.points.size(); ++i) {
    const Eigen::Vector3d p = p_c(i);
    if (p.z() < 0.5) continue;
    const Eigen::Vector2d uv(w.cam.fx * p.x() / p.z() + w.cam.cx,
                             w.cam.fy * p.y() / p.z() + w.cam.cy);
    if (uv.x() < 5 || uv.y() < 5 || uv.x() > f.width - 5 || uv.y() > f.height - 5) continue;
    Feature feat;
    feat.descriptor = w.descriptors[i];
    f.features.push_back(feat);
    f.uv.push_back(uv);
    f.depth_m.push_back(p.z());
    f.sigma_px.push_back(1.0);
  }
  return f;
}

// The frame a camera at T_w_c sees.
Frame view(const World& w, int index, const Pose& T_w_c) {
  const Pose T_c_w = T_w_c.inverse();
  return view_of(w, index, [&](size_t i) { return T_c_w * w.points[i]; });
}

class TrackerTest : public ::testing::Test {
 protected:
  // Starts the map at frame 0 (identity) and tracks frame 1 from `T_w_c1`.
  Estimate second_frame(const TrackerConfig& config, const Pose& T_w_c1) {
    tracker_ = std::make_unique<Tracker>(world_.cam, config);
    const Frame f0 = view(world_, 0, Pose::Identity());
    const Estimate e0 = tracker_->estimate(f0, MatchSet{});
    EXPECT_EQ(e0.state, TrackState::kInitialised);
    EXPECT_TRUE(tracker_->commit(f0, e0));
    tracker_->update_map(f0, e0);
    const Frame f1 = view(world_, 1, T_w_c1);
    const MatchSet fm = match_local_map(f1, tracker_->map(), tracker_->fm_prediction(1), world_.cam,
                                        config.matcher, fe_);
    fm_matches_ = fm.matches.size();
    return tracker_->estimate(f1, fm);
  }

  World world_ = make_world(400, 7);
  GoldenFrontEnd fe_{ExtractorConfig{}};
  std::unique_ptr<Tracker> tracker_;
  size_t fm_matches_ = 0;
};

// 0.3 m sideways at 2-3 m: the points move 50-80 pixels, beyond FM's 40.
const Pose kSideways = test::make_pose(0, {0, 1, 0}, {0.3, 0, 0});

TEST_F(TrackerTest, TheRetryFindsAFrameBeyondFmsWindow) {
  const TrackerConfig config;
  const Estimate e = second_frame(config, kSideways);
  EXPECT_LT(fm_matches_, static_cast<size_t>(config.min_tracked));
  EXPECT_EQ(e.state, TrackState::kTracked);
  EXPECT_GT(e.inliers, 200);
  EXPECT_LT((e.T_c_w.inverse().translation() - kSideways.translation()).norm(), 1e-3);
}

TEST_F(TrackerTest, RelocalisationFindsItWithoutTheRetry) {
  TrackerConfig config;
  config.retry_matcher.window_px = 0;
  const Estimate e = second_frame(config, kSideways);
  EXPECT_EQ(e.state, TrackState::kRelocalised);
  EXPECT_GT(e.inliers, 200);
  EXPECT_LT((e.T_c_w.inverse().translation() - kSideways.translation()).norm(), 1e-3);
}

TEST_F(TrackerTest, AFrameNothingMatchesIsLostAndTheMapStays) {
  TrackerConfig config;
  config.reinit_after_lost = 2;
  second_frame(config, Pose::Identity());
  Frame blank = view(make_world(400, 8), 1, Pose::Identity());  // other descriptors
  for (int k = 1; k <= 3; ++k) {
    blank.index = k;
    const MatchSet fm = match_local_map(blank, tracker_->map(), tracker_->fm_prediction(k),
                                        world_.cam, config.matcher, fe_);
    const Estimate e = tracker_->estimate(blank, fm);
    // Two lost frames in a row, then the map restarts.
    EXPECT_EQ(e.state, k <= 2 ? TrackState::kLost : TrackState::kInitialised) << "frame " << k;
    EXPECT_EQ(tracker_->commit(blank, e), k == 3);
    if (k == 3) tracker_->update_map(blank, e);
  }
}

// A rolling-shutter camera at rest until t = 0, then turning at omega (rad/s,
// its own frame) about its centre: frame k's middle row is seen at
// t_k = k / 30 s from T_c_w(t) = Exp(omega t) T_c_w(0), and a point on raw row
// v at t_k + row_time_s(v) (found by fixed-point iteration). Frame 0, at rest,
// starts the map with the scene as it is; a camera turning from the start
// would give the map its shear, and later frames would then match it best
// unrectified.
Frame rolling_view(const World& w, int index, const Eigen::Vector3d& omega, double readout) {
  const double t = index / 30.0;
  Camera cam = w.cam;
  cam.readout_s = readout;
  const Pose T_c_w = test::rotation_pose(omega * t);  // T_c_w(0) the identity
  Frame f = view_of(w, index, [&](size_t i) {
    const Eigen::Vector3d p_mid = T_c_w * w.points[i];
    Eigen::Vector3d p = p_mid;
    for (int it = 0; it < 30; ++it)
      p = test::rotation_pose(omega * row_time_s(cam, cam.fy * p.y() / p.z() + cam.cy)) * p_mid;
    return p;
  });
  f.timestamp = t;
  return f;
}

// The largest rotation error (degrees) of frames 5..11 of the turning camera
// tracked with `tracker_readout` (the images' is 30 ms). Frame 1 is not
// rectified (no velocity is known before it): its pose is 0.8 degrees off and
// its points carry its shear, so the rectified frames after it keep about
// 0.1 degree of error; unrectified, every frame is 0.7 degrees off.
double turning_error_deg(const World& w, double tracker_readout, GoldenFrontEnd& fe) {
  const Eigen::Vector3d omega(0.3, 1.5, 0.4);  // rad/s: fr1/rpy's pace
  Camera cam = w.cam;
  cam.readout_s = tracker_readout;
  const TrackerConfig config;
  Tracker tracker(cam, config);
  double worst = 0;
  for (int k = 0; k < 12; ++k) {
    Frame f = rolling_view(w, k, k == 0 ? Eigen::Vector3d::Zero() : omega, 0.030);
    const MatchSet fm = k == 0 ? MatchSet{}
                               : match_local_map(f, tracker.map(), tracker.fm_prediction(k), cam,
                                                 config.matcher, fe);
    tracker.rectify(f);
    const Estimate e = tracker.estimate(f, fm);
    EXPECT_NE(e.state, TrackState::kLost) << "frame " << k;
    if (tracker.commit(f, e)) tracker.update_map(f, e);
    const Pose error = e.T_c_w * test::rotation_pose(omega * (k / 30.0)).inverse();
    if (k >= 5) worst = std::max(worst, rotation_angle(error) * 180 / M_PI);
  }
  return worst;
}

TEST_F(TrackerTest, RectifiedRollingShutterFramesTrackTheirMiddleRow) {
  const double rectified = turning_error_deg(world_, 0.030, fe_);
  const double global = turning_error_deg(world_, 0, fe_);
  EXPECT_LT(rectified, 0.2);
  EXPECT_GT(global, 3 * rectified);
}

}  // namespace
}  // namespace eslam::slam
