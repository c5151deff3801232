// Local BA: key frames of a known scene, the window's poses and the points
// disturbed; the adjustment brings them back, holds the rest, and drops
// observations that do not fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "slam/local_bundle_adjuster.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

struct World {
  Camera camera = test::pinhole_camera();
  std::vector<Pose> T_w_c;              // truth per key frame
  std::vector<Eigen::Vector3d> points;  // truth
  Map map;
};

// `keyframes` cameras along x looking down z at `n` points 2-4 m away; each
// key frame observes every point in its view, exactly, with depth.
World make_world(int keyframes, int n, unsigned seed) {
  World w;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-1.5, 2.5), uy(-1.0, 1.0), uz(2.0, 4.0);
  for (int i = 0; i < n; ++i) {
    w.points.emplace_back(ux(rng), uy(rng), uz(rng));
    MapPoint p;
    p.p_w = w.points.back();
    w.map.add_point(p);
  }
  for (int k = 0; k < keyframes; ++k) {
    w.T_w_c.push_back(test::make_pose(0.02 * k, {0, 1, 0}, {0.1 * k, 0.01 * k, 0}));
    KeyFrame kf;
    kf.frame_index = 3 * k;
    kf.T_w_c = w.T_w_c.back();
    const Pose T_c_w = kf.T_w_c.inverse();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p_c = T_c_w * w.points[static_cast<size_t>(i)];
      const Eigen::Vector2d uv(w.camera.fx * p_c.x() / p_c.z() + w.camera.cx,
                               w.camera.fy * p_c.y() / p_c.z() + w.camera.cy);
      if (uv.x() < 0 || uv.y() < 0 || uv.x() >= 640 || uv.y() >= 480) continue;
      kf.observations.push_back({w.map.points()[static_cast<size_t>(i)].id, uv, 1.0, p_c.z()});
    }
    w.map.add_keyframe(kf);
  }
  return w;
}

// Key frames observing each point, by point id.
std::vector<int> views(const Map& map, size_t first_keyframe = 0) {
  std::vector<int> out(map.points().empty() ? 0 : map.points().back().id + 1, 0);
  for (size_t k = first_keyframe; k < map.keyframes().size(); ++k)
    for (const Observation& o : map.keyframes()[k].observations) ++out.at(o.point_id);
  return out;
}

double position_error(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

TEST(LocalBundleAdjuster, RecoversTheWindowAndHoldsTheRest) {
  World w = make_world(8, 300, 1);
  LocalBundleConfig config;
  config.window = 5;  // key frames 3..7 move
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0, 0.01);
  std::vector<KeyFrame>& kfs = w.map.keyframes();
  for (size_t k = 3; k < kfs.size(); ++k)
    kfs[k].T_w_c = test::make_pose(0.01, {1, 2, 3}, {noise(rng), noise(rng), noise(rng)}) *
                   kfs[k].T_w_c;
  for (MapPoint& p : w.map.points()) p.p_w += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  // Points the window sees move; the others (seen by held key frames only) stay.
  const std::vector<int> window_views = views(w.map, 3), all_views = views(w.map);
  const std::vector<MapPoint> disturbed = w.map.points();

  const LocalBundleStats stats = adjust_local_map(w.map, w.camera, config);
  EXPECT_EQ(stats.keyframes, 5);
  EXPECT_EQ(stats.fixed_keyframes, 3);
  EXPECT_EQ(stats.outliers, 0);
  for (size_t k = 0; k < kfs.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_LT(position_error(kfs[k].T_w_c, w.T_w_c[k]), 1e-6);
    EXPECT_LT(rotation_angle(kfs[k].T_w_c.inverse() * w.T_w_c[k]), 1e-7);
  }
  int moved = 0;
  for (size_t i = 0; i < w.points.size(); ++i) {
    SCOPED_TRACE(i);
    if (window_views[i] > 0 && all_views[i] >= 2) {
      EXPECT_LT((w.map.points()[i].p_w - w.points[i]).norm(), 1e-6);
      ++moved;
    } else {
      EXPECT_EQ(w.map.points()[i].p_w, disturbed[i].p_w);
    }
  }
  EXPECT_EQ(stats.points, moved);
  EXPECT_GT(moved, 200);
}

TEST(LocalBundleAdjuster, HeldKeyFramesDoNotMove) {
  World w = make_world(8, 300, 3);
  const Pose held = w.map.keyframes()[2].T_w_c;
  w.map.keyframes()[2].T_w_c = test::make_pose(0, {0, 0, 1}, {0.05, 0, 0}) * held;
  const Pose disturbed = w.map.keyframes()[2].T_w_c;
  LocalBundleConfig config;
  config.window = 5;  // key frames 3..7 move, 2 sees their points
  adjust_local_map(w.map, w.camera, config);
  EXPECT_TRUE(w.map.keyframes()[2].T_w_c.isApprox(disturbed));
}

TEST(LocalBundleAdjuster, AWindowAsLargeAsTheMapHoldsTheFirstKeyFrame) {
  World w = make_world(3, 200, 4);
  for (KeyFrame& kf : w.map.keyframes())
    kf.T_w_c = test::make_pose(0.005, {0, 1, 0}, {0.02, 0, 0}) * kf.T_w_c;
  const Pose first = w.map.keyframes()[0].T_w_c;
  const LocalBundleStats stats = adjust_local_map(w.map, w.camera, LocalBundleConfig{});
  EXPECT_EQ(stats.keyframes, 2);
  EXPECT_EQ(stats.fixed_keyframes, 1);
  EXPECT_TRUE(w.map.keyframes()[0].T_w_c.isApprox(first));
  // The others follow the first: the scene is consistent up to its motion.
  const Pose shift = first * w.T_w_c[0].inverse();
  for (size_t k = 1; k < 3; ++k)
    EXPECT_LT(position_error(w.map.keyframes()[k].T_w_c, shift * w.T_w_c[k]), 1e-6) << k;
}

TEST(LocalBundleAdjuster, TheCovisibleWindowMovesWhatSharesPointsWithTheNewest) {
  // Key frames 0..7 along x: the newest (7) shares more points with its
  // neighbours than with the first key frames.
  World w = make_world(8, 300, 6);
  LocalBundleConfig config;
  config.covisible = true;
  config.window = 10;
  std::vector<int> shared(8, 0);
  std::vector<char> newest_sees(w.points.size() + 1, 0);
  for (const Observation& o : w.map.keyframes()[7].observations) newest_sees.at(o.point_id) = 1;
  for (size_t k = 0; k < 8; ++k)
    for (const Observation& o : w.map.keyframes()[k].observations)
      shared[k] += newest_sees[o.point_id];
  // The threshold between the farthest key frame's share and the nearest's.
  ASSERT_LT(shared[0], shared[6]);
  config.min_shared = (shared[0] + shared[6]) / 2 + 1;
  int expected_moving = 1;
  for (size_t k = 0; k < 7; ++k) expected_moving += shared[k] >= config.min_shared;
  ASSERT_GT(expected_moving, 1);
  ASSERT_LT(expected_moving, 8);
  std::vector<Pose> before;
  for (KeyFrame& kf : w.map.keyframes()) {
    kf.T_w_c = test::make_pose(0.004, {0, 1, 0}, {0.01, 0, 0}) * kf.T_w_c;
    before.push_back(kf.T_w_c);
  }
  const LocalBundleStats stats = adjust_local_map(w.map, w.camera, config);
  EXPECT_EQ(stats.keyframes, expected_moving);
  EXPECT_GT(stats.fixed_keyframes, 0);
  for (size_t k = 0; k < 7; ++k) {
    const bool moved = !w.map.keyframes()[k].T_w_c.isApprox(before[k]);
    EXPECT_EQ(moved, shared[k] >= config.min_shared) << "key frame " << k;
  }
  // With the threshold above every edge, the best covisible key frame alone.
  World v = make_world(8, 300, 6);
  config.min_shared = 100000;
  EXPECT_EQ(adjust_local_map(v.map, v.camera, config).keyframes, 2);
}

TEST(LocalBundleAdjuster, ObservationsThatDoNotFitAreDropped) {
  World w = make_world(6, 200, 5);
  KeyFrame& last = w.map.keyframes().back();
  const size_t before = last.observations.size();
  const std::vector<int> all_views = views(w.map);
  // Points seen three times or more: with two views either could be the
  // wrong one (the robust solve may drop both).
  for (size_t j = 0, moved = 0; moved < 5; ++j)
    if (all_views[last.observations.at(j).point_id] >= 3) {
      last.observations[j].uv += Eigen::Vector2d(40, -30);
      ++moved;
    }
  const LocalBundleStats stats = adjust_local_map(w.map, w.camera, LocalBundleConfig{});
  EXPECT_EQ(stats.outliers, 5);
  EXPECT_EQ(last.observations.size(), before - 5);
  for (size_t k = 0; k < w.T_w_c.size(); ++k)
    EXPECT_LT(position_error(w.map.keyframes()[k].T_w_c, w.T_w_c[k]), 1e-4) << k;
}

// The largest change of a key frame's position between two maps.
double largest_move(const Map& a, const Map& b) {
  double out = 0;
  for (size_t k = 0; k < a.keyframes().size(); ++k)
    out = std::max(out, position_error(a.keyframes()[k].T_w_c, b.keyframes()[k].T_w_c));
  return out;
}

// `m` after one more solve without the loss (a round of plain least squares).
Map after_plain_solve(const Map& m, const Camera& camera) {
  LocalBundleConfig plain;
  plain.robust_rounds = 0;
  plain.rounds = 1;
  Map again = m;
  adjust_local_map(again, camera, plain);
  return again;
}

TEST(LocalBundleAdjuster, TheLastRoundIsPlainLeastSquares) {
  // Pixel noise of 1 sigma: after the first round's outliers leave, some
  // inliers still lie where the Huber loss is not quadratic (a reprojection
  // error above sqrt(5.991) sigma with a small depth error passes the 3-dof
  // test), so the Huber optimum and the least-squares one differ. The result
  // must be the least-squares optimum of its inliers: one more solve without
  // the loss leaves it where it is.
  World w = make_world(6, 300, 7);
  std::mt19937 rng(8);
  std::normal_distribution<double> noise(0, 1.0);
  for (KeyFrame& kf : w.map.keyframes())
    for (Observation& o : kf.observations) o.uv += Eigen::Vector2d(noise(rng), noise(rng));
  Map huber_map = w.map;
  LocalBundleConfig config;
  ASSERT_EQ(config.robust_rounds, 1);
  adjust_local_map(w.map, w.camera, config);
  EXPECT_LT(largest_move(w.map, after_plain_solve(w.map, w.camera)), 1e-8);
  // The contrast: with the loss in both rounds the result is another one, and
  // a plain solve moves it.
  LocalBundleConfig huber = config;
  huber.robust_rounds = huber.rounds;
  adjust_local_map(huber_map, w.camera, huber);
  EXPECT_GT(largest_move(huber_map, after_plain_solve(huber_map, w.camera)), 1e-6);
  EXPECT_GT(largest_move(huber_map, w.map), 1e-6);
}

TEST(LocalBundleAdjuster, TheLossLeavesEvenWhenTheFirstRoundFindsNoOutlier) {
  // An exact scene, and 6 observations of key frame 3 moved by 3.2 sigma:
  // at either optimum they keep an error of about 2.7 sigma, above the Huber
  // loss's sqrt(5.991) but within the 3-dof test with depth (sqrt(7.815)), so
  // the first round finds no outlier; the plain round must still be solved.
  World w = make_world(6, 300, 9);
  const std::vector<int> all_views = views(w.map);
  KeyFrame& kf = w.map.keyframes()[3];
  for (size_t j = 0, moved = 0; moved < 6; ++j)
    if (all_views[kf.observations.at(j).point_id] == 6) {
      kf.observations[j].uv.x() += 3.2;
      ++moved;
    }
  const LocalBundleStats stats = adjust_local_map(w.map, w.camera, LocalBundleConfig{});
  EXPECT_EQ(stats.outliers, 0);
  const Map again = after_plain_solve(w.map, w.camera);
  EXPECT_LT(largest_move(w.map, again), 1e-8);
  double point_move = 0;
  for (size_t i = 0; i < again.points().size(); ++i)
    point_move = std::max(point_move, (again.points()[i].p_w - w.map.points()[i].p_w).norm());
  EXPECT_LT(point_move, 1e-8);
}

// Above dense_max_keyframes moving key frames the Schur complement is sparse;
// it finds what the dense one finds: the scene, up to the held first key frame.
TEST(LocalBundleAdjuster, ALargeWindowIsSolvedSparseToTheSameResult) {
  const int keyframes = 12;
  World w = make_world(keyframes, 300, 9);
  std::mt19937 rng(10);
  std::normal_distribution<double> noise(0, 0.005);
  for (size_t k = 1; k < w.map.keyframes().size(); ++k)
    w.map.keyframes()[k].T_w_c =
        test::make_pose(0.005, {1, 0, 1}, {noise(rng), noise(rng), noise(rng)}) *
        w.map.keyframes()[k].T_w_c;
  for (MapPoint& p : w.map.points()) p.p_w += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  Map dense_map = w.map, sparse_map = w.map;
  LocalBundleConfig dense;
  dense.window = keyframes;
  LocalBundleConfig sparse = dense;
  sparse.dense_max_keyframes = 4;
  const LocalBundleStats a = adjust_local_map(dense_map, w.camera, dense);
  const LocalBundleStats b = adjust_local_map(sparse_map, w.camera, sparse);
  EXPECT_FALSE(a.sparse);
  EXPECT_TRUE(b.sparse);
  EXPECT_EQ(b.keyframes, keyframes - 1);
  EXPECT_EQ(b.fixed_keyframes, 1);
  EXPECT_EQ(b.points, a.points);
  EXPECT_EQ(b.outliers, 0);
  for (size_t k = 0; k < w.T_w_c.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_LT(position_error(sparse_map.keyframes()[k].T_w_c, w.T_w_c[k]), 1e-6);
    EXPECT_LT(
        position_error(sparse_map.keyframes()[k].T_w_c, dense_map.keyframes()[k].T_w_c), 1e-7);
  }
}

TEST(LocalBundleAdjuster, CulledPointsAndWindowZeroAreHarmless) {
  World w = make_world(4, 100, 6);
  w.map.remove_points_if([](const MapPoint& p) { return p.id % 2 == 0; });
  LocalBundleConfig off;
  off.window = 0;
  EXPECT_EQ(adjust_local_map(w.map, w.camera, off).points, 0);
  const std::vector<int> all_views = views(w.map);
  int expected = 0;
  for (const MapPoint& p : w.map.points()) expected += all_views[p.id] >= 2;
  const LocalBundleStats stats = adjust_local_map(w.map, w.camera, LocalBundleConfig{});
  EXPECT_EQ(stats.points, expected);
  EXPECT_GT(expected, 30);
  Map one;
  one.add_keyframe(KeyFrame{});
  EXPECT_EQ(adjust_local_map(one, w.camera, LocalBundleConfig{}).keyframes, 0);
}

}  // namespace
}  // namespace eslam::slam
