#include "slam/map_point_fusion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "common/tables.h"
#include "match/brief_matcher.h"

namespace eslam::slam {
namespace {

constexpr int kLevels = tables::kPyramidLevels;
constexpr double kScale = 1.2;

struct Proposal {
  int feature = 0;
  int point = 0;
  int distance = 0;
};

// Features by grid cell, for the window search.
class FeatureGrid {
 public:
  FeatureGrid(const Frame& frame, double cell) : cell_(cell) {
    cols_ = std::max(1, static_cast<int>(std::ceil(frame.width / cell)));
    rows_ = std::max(1, static_cast<int>(std::ceil(frame.height / cell)));
    cells_.resize(static_cast<size_t>(cols_ * rows_));
    for (size_t i = 0; i < frame.size(); ++i)
      cells_[static_cast<size_t>(index(frame.uv[i].x(), frame.uv[i].y()))].push_back(
          static_cast<int>(i));
  }
  template <typename Fn>
  void around(const Eigen::Vector2d& uv, double r, Fn fn) const {
    const int x0 = clamp_col(static_cast<int>(std::floor((uv.x() - r) / cell_)));
    const int x1 = clamp_col(static_cast<int>(std::floor((uv.x() + r) / cell_)));
    const int y0 = clamp_row(static_cast<int>(std::floor((uv.y() - r) / cell_)));
    const int y1 = clamp_row(static_cast<int>(std::floor((uv.y() + r) / cell_)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (int i : cells_[static_cast<size_t>(y * cols_ + x)]) fn(i);
  }

 private:
  int clamp_col(int x) const { return std::clamp(x, 0, cols_ - 1); }
  int clamp_row(int y) const { return std::clamp(y, 0, rows_ - 1); }
  int index(double u, double v) const {
    return clamp_row(static_cast<int>(v / cell_)) * cols_ + clamp_col(static_cast<int>(u / cell_));
  }
  double cell_;
  int cols_ = 1, rows_ = 1;
  std::vector<std::vector<int>> cells_;
};

}  // namespace

int predicted_level(double max_distance_m, double distance_m, int levels, int fallback) {
  if (max_distance_m <= 0 || distance_m <= 0) return std::clamp(fallback, 0, levels - 1);
  const int l =
      static_cast<int>(std::ceil(std::log(max_distance_m / distance_m) / std::log(kScale)));
  return std::clamp(l, 0, levels - 1);
}

FusionStats fuse_map_points(Map& map, const Frame& frame, const Pose& T_w_c,
                            std::vector<int>& point_of, const std::vector<int>& candidates,
                            const Camera& camera, const FusionConfig& config) {
  if (point_of.size() != frame.size())
    throw std::runtime_error("fuse_map_points: point indices for " +
                             std::to_string(point_of.size()) + " features but the frame has " +
                             std::to_string(frame.size()));
  FusionStats stats;
  if (!config.enabled || frame.size() == 0) return stats;
  std::vector<MapPoint>& points = map.points();
  std::vector<char> matched(points.size(), 0);
  for (int j : point_of)
    if (j >= 0) matched.at(static_cast<size_t>(j)) = 1;

  const Pose T_c_w = T_w_c.inverse();
  const Eigen::Vector3d centre = T_w_c.translation();
  const double fx_b = camera.fx * config.depth_baseline_m;
  const FeatureGrid grid(frame, 32);
  std::vector<Proposal> proposals;
  for (int j : candidates) {
    if (j < 0 || static_cast<size_t>(j) >= points.size())
      throw std::runtime_error("fuse_map_points: candidate " + std::to_string(j) + " of " +
                               std::to_string(points.size()) + " points");
    if (matched[static_cast<size_t>(j)]) continue;
    const MapPoint& p = points[static_cast<size_t>(j)];
    const Eigen::Vector3d p_c = T_c_w * p.p_w;
    if (p_c.z() <= 0.05) continue;
    const Eigen::Vector2d proj(camera.fx * p_c.x() / p_c.z() + camera.cx,
                               camera.fy * p_c.y() / p_c.z() + camera.cy);
    if (proj.x() < 0 || proj.y() < 0 || proj.x() >= frame.width || proj.y() >= frame.height)
      continue;
    const double dist = (p.p_w - centre).norm();
    if (p.max_distance_m > 0) {
      const double min_distance = p.max_distance_m / std::pow(kScale, kLevels - 1);
      if (dist > 1.2 * p.max_distance_m || dist < 0.8 * min_distance) continue;
    }
    ++stats.searched;
    const int level = predicted_level(p.max_distance_m, dist, kLevels, p.level);
    const double r = config.window_px * std::pow(kScale, level);
    int best = -1, best_d = config.max_distance + 1;
    grid.around(proj, r, [&](int i) {
      const size_t f = static_cast<size_t>(i);
      const int l = frame.features[f].level;
      if (l < level - 1 || l > level) return;
      const Eigen::Vector2d e = frame.uv[f] - proj;
      if (std::abs(e.x()) > r || std::abs(e.y()) > r) return;
      double e2 = e.squaredNorm();
      const bool depth = fx_b > 0 && frame.depth_m[f] > 0;
      if (depth) {
        const double d = fx_b * (1.0 / frame.depth_m[f] - 1.0 / p_c.z());
        e2 += d * d;
      }
      e2 /= frame.sigma_px[f] * frame.sigma_px[f];
      if (e2 > (depth ? config.chi2_threshold_depth : config.chi2_threshold)) return;
      const int d = hamming_distance(frame.features[f].descriptor, p.descriptor);
      if (d < best_d || (d == best_d && i < best)) {
        best_d = d;
        best = i;
      }
    });
    if (best >= 0) proposals.push_back({best, j, best_d});
  }
  if (proposals.empty()) return stats;
  std::sort(proposals.begin(), proposals.end(), [](const Proposal& a, const Proposal& b) {
    if (a.feature != b.feature) return a.feature < b.feature;
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.point < b.point;
  });

  // Observers per point (key frames), to choose which of two points stays.
  std::unordered_map<uint64_t, int> observers;
  for (const KeyFrame& kf : map.keyframes())
    for (const Observation& o : kf.observations) ++observers[o.point_id];
  const auto observed = [&](int j) {
    const auto it = observers.find(points[static_cast<size_t>(j)].id);
    return it == observers.end() ? 0 : it->second;
  };
  // replaced[id] = the id it was merged into.
  std::unordered_map<uint64_t, uint64_t> replaced;
  const auto merge = [&](int keep, int drop) {
    MapPoint& k = points[static_cast<size_t>(keep)];
    const MapPoint& d = points[static_cast<size_t>(drop)];
    k.visible_count += d.visible_count;
    k.matched_count += d.matched_count;
    k.last_matched_frame = std::max(k.last_matched_frame, d.last_matched_frame);
    k.created_keyframe = std::min(k.created_keyframe, d.created_keyframe);
    replaced[d.id] = k.id;
    ++stats.merged;
  };
  for (size_t a = 0; a < proposals.size();) {
    size_t b = a;
    while (b < proposals.size() && proposals[b].feature == proposals[a].feature) ++b;
    const size_t f = static_cast<size_t>(proposals[a].feature);
    std::vector<int> group;
    if (point_of[f] >= 0) group.push_back(point_of[f]);
    for (size_t q = a; q < b; ++q) group.push_back(proposals[q].point);
    if (point_of[f] < 0) ++stats.joined;
    if (!config.merge) group.resize(1);
    // The survivor: the most observers, then the lowest id.
    int keep = group.front();
    for (int j : group) {
      const int oj = observed(j), ok = observed(keep);
      if (oj > ok ||
          (oj == ok && points[static_cast<size_t>(j)].id < points[static_cast<size_t>(keep)].id))
        keep = j;
    }
    for (int j : group)
      if (j != keep) merge(keep, j);
    point_of[f] = keep;
    a = b;
  }
  if (replaced.empty()) return stats;

  // Observations of merged points move to the survivor (one per key frame).
  for (KeyFrame& kf : map.keyframes()) {
    bool touched = false;
    std::vector<char> was_moved(kf.observations.size(), 0);
    for (size_t n = 0; n < kf.observations.size(); ++n) {
      Observation& o = kf.observations[n];
      const auto it = replaced.find(o.point_id);
      if (it != replaced.end()) {
        o.point_id = it->second;
        was_moved[n] = 1;
        touched = true;
      }
    }
    const auto moved_from = [&](const Observation& o) {
      return was_moved[static_cast<size_t>(&o - kf.observations.data())] != 0;
    };
    if (!touched) continue;
    // A key frame that observed both keeps its observation of the survivor.
    std::vector<uint64_t> own;
    for (const Observation& o : kf.observations)
      if (!moved_from(o)) own.push_back(o.point_id);
    std::sort(own.begin(), own.end());
    std::vector<Observation> kept;
    kept.reserve(kf.observations.size());
    std::vector<uint64_t> taken;
    for (const Observation& o : kf.observations) {
      const bool moved = moved_from(o);
      if (moved && std::binary_search(own.begin(), own.end(), o.point_id)) continue;
      if (std::find(taken.begin(), taken.end(), o.point_id) != taken.end()) continue;
      if (moved) taken.push_back(o.point_id);
      kept.push_back(o);
    }
    kf.observations.swap(kept);
  }
  std::vector<uint64_t> ids(points.size());
  for (size_t j = 0; j < points.size(); ++j) ids[j] = points[j].id;
  map.remove_points_if([&](const MapPoint& p) { return replaced.count(p.id) > 0; });
  std::unordered_map<uint64_t, int> index_of;
  for (size_t j = 0; j < map.points().size(); ++j)
    index_of.emplace(map.points()[j].id, static_cast<int>(j));
  for (int& j : point_of) {
    if (j < 0) continue;
    const auto it = index_of.find(ids[static_cast<size_t>(j)]);
    if (it == index_of.end())
      throw std::runtime_error("fuse_map_points: a matched point was merged away");
    j = it->second;
  }
  return stats;
}

}  // namespace eslam::slam
