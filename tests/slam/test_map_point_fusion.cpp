// Map point fusion: an unmatched feature takes the point that projects onto it
// (an observation, not a new point); two points on one feature become one, the
// better observed kept; points that do not fit (position, depth, level,
// descriptor) are left alone.
#include <gtest/gtest.h>

#include <cmath>

#include "slam/map_point_fusion.h"
#include "support/matching.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

using eslam::test::bits;

struct Scene {
  Camera cam = test::pinhole_camera();
  Map map;
  Frame frame;
};

using test::point_at;

void add_feature(Frame& f, double u, double v, double z, const Descriptor& d, int level = 0) {
  Feature feat;
  feat.descriptor = d;
  feat.level = level;
  f.features.push_back(feat);
  f.uv.emplace_back(u, v);
  f.depth_m.push_back(z);
  f.sigma_px.push_back(std::pow(1.2, level));
}

// A key frame observing each of `ids`, observation n at pixel (n, 0).
void add_keyframe(Map& map, const std::vector<uint64_t>& ids) {
  KeyFrame kf;
  for (uint64_t id : ids) {
    Observation o;
    o.point_id = id;
    o.uv = {static_cast<double>(kf.observations.size()), 0};
    kf.observations.push_back(o);
  }
  map.add_keyframe(kf);
}

Scene scene() {
  Scene s;
  s.frame.width = 640;
  s.frame.height = 480;
  return s;
}

TEST(MapPointFusion, AnUnmatchedFeatureTakesTheProjectingPoint) {
  Scene s = scene();
  const Descriptor a = bits(0, 100);
  s.map.add_point(point_at(s.cam, 200, 150, 2.0, a));
  add_feature(s.frame, 201, 150.5, 2.01, bits(0, 90));  // 10 bits off, 1.1 px
  std::vector<int> point_of = {-1};
  const FusionStats st =
      fuse_map_points(s.map, s.frame, Pose::Identity(), point_of, {0}, s.cam, FusionConfig{});
  EXPECT_EQ(st.joined, 1);
  EXPECT_EQ(st.merged, 0);
  EXPECT_EQ(point_of[0], 0);
  EXPECT_EQ(s.map.points().size(), 1u);
}

TEST(MapPointFusion, PointsThatDoNotFitAreLeftAlone) {
  const Descriptor a = bits(0, 100);
  const auto joined = [&](double du, double z, int level, const Descriptor& d) {
    Scene s = scene();
    s.map.add_point(point_at(s.cam, 200, 150, 2.0, a));
    add_feature(s.frame, 200 + du, 150, z, d, level);
    std::vector<int> point_of = {-1};
    fuse_map_points(s.map, s.frame, Pose::Identity(), point_of, {0}, s.cam, FusionConfig{});
    return point_of[0] == 0;
  };
  EXPECT_TRUE(joined(1, 2.0, 0, a));
  EXPECT_FALSE(joined(4, 2.0, 0, a));            // beyond chi2 at sigma 1
  EXPECT_FALSE(joined(1, 2.3, 0, a));            // depth disagrees
  EXPECT_FALSE(joined(1, 2.0, 2, a));            // level 2, the point predicts 0
  EXPECT_FALSE(joined(1, 2.0, 0, bits(0, 40)));  // 60 bits off
  EXPECT_TRUE(joined(1, 0.0, 0, a));             // no depth reading: pixels only
}

TEST(MapPointFusion, TwoPointsOnOneFeatureBecomeTheBetterObservedOne) {
  Scene s = scene();
  const Descriptor a = bits(0, 100);
  s.map.add_point(point_at(s.cam, 300, 200, 1.5, a));                 // 0: tracked by feature 0
  s.map.add_point(point_at(s.cam, 300.8, 200.4, 1.5, bits(2, 100)));  // 1: its duplicate
  s.map.add_point(point_at(s.cam, 100, 100, 1.5, bits(150, 100)));    // 2: elsewhere
  const uint64_t id0 = s.map.points()[0].id, id1 = s.map.points()[1].id, id2 = s.map.points()[2].id;
  s.map.points()[0].matched_count = 3;
  s.map.points()[1].matched_count = 4;
  s.map.points()[1].visible_count = 5;
  // Point 1 is observed by two key frames, point 0 by one: 1 stays. The
  // second key frame observes both: it keeps one observation.
  add_keyframe(s.map, {id1});
  add_keyframe(s.map, {id0, id1, id2});
  add_feature(s.frame, 300, 200, 1.5, a);
  add_feature(s.frame, 100, 100, 1.5, bits(150, 100));
  std::vector<int> point_of = {0, 2};
  const uint64_t version = s.map.version();
  const FusionStats st =
      fuse_map_points(s.map, s.frame, Pose::Identity(), point_of, {0, 1, 2}, s.cam, FusionConfig{});
  EXPECT_EQ(st.merged, 1);
  EXPECT_EQ(st.joined, 0);
  ASSERT_EQ(s.map.points().size(), 2u);
  EXPECT_EQ(s.map.points()[0].id, id1);
  EXPECT_EQ(s.map.points()[0].matched_count, 7);
  EXPECT_EQ(s.map.points()[1].id, id2);
  EXPECT_EQ(point_of, (std::vector<int>{0, 1}));  // indices after the merge
  EXPECT_NE(s.map.version(), version);
  ASSERT_EQ(s.map.keyframes()[1].observations.size(), 2u);
  EXPECT_EQ(s.map.keyframes()[1].observations[0].point_id, id1);
  EXPECT_EQ(s.map.keyframes()[1].observations[0].uv.x(), 1);  // its own, not the moved one
  EXPECT_EQ(s.map.keyframes()[1].observations[1].point_id, id2);
  ASSERT_EQ(s.map.keyframes()[0].observations.size(), 1u);
  EXPECT_EQ(s.map.keyframes()[0].observations[0].point_id, id1);

  // With merging off the duplicate stays.
  Scene t = scene();
  t.map.add_point(point_at(t.cam, 300, 200, 1.5, a));
  t.map.add_point(point_at(t.cam, 300.8, 200.4, 1.5, bits(2, 100)));
  add_feature(t.frame, 300, 200, 1.5, a);
  std::vector<int> tracked = {0};
  FusionConfig no_merge;
  no_merge.merge = false;
  EXPECT_EQ(
      fuse_map_points(t.map, t.frame, Pose::Identity(), tracked, {0, 1}, t.cam, no_merge).merged,
      0);
  EXPECT_EQ(t.map.points().size(), 2u);
}

TEST(MapPointFusion, PredictedLevelFollowsTheDistance) {
  // Created at 2 m on level 1: max distance 2.4 m.
  EXPECT_EQ(predicted_level(2.4, 2.1, 4, 0), 1);
  EXPECT_EQ(predicted_level(2.4, 2.4, 4, 0), 0);
  EXPECT_EQ(predicted_level(2.4, 1.0, 4, 0), 3);  // ceil(4.8) clamped
  EXPECT_EQ(predicted_level(2.4, 9.0, 4, 0), 0);
  EXPECT_EQ(predicted_level(0, 1.0, 4, 2), 2);  // unknown: the fallback
}

TEST(MapPointFusion, WrongSizesThrow) {
  Scene s = scene();
  add_feature(s.frame, 1, 1, 1, bits(0, 1));
  std::vector<int> none;
  EXPECT_THROW(fuse_map_points(s.map, s.frame, Pose::Identity(), none, {}, s.cam, {}),
               std::runtime_error);
  std::vector<int> one = {-1};
  EXPECT_THROW(fuse_map_points(s.map, s.frame, Pose::Identity(), one, {3}, s.cam, {}),
               std::runtime_error);
}

}  // namespace
}  // namespace eslam::slam
