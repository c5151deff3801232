// MU: new points from depth at key frames, culling of points not matched for
// a long time or rarely matched when visible.
#include <gtest/gtest.h>

#include "slam/map_updater.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

Frame frame_with(int index, const std::vector<Eigen::Vector2d>& uv, const std::vector<double>& z) {
  Frame f;
  f.index = index;
  f.width = 640;
  f.height = 480;
  for (size_t i = 0; i < uv.size(); ++i) {
    Feature feat;
    feat.descriptor[0] = static_cast<uint8_t>(i);
    f.features.push_back(feat);
    f.uv.push_back(uv[i]);
    f.depth_m.push_back(z[i]);
    f.sigma_px.push_back(1.0);
  }
  return f;
}

TEST(MapUpdater, CullingRules) {
  MapUpdateConfig config;
  config.cull_after_frames = 60;
  MapPoint p;
  p.last_matched_frame = 100;
  EXPECT_FALSE(should_cull(p, 100 + config.cull_after_frames, config));
  EXPECT_TRUE(should_cull(p, 101 + config.cull_after_frames, config));

  p.visible_count = config.min_visible;
  p.matched_count = static_cast<int>(config.min_match_ratio * config.min_visible) + 1;
  EXPECT_FALSE(should_cull(p, 100, config));
  p.matched_count = 0;
  EXPECT_TRUE(should_cull(p, 100, config));
  p.visible_count = config.min_visible - 1;  // too early to judge
  EXPECT_FALSE(should_cull(p, 100, config));
  // 0: no culling by age (the default: points stay while they are found).
  p.visible_count = 0;
  EXPECT_FALSE(should_cull(p, 100000, MapUpdateConfig{}));
}

TEST(MapUpdater, RecentPointsAreCulledWhenRarelyFoundOrObservedOnce) {
  const MapUpdateConfig config;  // found ratio 0.25, 2 observers after 2 key frames, 3 recent
  MapPoint p;
  p.created_keyframe = 10;
  p.visible_count = 7;
  p.matched_count = 1;  // (1 + 1) / (7 + 1) = 0.25: kept
  EXPECT_FALSE(should_cull_recent(p, 2, 11, config));
  p.visible_count = 8;  // 2 / 9 < 0.25
  EXPECT_TRUE(should_cull_recent(p, 2, 11, config));
  p.visible_count = 0;
  EXPECT_FALSE(should_cull_recent(p, 1, 11, config));  // one observer, too early to judge
  EXPECT_TRUE(should_cull_recent(p, 1, 12, config));
  EXPECT_FALSE(should_cull_recent(p, 2, 12, config));
  // No longer recent: neither rule applies.
  p.visible_count = 100;
  EXPECT_FALSE(should_cull_recent(p, 1, 13, config));
}

TEST(MapUpdater, KeyFrameCullingCountsObservers) {
  const Camera cam = test::pinhole_camera();
  MapUpdateConfig config;
  config.fuse_observations = false;
  Map map;
  // Key frame 0 creates two points; key frame 1 observes the first.
  update_map(map, frame_with(0, {{100, 100}, {200, 200}}, {1.0, 1.5}), Pose::Identity(), {-1, -1},
             cam, config);
  update_map(map, frame_with(1, {{100, 100}}, {1.0}), Pose::Identity(), {0}, cam, config);
  ASSERT_EQ(map.points().size(), 2u);
  // Key frame 2: the second point, observed by one key frame, goes.
  const MapUpdateStats stats =
      update_map(map, frame_with(2, {}, {}), Pose::Identity(), {}, cam, config);
  EXPECT_EQ(stats.culled, 1);
  ASSERT_EQ(map.points().size(), 1u);
  EXPECT_EQ(map.points()[0].id, 0u);
  // Observed by the new key frame: two observers, kept.
  Map seen;
  update_map(seen, frame_with(0, {{100, 100}, {200, 200}}, {1.0, 1.5}), Pose::Identity(), {-1, -1},
             cam, config);
  update_map(seen, frame_with(1, {{100, 100}}, {1.0}), Pose::Identity(), {0}, cam, config);
  EXPECT_EQ(update_map(seen, frame_with(2, {{200, 200}}, {1.5}), Pose::Identity(), {1}, cam, config)
                .culled,
            0);
  config.keyframe_culling = false;
  Map kept;
  update_map(kept, frame_with(0, {{100, 100}}, {1.0}), Pose::Identity(), {-1}, cam, config);
  update_map(kept, frame_with(1, {}, {}), Pose::Identity(), {}, cam, config);
  update_map(kept, frame_with(2, {}, {}), Pose::Identity(), {}, cam, config);
  EXPECT_EQ(kept.points().size(), 1u);
}

TEST(MapUpdater, NewPointsFromDepthOnlyForUnmatchedFeatures) {
  const Camera cam = test::pinhole_camera();
  Map map;
  MapPoint old;
  old.p_w = {0, 0, 5};
  map.add_point(old);
  // Feature 0: on the axis at 2 m; 1: matched to the old point; 2: no depth.
  const Frame f =
      frame_with(5, {{cam.cx, cam.cy}, {cam.cx + cam.fx, cam.cy}, {10, 10}}, {2.0, 1.0, 0.0});
  const Pose T_w_c = test::make_pose(M_PI / 2, {0, 1, 0}, {1, 0, 0});
  MapUpdateConfig config;
  config.fuse_observations = false;
  const MapUpdateStats stats = update_map(map, f, T_w_c, {-1, 0, -1}, cam, config);
  EXPECT_EQ(stats.added, 1);
  EXPECT_EQ(stats.culled, 0);
  ASSERT_EQ(map.points().size(), 2u);
  EXPECT_TRUE(map.points()[0].p_w.isApprox(Eigen::Vector3d(0, 0, 5)));
  const MapPoint& p = map.points()[1];
  EXPECT_TRUE(p.p_w.isApprox(T_w_c * Eigen::Vector3d(0, 0, 2), 1e-12));
  EXPECT_TRUE(p.p_w.isApprox(Eigen::Vector3d(3, 0, 0), 1e-12));
  EXPECT_EQ(p.descriptor[0], 0);
  EXPECT_EQ(p.created_frame, 5);
  EXPECT_EQ(p.last_matched_frame, 5);
  EXPECT_EQ(p.created_keyframe, 0);
  EXPECT_NEAR(p.max_distance_m, 2.0, 1e-12);  // level 0: its distance
  ASSERT_EQ(map.keyframes().size(), 1u);
  EXPECT_EQ(map.keyframes()[0].frame_index, 5);
  // The key frame observes the matched point and the new one, not feature 2.
  const std::vector<Observation>& obs = map.keyframes()[0].observations;
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_EQ(obs[0].point_id, map.points()[0].id);
  EXPECT_EQ(obs[0].uv, f.uv[1]);
  EXPECT_EQ(obs[0].depth_m, 1.0);
  EXPECT_EQ(obs[1].point_id, map.points()[1].id);
  EXPECT_EQ(obs[1].uv, f.uv[0]);
  EXPECT_EQ(obs[1].depth_m, 2.0);
  EXPECT_EQ(obs[1].descriptor, f.features[0].descriptor);  // the look, for relocalisation
  EXPECT_EQ(obs[0].descriptor, f.features[1].descriptor);
}

TEST(MapUpdater, MatchedPointsMoveToTheMeanOfTheirDepthObservations) {
  const Camera cam = test::pinhole_camera();
  Map map;
  MapPoint old;
  old.p_w = {0, 0, 2.1};  // one earlier observation
  map.add_point(old);
  const Frame f = frame_with(3, {{cam.cx, cam.cy}}, {1.9});
  const MapUpdateStats stats = update_map(map, f, Pose::Identity(), {0}, cam, {});
  EXPECT_EQ(stats.fused, 1);
  EXPECT_EQ(stats.added, 0);
  ASSERT_EQ(map.points().size(), 1u);
  EXPECT_TRUE(map.points()[0].p_w.isApprox(Eigen::Vector3d(0, 0, 2.0), 1e-12));
  EXPECT_EQ(map.points()[0].depth_observations, 2);
}

TEST(MapUpdater, StalePointsAreCulledAtTheNextKeyFrame) {
  const Camera cam = test::pinhole_camera();
  MapUpdateConfig config;
  config.cull_after_frames = 60;
  config.keyframe_culling = false;
  Map map;
  update_map(map, frame_with(0, {{100, 100}, {200, 200}}, {1.0, 1.5}), Pose::Identity(), {-1, -1},
             cam, config);
  ASSERT_EQ(map.points().size(), 2u);
  map.points()[1].last_matched_frame = 30;  // seen again later
  const uint64_t version = map.version();
  const int late = config.cull_after_frames + 1;
  const MapUpdateStats stats =
      update_map(map, frame_with(late, {}, {}), Pose::Identity(), {}, cam, config);
  EXPECT_EQ(stats.culled, 1);
  ASSERT_EQ(map.points().size(), 1u);
  EXPECT_EQ(map.points()[0].id, 1u);
  EXPECT_NE(map.version(), version);
}

TEST(MapUpdater, WrongIndexCountThrows) {
  Map map;
  EXPECT_THROW(update_map(map, frame_with(0, {{1, 1}}, {1.0}), Pose::Identity(), {},
                          test::pinhole_camera(), {}),
               std::runtime_error);
}

}  // namespace
}  // namespace eslam::slam
