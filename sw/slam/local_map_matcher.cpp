#include "slam/local_map_matcher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "common/tables.h"
#include "match/guided_map.h"

namespace eslam::slam {
namespace {

constexpr int kLevels = tables::kPyramidLevels;

bool accepted(const MatchResult& r, const MatcherConfig& config) {
  if (r.best_index == kNoIndex || r.best_distance > config.max_distance) return false;
  if (r.second_distance == kNoDistance) return true;
  return r.best_distance < config.ratio * r.second_distance;
}

// Keeps, per point, the match with the smallest distance (ties: lower feature).
std::vector<FeatureMatch> one_to_one(std::vector<FeatureMatch> matches) {
  std::sort(matches.begin(), matches.end(), [](const FeatureMatch& a, const FeatureMatch& b) {
    if (a.point != b.point) return a.point < b.point;
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.feature < b.feature;
  });
  std::vector<FeatureMatch> out;
  for (const FeatureMatch& m : matches)
    if (out.empty() || out.back().point != m.point) out.push_back(m);
  std::sort(out.begin(), out.end(),
            [](const FeatureMatch& a, const FeatureMatch& b) { return a.feature < b.feature; });
  return out;
}

std::vector<Descriptor> frame_descriptors(const Frame& frame, const std::vector<int>& which) {
  std::vector<Descriptor> out;
  out.reserve(which.size());
  for (int i : which) out.push_back(frame.features[static_cast<size_t>(i)].descriptor);
  return out;
}

// Every feature against every point, in one matcher call.
template <typename MatchFn>
std::vector<FeatureMatch> match_all(const Frame& frame, const std::vector<MapPoint>& points,
                                    const MatcherConfig& config, MatchFn match) {
  std::vector<Descriptor> queries, descs;
  queries.reserve(frame.size());
  for (const Feature& f : frame.features) queries.push_back(f.descriptor);
  descs.reserve(points.size());
  for (const MapPoint& p : points) descs.push_back(p.descriptor);
  const std::vector<MatchResult> results = match(queries, descs);
  std::vector<FeatureMatch> raw;
  for (size_t i = 0; i < results.size(); ++i)
    if (accepted(results[i], config))
      raw.push_back(
          {static_cast<int>(i), static_cast<int>(results[i].best_index), results[i].best_distance});
  return one_to_one(raw);
}

// The projections (undistorted pixels) of the points in front of the camera
// and inside the image; their indices in `visible`, in map order. Only the
// map's local points when it has them (Map::local_points).
std::vector<Eigen::Vector2d> project_points(const Map& map, const Pose& T_c_w,
                                            const Camera& camera, const Frame& frame,
                                            std::vector<int>& visible) {
  const std::vector<MapPoint>& points = map.points();
  std::vector<Eigen::Vector2d> proj(points.size());
  const std::vector<int>* local = map.local_points();
  const size_t n = local ? local->size() : points.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t j = local ? static_cast<size_t>((*local)[k]) : k;
    const Eigen::Vector3d p_c = T_c_w * points[j].p_w;
    if (p_c.z() <= 0.05) continue;
    const double u = camera.fx * p_c.x() / p_c.z() + camera.cx;
    const double v = camera.fy * p_c.y() / p_c.z() + camera.cy;
    if (u < 0 || v < 0 || u >= frame.width || v >= frame.height) continue;
    proj[j] = {u, v};
    visible.push_back(static_cast<int>(j));
  }
  return proj;
}

// The search by projection as one guided matching run (docs/spec.md 9.1):
// the visible points at their predicted raw-image positions, every level
// admitted, the window radius_l = window_px * 1.2^level; then the same
// acceptance as the tiles. When more than kMatchCacheSize are visible, the
// higher found ratio (matched + 2) / (visible + 4) first (exact, by cross
// products), then the nearer, then the lower index. The counters are PO's:
// FM runs after MU, where nothing counts meanwhile (runner.h).
MatchSet guided_search(const Frame& frame, const Map& map, const Pose& T_c_w, const Camera& camera,
                       const MatcherConfig& config, FrontEnd& front_end) {
  MatchSet out;
  out.map_version = map.version();
  const std::vector<MapPoint>& points = map.points();
  GuidedConfig g;
  g.grid = guided_grid(frame.width, frame.height);
  g.radius = guided_radii(config.window_px);
  const std::vector<Eigen::Vector2d> proj =
      project_points(map, T_c_w, camera, frame, out.visible_points);
  std::vector<int> searched = out.visible_points;
  const size_t cap = static_cast<size_t>(tables::kMatchCacheSize);
  if (searched.size() > cap) {
    std::vector<double> depth(points.size(), 0.0);
    for (int j : searched)
      depth[static_cast<size_t>(j)] = (T_c_w * points[static_cast<size_t>(j)].p_w).z();
    std::sort(searched.begin(), searched.end(), [&](int a, int b) {
      const size_t ia = static_cast<size_t>(a), ib = static_cast<size_t>(b);
      const int64_t ra = int64_t{points[ia].matched_count + 2} * (points[ib].visible_count + 4);
      const int64_t rb = int64_t{points[ib].matched_count + 2} * (points[ia].visible_count + 4);
      if (ra != rb) return ra > rb;
      if (depth[ia] != depth[ib]) return depth[ia] < depth[ib];
      return a < b;
    });
    searched.resize(cap);
  }
  std::vector<Prediction> predictions;
  std::vector<int> point_of;  // the point of each prediction
  for (int j : searched) {
    const Eigen::Vector2d& uv = proj[static_cast<size_t>(j)];
    const cv::Point2d raw = camera.distort(uv.x(), uv.y());
    Prediction p;
    p.descriptor = points[static_cast<size_t>(j)].descriptor;
    p.u = raw.x;
    p.v = raw.y;
    predictions.push_back(p);
    point_of.push_back(j);
  }
  const GuidedMap guided = guided_map(predictions, g.grid);
  const std::vector<MatchResult> results = front_end.match_guided(frame.features, guided.entries, g);
  std::vector<FeatureMatch> raw;
  for (size_t i = 0; i < results.size(); ++i) {
    if (!accepted(results[i], config)) continue;
    const int j = point_of[static_cast<size_t>(guided.source[results[i].best_index])];
    const double window = config.window_px * std::pow(1.2, frame.features[i].level);
    if ((proj[static_cast<size_t>(j)] - frame.uv[i]).norm() > window) continue;
    raw.push_back({static_cast<int>(i), j, results[i].best_distance});
  }
  out.matches = one_to_one(raw);
  return out;
}

}  // namespace

MatchSet match_local_map(const Frame& frame, const Map& map, const std::optional<Pose>& T_c_w_pred,
                         const Camera& camera, const MatcherConfig& config, FrontEnd& front_end) {
  MatchSet out;
  out.map_version = map.version();
  const std::vector<MapPoint>& points = map.points();
  if (points.empty() || frame.size() == 0) return out;
  if (!T_c_w_pred) {
    out.matches = match_all(frame, points, config,
                            [&](const auto& q, const auto& m) { return front_end.match(q, m); });
    return out;
  }

  const Pose& T_c_w = *T_c_w_pred;
  if (config.guided && front_end.guided())
    return guided_search(frame, map, T_c_w, camera, config, front_end);
  const int tile = config.tile_px;
  const int tiles_x = (frame.width + tile - 1) / tile;
  const int tiles_y = (frame.height + tile - 1) / tile;
  const double max_window = config.window_px * std::pow(1.2, kLevels - 1);

  // Projections of the points in front of the camera and inside the image,
  // and the tiles whose windows they reach.
  const std::vector<Eigen::Vector2d> proj =
      project_points(map, T_c_w, camera, frame, out.visible_points);
  std::vector<std::vector<int>> tile_points(static_cast<size_t>(tiles_x * tiles_y));
  for (int j : out.visible_points) {
    const double u = proj[static_cast<size_t>(j)].x(), v = proj[static_cast<size_t>(j)].y();
    const int x0 = std::max(0, static_cast<int>((u - max_window) / tile));
    const int x1 = std::min(tiles_x - 1, static_cast<int>((u + max_window) / tile));
    const int y0 = std::max(0, static_cast<int>((v - max_window) / tile));
    const int y1 = std::min(tiles_y - 1, static_cast<int>((v + max_window) / tile));
    for (int ty = y0; ty <= y1; ++ty)
      for (int tx = x0; tx <= x1; ++tx)
        tile_points[static_cast<size_t>(ty * tiles_x + tx)].push_back(static_cast<int>(j));
  }

  std::vector<std::vector<int>> tile_features(tile_points.size());
  for (size_t i = 0; i < frame.size(); ++i) {
    const Eigen::Vector2d& uv = frame.uv[i];
    const int tx = std::clamp(static_cast<int>(uv.x() / tile), 0, tiles_x - 1);
    const int ty = std::clamp(static_cast<int>(uv.y() / tile), 0, tiles_y - 1);
    tile_features[static_cast<size_t>(ty * tiles_x + tx)].push_back(static_cast<int>(i));
  }

  // One matcher call per tile and pyramid level: the level's features against
  // the points projecting within that level's window of the tile.
  std::vector<FeatureMatch> raw;
  std::vector<Descriptor> descs;
  std::vector<int> cands, feats;
  for (size_t t = 0; t < tile_points.size(); ++t) {
    if (tile_features[t].empty() || tile_points[t].empty()) continue;
    const double x0 = static_cast<double>(t % tiles_x) * tile, x1 = x0 + tile;
    const double y0 = static_cast<double>(t / tiles_x) * tile, y1 = y0 + tile;
    for (int level = 0; level < kLevels; ++level) {
      feats.clear();
      for (int i : tile_features[t])
        if (frame.features[static_cast<size_t>(i)].level == level) feats.push_back(i);
      if (feats.empty()) continue;
      const double window = config.window_px * std::pow(1.2, level);
      cands.clear();
      descs.clear();
      for (int j : tile_points[t]) {
        const Eigen::Vector2d& uv = proj[static_cast<size_t>(j)];
        const double dx = std::max({x0 - uv.x(), 0.0, uv.x() - x1});
        const double dy = std::max({y0 - uv.y(), 0.0, uv.y() - y1});
        if (dx > window || dy > window) continue;
        cands.push_back(j);
        descs.push_back(points[static_cast<size_t>(j)].descriptor);
      }
      if (cands.empty()) continue;
      const std::vector<MatchResult> results =
          front_end.match(frame_descriptors(frame, feats), descs);
      for (size_t q = 0; q < results.size(); ++q) {
        if (!accepted(results[q], config)) continue;
        const int i = feats[q];
        const int j = cands[results[q].best_index];
        if ((proj[static_cast<size_t>(j)] - frame.uv[static_cast<size_t>(i)]).norm() > window)
          continue;
        raw.push_back({i, j, results[q].best_distance});
      }
    }
  }
  out.matches = one_to_one(raw);
  return out;
}

MatchSet match_points(const Frame& frame, const Map& map, const std::vector<int>& candidates,
                      const MatcherConfig& config, bool cross_check) {
  MatchSet out;
  out.map_version = map.version();
  const std::vector<MapPoint>& points = map.points();
  if (candidates.empty() || frame.size() == 0) return out;
  std::vector<MapPoint> chosen;
  chosen.reserve(candidates.size());
  for (int j : candidates) {
    if (j < 0 || static_cast<size_t>(j) >= points.size())
      throw std::runtime_error("match_points: candidate " + std::to_string(j) + " of " +
                               std::to_string(points.size()) + " map points");
    chosen.push_back(points[static_cast<size_t>(j)]);
  }
  out.matches = match_all(frame, chosen, config,
                          [](const auto& q, const auto& m) { return match_descriptors(q, m); });
  if (cross_check) {
    // Mutual nearest neighbours only: each kept point's nearest feature is
    // the one matched to it.
    std::vector<Descriptor> feats, descs;
    for (const Feature& f : frame.features) feats.push_back(f.descriptor);
    for (const FeatureMatch& m : out.matches)
      descs.push_back(chosen[static_cast<size_t>(m.point)].descriptor);
    const std::vector<MatchResult> back = match_descriptors(descs, feats);
    std::vector<FeatureMatch> kept;
    for (size_t k = 0; k < out.matches.size(); ++k)
      if (back[k].best_index == static_cast<uint32_t>(out.matches[k].feature))
        kept.push_back(out.matches[k]);
    out.matches.swap(kept);
  }
  for (FeatureMatch& m : out.matches) m.point = candidates[static_cast<size_t>(m.point)];
  std::sort(out.matches.begin(), out.matches.end(),
            [](const FeatureMatch& a, const FeatureMatch& b) { return a.feature < b.feature; });
  return out;
}

MatchSet match_keyframe(const Frame& frame, const Map& map, size_t keyframe,
                        const MatcherConfig& config) {
  if (keyframe >= map.keyframes().size())
    throw std::runtime_error("match_keyframe: key frame " + std::to_string(keyframe) + " of " +
                             std::to_string(map.keyframes().size()));
  MatchSet out;
  out.map_version = map.version();
  const std::vector<MapPoint>& points = map.points();
  std::unordered_map<uint64_t, int> index_of;
  index_of.reserve(points.size());
  for (size_t j = 0; j < points.size(); ++j) index_of.emplace(points[j].id, static_cast<int>(j));
  std::vector<MapPoint> looks;  // the key frame's look of each point
  std::vector<int> point_of;
  for (const Observation& o : map.keyframes()[keyframe].observations) {
    const auto it = index_of.find(o.point_id);
    if (it == index_of.end()) continue;
    MapPoint p;
    p.descriptor = o.descriptor;
    looks.push_back(p);
    point_of.push_back(it->second);
  }
  if (looks.empty() || frame.size() == 0) return out;
  std::vector<FeatureMatch> matches = match_all(
      frame, looks, config, [](const auto& q, const auto& m) { return match_descriptors(q, m); });
  std::vector<Descriptor> feats, descs;
  for (const Feature& f : frame.features) feats.push_back(f.descriptor);
  for (const FeatureMatch& m : matches)
    descs.push_back(looks[static_cast<size_t>(m.point)].descriptor);
  const std::vector<MatchResult> back = match_descriptors(descs, feats);
  for (size_t k = 0; k < matches.size(); ++k) {
    if (back[k].best_index != static_cast<uint32_t>(matches[k].feature)) continue;
    FeatureMatch m = matches[k];
    m.point = point_of[static_cast<size_t>(m.point)];
    out.matches.push_back(m);
  }
  return out;
}

MatchSet match_whole_map(const Frame& frame, const Map& map, const MatcherConfig& config) {
  MatchSet out;
  out.map_version = map.version();
  const std::vector<MapPoint>& points = map.points();
  if (points.empty() || frame.size() == 0) return out;
  out.matches = match_all(frame, points, config,
                          [](const auto& q, const auto& m) { return match_descriptors(q, m); });
  return out;
}

}  // namespace eslam::slam
