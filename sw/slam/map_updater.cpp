#include "slam/map_updater.h"

#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "feature/extractor.h"

namespace eslam::slam {

bool should_cull(const MapPoint& p, int frame_index, const MapUpdateConfig& config) {
  if (config.cull_after_frames > 0 && frame_index - p.last_matched_frame > config.cull_after_frames)
    return true;
  return p.visible_count >= config.min_visible &&
         p.matched_count < config.min_match_ratio * p.visible_count;
}

bool should_cull_recent(const MapPoint& p, int observers, int keyframe,
                        const MapUpdateConfig& config) {
  const int age = keyframe - p.created_keyframe;
  if (age >= config.recent_keyframes) return false;
  if (p.matched_count + 1 < config.min_found_ratio * (p.visible_count + 1)) return true;
  return age >= config.observer_grace && observers < config.min_observers;
}

MapUpdateStats update_map(Map& map, const Frame& frame, const Pose& T_w_c,
                          const std::vector<int>& point_of, const Camera& camera,
                          const MapUpdateConfig& config) {
  if (point_of.size() != frame.size())
    throw std::runtime_error("update_map: point indices for " + std::to_string(point_of.size()) +
                             " features but the frame has " + std::to_string(frame.size()));
  MapUpdateStats stats;
  KeyFrame kf;
  kf.frame_index = frame.index;
  kf.T_w_c = T_w_c;
  const auto observe = [&](uint64_t id, size_t i) {
    kf.observations.push_back({id, frame.uv[i], frame.sigma_px[i], frame.depth_m[i],
                               frame.features[i].level, frame.features[i].descriptor});
  };
  const int keyframe = map.keyframes_added();
  std::vector<MapPoint>& points = map.points();
  for (size_t i = 0; i < frame.size(); ++i) {
    if (point_of[i] < 0) continue;
    MapPoint& p = points.at(static_cast<size_t>(point_of[i]));
    observe(p.id, i);
    if (config.refresh_descriptors) p.descriptor = frame.features[i].descriptor;
    if (config.fuse_observations && frame.depth_m[i] > 0) {
      const double n = p.depth_observations;
      p.p_w = (n * p.p_w + T_w_c * back_project(frame, i, camera)) / (n + 1);
      ++p.depth_observations;
      ++stats.fused;
    }
  }
  std::unordered_map<uint64_t, int> observers;
  if (config.keyframe_culling) {
    for (const KeyFrame& other : map.keyframes())
      for (const Observation& o : other.observations) ++observers[o.point_id];
    for (const Observation& o : kf.observations) ++observers[o.point_id];
  }
  stats.culled = static_cast<int>(map.remove_points_if([&](const MapPoint& p) {
    if (should_cull(p, frame.index, config)) return true;
    if (!config.keyframe_culling) return false;
    const auto it = observers.find(p.id);
    return should_cull_recent(p, it == observers.end() ? 0 : it->second, keyframe, config);
  }));
  for (size_t i = 0; i < frame.size(); ++i) {
    if (point_of[i] >= 0 || frame.depth_m[i] <= 0) continue;
    MapPoint p;
    p.p_w = T_w_c * back_project(frame, i, camera);
    p.descriptor = frame.features[i].descriptor;
    p.level = frame.features[i].level;
    p.created_frame = frame.index;
    p.last_matched_frame = frame.index;
    p.created_keyframe = keyframe;
    p.max_distance_m = (p.p_w - T_w_c.translation()).norm() * level_scale(p.level);
    map.add_point(p);
    observe(map.points().back().id, i);
    ++stats.added;
  }
  kf.points_created = stats.added;
  map.add_keyframe(std::move(kf));
  return stats;
}

}  // namespace eslam::slam
