#include "slam/map_updater.h"

#include <stdexcept>
#include <utility>

namespace eslam::slam {

bool should_cull(const MapPoint& p, int frame_index, const MapUpdateConfig& config) {
  if (frame_index - p.last_matched_frame > config.cull_after_frames) return true;
  return p.visible_count >= config.min_visible &&
         p.matched_count < config.min_match_ratio * p.visible_count;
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
    kf.observations.push_back({id, frame.uv[i], frame.sigma_px[i], frame.depth_m[i]});
  };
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
  stats.culled = static_cast<int>(
      map.remove_points_if([&](const MapPoint& p) { return should_cull(p, frame.index, config); }));
  for (size_t i = 0; i < frame.size(); ++i) {
    if (point_of[i] >= 0 || frame.depth_m[i] <= 0) continue;
    MapPoint p;
    p.p_w = T_w_c * back_project(frame, i, camera);
    p.descriptor = frame.features[i].descriptor;
    p.level = frame.features[i].level;
    p.created_frame = frame.index;
    p.last_matched_frame = frame.index;
    map.add_point(p);
    observe(map.points().back().id, i);
    ++stats.added;
  }
  kf.points_created = stats.added;
  map.add_keyframe(std::move(kf));
  return stats;
}

}  // namespace eslam::slam
