#include "slam/tracker.h"

#include <algorithm>
#include <stdexcept>

#include "slam/covisibility.h"
#include "slam/local_bundle_adjuster.h"
#include "slam/local_map.h"
#include "slam/map_point_fusion.h"
#include "slam/map_updater.h"
#include "slam/point_descriptors.h"
#include "slam/pose_estimator.h"
#include "slam/pose_optimizer.h"
#include "slam/stopwatch.h"

namespace eslam::slam {

const char* to_string(TrackState s) {
  switch (s) {
    case TrackState::kInitialised:
      return "initialised";
    case TrackState::kTracked:
      return "tracked";
    case TrackState::kRelocalised:
      return "relocalised";
    case TrackState::kLost:
      return "lost";
  }
  return "?";
}

Tracker::Tracker(const Camera& camera, const TrackerConfig& config)
    : camera_(camera), config_(config) {}

std::optional<Pose> Tracker::fm_prediction(int index) const {
  if (index != frames())
    throw std::runtime_error("fm_prediction: asked for frame " + std::to_string(index) +
                             " but the next frame is " + std::to_string(frames()));
  if (index == 0) return std::nullopt;
  return motion_.predict(static_cast<size_t>(index), static_cast<size_t>(index));
}

void Tracker::rectify(Frame& frame) const {
  if (frame.index != frames())
    throw std::runtime_error("rectify: frame " + std::to_string(frame.index) +
                             " given but the next frame is " + std::to_string(frames()));
  const size_t n = timestamps_.size();
  if (camera_.readout_s == 0 || n < 2) return;
  const double dt = timestamps_[n - 1] - timestamps_[n - 2];
  if (!(dt > 0)) return;
  const Eigen::Vector3d omega = angular_velocity(motion_.velocity(n), dt);
  if (!(omega.norm() * camera_.readout_s <= kMaxReadoutTurnRad)) return;
  rectify_rolling_shutter(frame, camera_, omega);
}

bool Tracker::optimize_on(const Frame& frame, const MatchSet& matches, const Pose& T_c_w,
                          const OptimizerConfig& optimizer, Estimate& out) const {
  const std::vector<MapPoint>& points = map_.points();
  std::vector<Eigen::Vector2d> uv;
  std::vector<double> sigma, depth;
  std::vector<Eigen::Vector3d> p_w;
  for (const FeatureMatch& m : matches.matches) {
    uv.push_back(frame.uv[static_cast<size_t>(m.feature)]);
    sigma.push_back(frame.sigma_px[static_cast<size_t>(m.feature)]);
    depth.push_back(frame.depth_m[static_cast<size_t>(m.feature)]);
    p_w.push_back(points[static_cast<size_t>(m.point)].p_w);
  }
  const OptimizerResult opt = optimize_pose(T_c_w, uv, sigma, depth, p_w, camera_, optimizer);
  if (opt.inliers < config_.min_tracked) return false;
  out.T_c_w = opt.T_c_w;
  out.matches = matches;
  out.inlier = opt.inlier;
  out.inliers = opt.inliers;
  return true;
}

bool Tracker::track_with(const Frame& frame, const MatchSet& matches, Estimate& out,
                         const PnpConfig& pnp_config) const {
  const std::vector<MapPoint>& points = map_.points();
  std::vector<Eigen::Vector2d> uv;
  std::vector<Eigen::Vector3d> p_w;
  for (const FeatureMatch& m : matches.matches) {
    uv.push_back(frame.uv[static_cast<size_t>(m.feature)]);
    p_w.push_back(points[static_cast<size_t>(m.point)].p_w);
  }
  Stopwatch pe;
  const std::optional<PnpResult> pnp = estimate_pose_pnp(uv, p_w, camera_, pnp_config);
  out.pe_ms += pe.ms();
  if (!pnp) return false;
  Stopwatch po;
  const bool refine = config_.refine_matcher.window_px > 0;
  const bool ok = optimize_on(frame, matches, pnp->T_c_w,
                              refine ? config_.coarse_optimizer : config_.optimizer, out);
  if (ok && refine) {
    const MatchSet again =
        match_local_map(frame, map_, out.T_c_w, camera_, config_.refine_matcher, software_matcher_);
    Estimate refined;
    if (optimize_on(frame, again, out.T_c_w, config_.optimizer, refined) &&
        refined.inliers >= out.inliers) {
      out.T_c_w = refined.T_c_w;
      out.matches = std::move(refined.matches);
      out.inlier = std::move(refined.inlier);
      out.inliers = refined.inliers;
    }
  }
  out.po_ms += po.ms();
  return ok;
}

bool Tracker::retry(const Frame& frame, Estimate& out) const {
  if (frames() == 0) return false;
  const size_t known = static_cast<size_t>(frames());
  return search_from(
      frame, {motion_.predict(static_cast<size_t>(frame.index), known), motion_.last(known)}, out);
}

bool Tracker::search_from(const Frame& frame, const std::vector<std::optional<Pose>>& priors,
                          Estimate& out) const {
  if (config_.retry_matcher.window_px <= 0) return false;
  return track_best(frame, priors.size(), [&](size_t i) -> std::optional<MatchSet> {
    if (!priors[i]) return std::nullopt;
    Stopwatch fm;
    MatchSet wide =
        match_local_map(frame, map_, priors[i], camera_, config_.retry_matcher, software_matcher_);
    out.pe_ms += fm.ms();
    return wide;
  }, out);
}

bool Tracker::track_best(const Frame& frame, size_t n,
                         const std::function<std::optional<MatchSet>(size_t)>& matches,
                         Estimate& out) const {
  Estimate best;
  bool found = false;
  for (size_t i = 0; i < n; ++i) {
    const std::optional<MatchSet> m = matches(i);
    if (!m) continue;
    Estimate e;
    const bool ok = track_with(frame, *m, e, config_.retry_pnp);
    out.pe_ms += e.pe_ms;
    out.po_ms += e.po_ms;
    if (ok && (!found || e.inliers > best.inliers)) {
      best = std::move(e);
      found = true;
    }
  }
  if (!found) return false;
  best.pe_ms = out.pe_ms;
  best.po_ms = out.po_ms;
  out = std::move(best);
  return true;
}

Estimate Tracker::estimate(const Frame& frame, const MatchSet& fm) const {
  if (frame.index != frames())
    throw std::runtime_error("estimate: frame " + std::to_string(frame.index) +
                             " given but the next frame is " + std::to_string(frames()));
  Estimate out;
  const std::optional<Pose> prior =
      frames() == 0 ? std::nullopt : motion_.predict(frame.index, frames());
  if (map_.points().empty() || restart_map_) {
    out.state = TrackState::kInitialised;
    out.T_c_w = prior.value_or(Pose::Identity());
    return out;
  }
  if (fm.map_version != map_.version())
    throw std::runtime_error("estimate: FM ran on map version " + std::to_string(fm.map_version) +
                             ", the map is at " + std::to_string(map_.version()));
  if (track_with(frame, fm, out, config_.pnp)) {
    out.state = TrackState::kTracked;
    return out;
  }
  if (retry(frame, out)) {
    out.state = TrackState::kTracked;
    return out;
  }
  std::vector<std::optional<Pose>> keyframe_priors;
  for (size_t n = 0; n < relocalisation_keyframes_.size() &&
                     n < static_cast<size_t>(config_.relocalisation_keyframes);
       ++n)
    keyframe_priors.push_back(
        map_.keyframes()[static_cast<size_t>(relocalisation_keyframes_[n])].T_w_c.inverse());
  if (search_from(frame, keyframe_priors, out)) {
    out.state = TrackState::kRelocalised;
    return out;
  }
  // Against what each of those key frames saw (their observations' looks).
  if (track_best(frame, relocalisation_keyframes_.size(), [&](size_t i) -> std::optional<MatchSet> {
        return match_keyframe(frame, map_, static_cast<size_t>(relocalisation_keyframes_[i]),
                              config_.matcher);
      }, out)) {
    out.state = TrackState::kRelocalised;
    return out;
  }
  // Then against the whole local map (or the whole map).
  if (track_best(frame, 1, [&](size_t) -> std::optional<MatchSet> {
        const std::vector<int>* local = map_.local_points();
        return local ? match_points(frame, map_, *local, config_.matcher,
                                    config_.relocalisation_cross_check)
                     : match_whole_map(frame, map_, config_.matcher);
      }, out)) {
    out.state = TrackState::kRelocalised;
    return out;
  }
  out.state = TrackState::kLost;
  out.T_c_w = prior.value_or(Pose::Identity());
  out.matches = MatchSet{};
  out.inlier.clear();
  out.inliers = 0;
  out.warning = "frame " + std::to_string(frame.index) + " (" + frame.timestamp_text + "): " +
                (frame.size() == 0 ? "no usable features"
                                   : std::to_string(fm.matches.size()) + " matches of " +
                                         std::to_string(frame.size()) + " features") +
                ", tracking and relocalisation failed; motion-model pose used";
  return out;
}

bool Tracker::commit(const Frame& frame, const Estimate& e) {
  if (frame.index != frames())
    throw std::runtime_error("commit: frame " + std::to_string(frame.index) +
                             " given but the next frame is " + std::to_string(frames()));
  motion_.push(e.T_c_w);
  timestamps_.push_back(frame.timestamp);
  std::vector<MapPoint>& points = map_.points();
  if (e.state == TrackState::kTracked || e.state == TrackState::kRelocalised) {
    for (int j : e.matches.visible_points) ++points[static_cast<size_t>(j)].visible_count;
    for (size_t m = 0; m < e.matches.matches.size(); ++m) {
      if (!e.inlier[m]) continue;
      MapPoint& p = points[static_cast<size_t>(e.matches.matches[m].point)];
      ++p.matched_count;
      p.last_matched_frame = frame.index;
    }
  }
  const Pose T_w_c = e.T_c_w.inverse();
  bool key = false;
  if (e.state == TrackState::kInitialised) {
    key = true;
    lost_in_a_row_ = 0;
  } else if (e.state == TrackState::kLost) {
    ++lost_in_a_row_;
    if (lost_in_a_row_ >= config_.reinit_after_lost) {
      restart_map_ = true;  // the next frame starts a new map at its prior
      lost_in_a_row_ = 0;
    }
  } else {
    lost_in_a_row_ = 0;
    KeyFrameInputs in;
    in.T_w_c = T_w_c;
    in.T_w_kf = keyframe_poses_.empty() ? Pose::Identity() : keyframe_poses_.back();
    in.tracked = e.inliers;
    in.frames_since_keyframe = frame.index - last_keyframe_;
    key = is_keyframe(in, config_.keyframe);
  }
  if (key) {
    last_keyframe_ = frame.index;
    keyframe_poses_.push_back(T_w_c);
  }
  reference_keyframe_.push_back(static_cast<int>(keyframe_poses_.size()) - 1);
  T_kf_c_.push_back(keyframe_poses_.empty() ? T_w_c : keyframe_poses_.back().inverse() * T_w_c);
  return key;
}

double Tracker::update_map(const Frame& frame, const Estimate& e) {
  Stopwatch mu;
  if (e.state == TrackState::kInitialised) {
    map_.clear();
    relocalisation_keyframes_.clear();
    restart_map_ = false;
    map_keyframes_offset_ = keyframe_poses_.size() - 1;  // this frame's is the map's first
  }
  std::vector<int> point_of(frame.size(), -1);
  for (size_t m = 0; m < e.matches.matches.size(); ++m)
    if (e.inlier[m])
      point_of[static_cast<size_t>(e.matches.matches[m].feature)] = e.matches.matches[m].point;
  const Pose T_w_c = e.T_c_w.inverse();
  if (config_.fusion.enabled && !map_.keyframes().empty()) {
    const Covisibility graph = build_covisibility(map_);
    std::vector<int> seeds;
    for (int j : point_of)
      if (j >= 0) seeds.push_back(j);
    const std::vector<int> candidates =
        points_of(graph, local_keyframes(graph, seeds, config_.local_map));
    fuse_map_points(map_, frame, T_w_c, point_of, candidates, camera_, config_.fusion);
  }
  eslam::slam::update_map(map_, frame, T_w_c, point_of, camera_, config_.map);
  const LocalBundleStats ba = adjust_local_map(map_, camera_, config_.bundle);
  if (config_.map.distinctive_descriptors) {
    std::vector<uint64_t> ids;
    for (const Observation& o : map_.keyframes().back().observations) ids.push_back(o.point_id);
    std::sort(ids.begin(), ids.end());
    update_descriptors(map_, ids);
  }
  // FM's local map and relocalisation's key frames, from the new key frame.
  const Covisibility graph = build_covisibility(map_);
  const int newest = static_cast<int>(map_.keyframes().size()) - 1;
  if (config_.local_map.enabled) {
    const std::vector<int>& seen = graph.points[static_cast<size_t>(newest)];
    map_.set_local_points(points_of(graph, local_keyframes(graph, seen, config_.local_map)));
  }
  relocalisation_keyframes_ =
      relocalisation_order(graph, newest, config_.relocalisation_keyframes,
                           std::max(config_.relocalisation_keyframes,
                                    config_.relocalisation_max_keyframes));
  if (ba.keyframes == 0) return mu.ms();
  take_keyframe_poses("update_map");
  motion_.correct_last(map_.keyframes().back().T_w_c.inverse());
  return mu.ms();
}

void Tracker::take_keyframe_poses(const char* caller) {
  const std::vector<KeyFrame>& kfs = map_.keyframes();
  if (map_keyframes_offset_ + kfs.size() != keyframe_poses_.size())
    throw std::runtime_error(std::string(caller) + ": the map has " + std::to_string(kfs.size()) +
                             " key frames, the tracker expected " +
                             std::to_string(keyframe_poses_.size() - map_keyframes_offset_));
  for (size_t j = 0; j < kfs.size(); ++j) keyframe_poses_[map_keyframes_offset_ + j] = kfs[j].T_w_c;
}

LocalBundleStats Tracker::adjust_whole_map() {
  if (!config_.final_bundle_enabled) return {};
  LocalBundleConfig whole = config_.final_bundle;
  // Every key frame of the map moves but its first: nothing older observes
  // its points, so adjust_local_map holds the window's oldest.
  whole.window = static_cast<int>(map_.keyframes().size());
  whole.covisible = false;
  const LocalBundleStats ba = adjust_local_map(map_, camera_, whole);
  take_keyframe_poses("adjust_whole_map");
  return ba;
}

Pose Tracker::refined_pose(int index) const {
  if (index < 0 || index >= frames())
    throw std::runtime_error("refined_pose: frame " + std::to_string(index) + " of " +
                             std::to_string(frames()) + " committed");
  const int kf = reference_keyframe_[static_cast<size_t>(index)];
  const Pose& T_kf_c = T_kf_c_[static_cast<size_t>(index)];
  return kf < 0 ? T_kf_c : keyframe_poses_[static_cast<size_t>(kf)] * T_kf_c;
}

}  // namespace eslam::slam
