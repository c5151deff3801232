// Covisibility and the local map: edge weights from shared observations, the
// order of neighbours, the local key frames (K1 then K2) and their points,
// and the order relocalisation tries key frames in.
#include <gtest/gtest.h>

#include "slam/covisibility.h"
#include "slam/local_map.h"

namespace eslam::slam {
namespace {

// A map of `points` points and one key frame per list in `seen` (point
// indices it observes).
Map map_with(int points, const std::vector<std::vector<int>>& seen) {
  Map map;
  for (int i = 0; i < points; ++i) map.add_point(MapPoint{});
  for (size_t k = 0; k < seen.size(); ++k) {
    KeyFrame kf;
    kf.frame_index = static_cast<int>(k);
    for (int p : seen[k]) {
      Observation o;
      o.point_id = map.points()[static_cast<size_t>(p)].id;
      kf.observations.push_back(o);
    }
    map.add_keyframe(kf);
  }
  return map;
}

TEST(Covisibility, WeightsAreSharedPointsMostFirst) {
  // kf0 sees 0..5, kf1 sees 0..1, kf2 sees 2..5, kf3 sees 9 only.
  const Map map = map_with(10, {{0, 1, 2, 3, 4, 5}, {0, 1}, {2, 3, 4, 5}, {9}});
  const Covisibility g = build_covisibility(map);
  ASSERT_EQ(g.neighbours.size(), 4u);
  ASSERT_EQ(g.neighbours[0].size(), 2u);
  EXPECT_EQ(g.neighbours[0][0], std::make_pair(2, 4));
  EXPECT_EQ(g.neighbours[0][1], std::make_pair(1, 2));
  EXPECT_TRUE(g.neighbours[3].empty());
  EXPECT_EQ(g.observers[2], (std::vector<int>{0, 2}));
  EXPECT_EQ(g.points[1], (std::vector<int>{0, 1}));
  EXPECT_TRUE(g.observers[6].empty());
}

TEST(Covisibility, ObservationsOfRemovedPointsDoNotCount) {
  Map map = map_with(4, {{0, 1, 2}, {0, 1, 2}});
  const uint64_t gone = map.points()[1].id;
  map.remove_points_if([&](const MapPoint& p) { return p.id == gone; });
  const Covisibility g = build_covisibility(map);
  EXPECT_EQ(g.neighbours[0], (std::vector<std::pair<int, int>>{{1, 2}}));
  EXPECT_EQ(g.points[0], (std::vector<int>{0, 1}));  // the old points 0 and 2
}

TEST(Covisibility, CovisibleKeyFramesAboveTheThresholdOrTheBestOne) {
  const Map map = map_with(10, {{0, 1, 2, 3, 4, 5}, {0, 1}, {2, 3, 4, 5}, {0}});
  const Covisibility g = build_covisibility(map);
  EXPECT_EQ(covisible_keyframes(g, 0, 2, 0), (std::vector<int>{2, 1}));
  EXPECT_EQ(covisible_keyframes(g, 0, 3, 0), (std::vector<int>{2}));
  EXPECT_EQ(covisible_keyframes(g, 0, 1, 1), (std::vector<int>{2}));
  // None reaches 5: the best one.
  EXPECT_EQ(covisible_keyframes(g, 0, 5, 0), (std::vector<int>{2}));
  EXPECT_THROW(covisible_keyframes(g, 4, 1, 0), std::runtime_error);
}

TEST(LocalMap, KeyFramesSeeingTheSeedsThenTheirBestNeighbours) {
  // Seeds 0, 1 seen by kf0 (both) and kf1 (one); kf1's best neighbour
  // outside is kf2, kf0's is kf3 (shares 3 points with it).
  const Map map = map_with(12, {{0, 1, 5, 6, 7}, {1, 8, 9}, {8, 9, 10}, {5, 6, 7}, {11}});
  const Covisibility g = build_covisibility(map);
  LocalMapConfig config;
  EXPECT_EQ(local_keyframes(g, {0, 1}, config), (std::vector<int>{0, 1, 3, 2}));
  config.neighbours_per_keyframe = 0;
  EXPECT_EQ(local_keyframes(g, {0, 1}, config), (std::vector<int>{0, 1}));
  config.max_keyframes = 1;
  EXPECT_EQ(local_keyframes(g, {0, 1}, config), (std::vector<int>{0}));
  EXPECT_EQ(points_of(g, {1, 2}), (std::vector<int>{1, 8, 9, 10}));
  EXPECT_THROW(local_keyframes(g, {12}, config), std::runtime_error);
}

TEST(LocalMap, RelocalisationTriesTheNewestItsCovisibleThenTheRestNewestFirst) {
  const Map map = map_with(10, {{0, 1}, {5}, {0, 1, 2}, {6}, {2, 0}, {1}});
  const Covisibility g = build_covisibility(map);
  // Newest 5 shares point 1 with kf0 and kf2.
  EXPECT_EQ(relocalisation_order(g, 5, 3, 10), (std::vector<int>{5, 0, 2, 4, 3, 1}));
  EXPECT_EQ(relocalisation_order(g, 5, 1, 3), (std::vector<int>{5, 4, 3}));
  EXPECT_TRUE(relocalisation_order(g, 5, 3, 0).empty());
}

}  // namespace
}  // namespace eslam::slam
