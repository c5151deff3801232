// FM: acceptance rules (distance, ratio, search window, one-to-one), each
// with the guided run and with the tiles; which points a guided run searches
// when more are visible than the matcher holds.
#include <gtest/gtest.h>

#include <cmath>

#include "common/tables.h"

#include "slam/golden_front_end.h"
#include "slam/local_map_matcher.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

Descriptor descriptor_with_bits(int first, int count) {
  Descriptor d{};
  for (int b = first; b < first + count; ++b) d[b / 8] |= static_cast<uint8_t>(1u << (b % 8));
  return d;
}

// A frame with one level-0 feature per pixel in `uv`, descriptors given (the
// camera has no distortion: the record's position is the pixel).
Frame frame_at(const std::vector<Eigen::Vector2d>& uv, const std::vector<Descriptor>& d) {
  Frame f;
  f.width = 640;
  f.height = 480;
  for (size_t i = 0; i < uv.size(); ++i) {
    Feature feat;
    feat.x = static_cast<int>(std::lround(uv[i].x()));
    feat.y = static_cast<int>(std::lround(uv[i].y()));
    feat.descriptor = d[i];
    f.features.push_back(feat);
    f.uv.push_back(uv[i]);
    f.depth_m.push_back(0);
    f.sigma_px.push_back(1.0);
  }
  return f;
}

using test::point_at;

// The parameter: MatcherConfig::guided.
class LocalMapMatcher : public ::testing::TestWithParam<bool> {
 protected:
  LocalMapMatcher() { config_.guided = GetParam(); }
  Camera cam_ = test::pinhole_camera();
  GoldenFrontEnd fe_{ExtractorConfig{}};
  MatcherConfig config_;
};

TEST_P(LocalMapMatcher, MatchesInsideTheWindowOnly) {
  const Descriptor a = descriptor_with_bits(0, 100), b = descriptor_with_bits(100, 100);
  Map map;
  map.add_point(point_at(cam_, 100, 100, 2, a));                          // near feature 0
  map.add_point(point_at(cam_, 400 + config_.window_px + 5, 300, 2, b));  // too far from 1
  const Frame f = frame_at({{103, 98}, {400, 300}}, {a, b});
  const MatchSet m = match_local_map(f, map, Pose::Identity(), cam_, config_, fe_);
  ASSERT_EQ(m.matches.size(), 1u);
  EXPECT_EQ(m.matches[0].feature, 0);
  EXPECT_EQ(m.matches[0].point, 0);
  EXPECT_EQ(m.matches[0].distance, 0);
  EXPECT_EQ(m.visible_points.size(), 2u);
  EXPECT_EQ(m.map_version, map.version());
}

TEST_P(LocalMapMatcher, RejectsFarDescriptorsAndAmbiguousOnes) {
  const Descriptor a = descriptor_with_bits(0, 100);
  Map map;
  // A candidate at distance max_distance + 1: rejected.
  map.add_point(
      point_at(cam_, 100, 100, 2, descriptor_with_bits(0, 100 - config_.max_distance - 1)));
  // Two candidates at distances 10 and 11: the ratio test rejects.
  map.add_point(point_at(cam_, 500, 300, 2, descriptor_with_bits(0, 90)));
  map.add_point(point_at(cam_, 505, 300, 3, descriptor_with_bits(0, 89)));
  const Frame f = frame_at({{100, 100}, {502, 300}}, {a, a});
  const MatchSet m = match_local_map(f, map, Pose::Identity(), cam_, config_, fe_);
  EXPECT_TRUE(m.matches.empty());
}

TEST_P(LocalMapMatcher, OnePointKeepsItsClosestFeature) {
  const Descriptor a = descriptor_with_bits(0, 100);
  Map map;
  map.add_point(point_at(cam_, 300, 200, 2, a));
  const Frame f = frame_at({{300, 205}, {302, 200}}, {descriptor_with_bits(0, 98), a});
  const MatchSet m = match_local_map(f, map, Pose::Identity(), cam_, config_, fe_);
  ASSERT_EQ(m.matches.size(), 1u);
  EXPECT_EQ(m.matches[0].feature, 1);
}

TEST_P(LocalMapMatcher, WithoutPredictionTheWholeMapIsSearched) {
  const Descriptor a = descriptor_with_bits(0, 100);
  Map map;
  map.add_point(point_at(cam_, 600, 400, 2, a));
  const Frame f = frame_at({{10, 10}}, {a});
  EXPECT_EQ(match_local_map(f, map, std::nullopt, cam_, config_, fe_).matches.size(), 1u);
  EXPECT_EQ(match_whole_map(f, map, config_).matches.size(), 1u);
  EXPECT_TRUE(match_local_map(f, map, Pose::Identity(), cam_, config_, fe_).matches.empty());
}

TEST_P(LocalMapMatcher, FmSearchesTheLocalPointsWhileTheyAreCurrent) {
  const Descriptor a = descriptor_with_bits(0, 100), b = descriptor_with_bits(100, 100);
  Map map;
  map.add_point(point_at(cam_, 100, 100, 2, a));
  map.add_point(point_at(cam_, 400, 300, 2, b));
  const Frame f = frame_at({{100, 100}, {400, 300}}, {a, b});
  map.set_local_points({1});
  MatchSet m = match_local_map(f, map, Pose::Identity(), cam_, config_, fe_);
  ASSERT_EQ(m.matches.size(), 1u);
  EXPECT_EQ(m.matches[0].point, 1);
  EXPECT_EQ(m.visible_points, (std::vector<int>{1}));
  // A change of the point list makes the local set stale: every point again.
  map.add_point(point_at(cam_, 300, 300, 2, descriptor_with_bits(50, 100)));
  EXPECT_EQ(map.local_points(), nullptr);
  EXPECT_EQ(match_local_map(f, map, Pose::Identity(), cam_, config_, fe_).matches.size(), 2u);
  EXPECT_THROW(map.set_local_points({2, 1}), std::runtime_error);
  EXPECT_THROW(map.set_local_points({3}), std::runtime_error);
}

TEST_P(LocalMapMatcher, RelocalisationKeepsMutualNearestNeighboursOnly) {
  Map map;
  map.add_point(point_at(cam_, 100, 100, 2, descriptor_with_bits(0, 100)));  // P0
  map.add_point(point_at(cam_, 200, 100, 2, descriptor_with_bits(0, 109)));  // P1, 9 from P0
  // F0: 4 from P0, 5 from P1 (the ratio test rejects it); F1: 20 from P0,
  // 29 from P1 (accepted). P0's nearest feature is F0, not F1.
  const Frame f =
      frame_at({{10, 10}, {20, 20}}, {descriptor_with_bits(0, 104), descriptor_with_bits(0, 80)});
  const MatchSet one_way = match_points(f, map, {0, 1}, config_);
  ASSERT_EQ(one_way.matches.size(), 1u);
  EXPECT_EQ(one_way.matches[0].feature, 1);
  EXPECT_EQ(one_way.matches[0].point, 0);
  EXPECT_TRUE(match_points(f, map, {0, 1}, config_, true).matches.empty());
  // Indices are the map's, not the candidates' positions.
  const MatchSet second = match_points(frame_at({{5, 5}}, {descriptor_with_bits(0, 109)}), map,
                                       {1}, config_, true);
  ASSERT_EQ(second.matches.size(), 1u);
  EXPECT_EQ(second.matches[0].point, 1);
  EXPECT_THROW(match_points(f, map, {5}, config_), std::runtime_error);
}

TEST_P(LocalMapMatcher, KeyFrameMatchingUsesTheKeyFramesLooks) {
  const Descriptor look = descriptor_with_bits(0, 100);
  Map map;
  // The point's own descriptor is far from the feature; the key frame's look
  // of it is exact.
  map.add_point(point_at(cam_, 100, 100, 2, descriptor_with_bits(150, 100)));
  map.add_point(point_at(cam_, 200, 100, 2, descriptor_with_bits(40, 100)));
  KeyFrame kf;
  Observation o;
  o.point_id = map.points()[0].id;
  o.descriptor = look;
  kf.observations.push_back(o);
  o.point_id = 99;  // a point no longer in the map
  kf.observations.push_back(o);
  map.add_keyframe(kf);
  const Frame f = frame_at({{10, 10}}, {look});
  const MatchSet m = match_keyframe(f, map, 0, config_);
  ASSERT_EQ(m.matches.size(), 1u);
  EXPECT_EQ(m.matches[0].point, 0);
  EXPECT_EQ(m.map_version, map.version());
  EXPECT_TRUE(match_points(f, map, {0}, config_).matches.empty());
  EXPECT_THROW(match_keyframe(f, map, 1, config_), std::runtime_error);
}

// More points visible than the matcher holds: a guided run searches the
// higher found ratio (matched + 2) / (visible + 4) first, then the nearer.
TEST(GuidedFm, SearchesTheMostOftenFoundPointsFirst) {
  const Camera cam = test::pinhole_camera();
  GoldenFrontEnd fe{ExtractorConfig{}};
  MatcherConfig config;
  config.guided = true;
  const Descriptor a = descriptor_with_bits(0, 100);
  const int cap = tables::kMatchCacheSize;
  // `cap` points far from the feature, each found 1 time in 2, and the one
  // the feature matches, with the counters and depth given.
  const auto match_with = [&](int matched, int visible, double z) {
    Map map;
    for (int k = 0; k < cap; ++k) {
      MapPoint p = point_at(cam, 300 + 10 * (k % 32), 150 + 10 * (k / 32), 2,
                            descriptor_with_bits(100 + k % 50, 100));
      p.matched_count = 4;
      p.visible_count = 8;
      map.add_point(p);
    }
    MapPoint p = point_at(cam, 100, 100, z, a);
    p.matched_count = matched;
    p.visible_count = visible;
    map.add_point(p);
    const Frame f = frame_at({{100, 100}}, {a});
    const MatchSet m = match_local_map(f, map, Pose::Identity(), cam, config, fe);
    EXPECT_EQ(m.visible_points.size(), static_cast<size_t>(cap + 1));
    return m.matches.size() == 1 && m.matches[0].point == cap;
  };
  EXPECT_TRUE(match_with(5, 8, 3)) << "7/12 > 6/12";
  EXPECT_FALSE(match_with(3, 8, 1)) << "5/12 < 6/12, though nearer";
  EXPECT_TRUE(match_with(4, 8, 1)) << "the same ratio, nearer than the others";
  EXPECT_FALSE(match_with(4, 8, 3)) << "the same ratio, farther";
}

INSTANTIATE_TEST_SUITE_P(FmModes, LocalMapMatcher, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "Guided" : "Tiles";
                         });

}  // namespace
}  // namespace eslam::slam
