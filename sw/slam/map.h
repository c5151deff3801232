// The global map: 3-D points with the descriptor they were created with, and
// the key frames that created them (paper section 2.1, "map updating").
//
// Threading: the map's structure (the point list, positions, descriptors, key
// frames and the local map) only changes in map updating (map_updater.h);
// feature matching of the next frame reads exactly those fields, and the
// per-point counters are written by the tracker thread only, so FM may run
// concurrently with PE/PO (tracker.h).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "feature/feature.h"
#include "slam/pose.h"

namespace eslam::slam {

struct MapPoint {
  uint64_t id = 0;
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();
  Descriptor descriptor{};
  int level = 0;  // pyramid level it was seen at when created
  int created_frame = 0;
  int last_matched_frame = 0;  // last frame it was a pose-optimisation inlier of
  int visible_count = 0;       // frames it projected into (searched for)
  int matched_count = 0;       // frames it was an inlier of
  int depth_observations = 1;  // key-frame depth readings p_w is the mean of
  int created_keyframe = 0;    // Map::keyframes_added() when it was created
  // Distance from the creating camera times 1.2^level: the farthest distance
  // at which level 0 still sees it (ORB-SLAM's scale prediction; 0 = unknown).
  double max_distance_m = 0;
};

// One key frame's measurement of a map point: what local bundle adjustment
// (local_bundle_adjuster.h) fits the point and the key frame's pose to.
struct Observation {
  uint64_t point_id = 0;  // MapPoint::id (ids outlive culling; indices do not)
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();  // undistorted level-0 pixel
  double sigma_px = 1;
  double depth_m = 0;  // 0 = no reading
  int level = 0;       // pyramid level of the feature
  Descriptor descriptor{};
};

struct KeyFrame {
  int frame_index = 0;
  Pose T_w_c = Pose::Identity();
  int points_created = 0;
  std::vector<Observation> observations;
};

class Map {
 public:
  const std::vector<MapPoint>& points() const { return points_; }
  std::vector<MapPoint>& points() { return points_; }
  const std::vector<KeyFrame>& keyframes() const { return keyframes_; }
  // Increases whenever the point list changes: indices into points() are only
  // valid for the version they were taken at.
  uint64_t version() const { return version_; }

  void add_point(MapPoint p);
  void add_keyframe(KeyFrame kf) { keyframes_.push_back(std::move(kf)); }
  std::vector<KeyFrame>& keyframes() { return keyframes_; }
  // Key frames added since the last clear() (key frames are never removed).
  int keyframes_added() const { return static_cast<int>(keyframes_.size()); }

  // FM's local map (local_map.h): indices into points(), ascending, set by MU
  // for the version the point list has then. nullptr when none is set for the
  // current version: FM then searches every point.
  void set_local_points(std::vector<int> indices);
  const std::vector<int>* local_points() const {
    return local_version_ == version_ && has_local_ ? &local_points_ : nullptr;
  }
  // Removes every point for which drop(point) is true, keeping the order of
  // the rest. Returns the number removed.
  template <typename Pred>
  size_t remove_points_if(Pred drop);
  void clear();

 private:
  std::vector<MapPoint> points_;
  std::vector<KeyFrame> keyframes_;
  uint64_t next_id_ = 0;
  uint64_t version_ = 0;
  std::vector<int> local_points_;
  uint64_t local_version_ = 0;
  bool has_local_ = false;
};

template <typename Pred>
size_t Map::remove_points_if(Pred drop) {
  const size_t before = points_.size();
  std::vector<MapPoint> kept;
  kept.reserve(points_.size());
  for (const MapPoint& p : points_)
    if (!drop(p)) kept.push_back(p);
  points_.swap(kept);
  ++version_;
  return before - points_.size();
}

}  // namespace eslam::slam
