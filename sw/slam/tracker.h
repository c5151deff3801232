// The tracker: the state that lives from frame to frame (map, motion model,
// last key frame) and one method per stage after FM. It owns no thread and no
// I/O; the runner (runner.h) schedules the stages, with or without the
// paper's pipeline, and gets the same result either way because
//   * FM of frame k + 1 is a pure function of (its features, the map, a
//     prediction), and the prediction comes from fm_prediction(k + 1): the
//     motion model over the poses of frames <= k, so FM waits for PO and MU
//     of frame k (the paper's Fig. 7 for key frames, here for every frame:
//     one FM run a frame, docs/accuracy.md);
//   * the map changes in update_map() only (MU: new points, culling, then
//     local bundle adjustment of the last key frames and their points), and
//     between frames;
//   * estimate() reads; commit() is the only writer of counters and poses.
//
// A frame FM does not track is searched again before it counts as lost
// (retry: config.retry_matcher's wider window, from the constant-velocity and
// the constant-pose predictions), then relocalised: the same search from the
// poses of the last key frame and its most covisible ones, then against what
// each key frame saw (match_keyframe), then against the local map's points;
// the map restarts only after config.reinit_after_lost lost frames in a row.
// All of it runs in estimate() on the tracker thread with the software
// matcher, reading the map only. MU (update_map) fuses the key frame's
// unmatched features with the points of its covisible key frames
// (map_point_fusion.h) before it creates points, and sets the local map FM
// searches next (Map::local_points), so FM reads only what MU writes.
//
// estimate() is PE then PO, and PO is refined once: the map points are
// projected with the optimised pose and searched again in a small window
// (config.refine_matcher) with a software matcher (the accelerator's is busy
// with the next frame by then), and the pose is optimised again on those
// matches, kept when they give at least as many inliers. This search is timed
// as part of PO.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "slam/frame.h"
#include "slam/golden_front_end.h"
#include "slam/local_map_matcher.h"
#include "slam/map.h"
#include "slam/motion_model.h"
#include "slam/rolling_shutter.h"
#include "slam/tracker_config.h"

namespace eslam::slam {

enum class TrackState {
  kInitialised,  // started (or restarted) the map at this frame
  kTracked,      // PE + PO on the FM matches
  kRelocalised,  // PE + PO on a match against the whole map
  kLost,         // motion-model pose
};

const char* to_string(TrackState s);

struct Estimate {
  TrackState state = TrackState::kLost;
  Pose T_c_w = Pose::Identity();
  MatchSet matches;          // the matches PE/PO used (FM's or relocalisation's)
  std::vector<bool> inlier;  // per entry of matches.matches
  int inliers = 0;
  double pe_ms = 0;
  double po_ms = 0;
  std::string warning;  // set for lost frames
};

class Tracker {
 public:
  Tracker(const Camera& camera, const TrackerConfig& config);

  const Map& map() const { return map_; }
  const Camera& camera() const { return camera_; }
  const TrackerConfig& config() const { return config_; }
  // Frames committed so far.
  int frames() const { return static_cast<int>(motion_.known()); }

  // The pose prior FM of frame `index` (= frames()) must use; see above.
  std::optional<Pose> fm_prediction(int index) const;

  // Rolling-shutter rectification (rolling_shutter.h) of frame frames()'s
  // features, with the motion model's angular velocity over the last two
  // frames; call it after FM and before estimate(). Nothing moves for a
  // global-shutter camera, before two frames are known, when their stamps do
  // not increase, or at a velocity no camera turns at (more than
  // kMaxReadoutTurnRad over the readout: a jump after relocalisation).
  void rectify(Frame& frame) const;
  static constexpr double kMaxReadoutTurnRad = 0.1;

  // PE + PO (and relocalisation) of frame frames(). Reads only.
  Estimate estimate(const Frame& frame, const MatchSet& fm) const;
  // Records the frame's pose and counters; returns whether it is a key frame.
  bool commit(const Frame& frame, const Estimate& estimate);
  // MU for a frame commit() called a key frame (map updating, then local
  // bundle adjustment). Returns the elapsed ms.
  double update_map(const Frame& frame, const Estimate& estimate);

  // The pose of committed frame `index` as the map now has it: every frame is
  // held relative to its reference key frame (the last key frame at or before
  // it), so the corrections local BA made to key frames after the frame was
  // tracked carry over to it (as ORB-SLAM writes its trajectories). T_w_c.
  Pose refined_pose(int index) const;

  // After the last frame (config.final_bundle_enabled): one bundle
  // adjustment of every key frame of the map and every point they observe
  // (config.final_bundle; the map's first key frame held), so refined_pose()
  // gives each frame the whole map's correction. Key frames of maps restarted
  // before this one keep their poses. Returns what it refined (all zero when
  // off or the map has one key frame).
  LocalBundleStats adjust_whole_map();

 private:
  // keyframe_poses_ of the map's key frames from the map's (after a bundle
  // adjustment); `caller` names the step in the error when they disagree.
  void take_keyframe_poses(const char* caller);
  // PE (PnP + RANSAC with `pnp`) then PO.
  bool track_with(const Frame& frame, const MatchSet& matches, Estimate& out,
                  const PnpConfig& pnp) const;
  // The frame FM could not track, searched again with config.retry_matcher
  // from the constant-velocity and the constant-pose predictions; the better
  // (more inliers) is kept. Its search is timed as PE.
  bool retry(const Frame& frame, Estimate& out) const;
  // The search of retry() from each of `priors`; the most inliers kept.
  bool search_from(const Frame& frame, const std::vector<std::optional<Pose>>& priors,
                   Estimate& out) const;
  // PE + PO (retry_pnp) on each of n candidate match sets, matches(i) (none:
  // the candidate is skipped); the estimate with the most inliers goes to
  // `out`, with every try's PE and PO time added to out's. False, and `out`
  // kept but for the times, when none tracks.
  bool track_best(const Frame& frame, size_t n,
                  const std::function<std::optional<MatchSet>(size_t)>& matches,
                  Estimate& out) const;
  // PO on `matches` from T_c_w; false when fewer than min_tracked inliers.
  bool optimize_on(const Frame& frame, const MatchSet& matches, const Pose& T_c_w,
                   const OptimizerConfig& optimizer, Estimate& out) const;

  Camera camera_;
  TrackerConfig config_;
  // The host's matcher for the second search (match_descriptors); stateless.
  mutable GoldenFrontEnd software_matcher_{ExtractorConfig{}};
  Map map_;
  MotionModel motion_;
  int last_keyframe_ = -1;
  int lost_in_a_row_ = 0;
  bool restart_map_ = false;
  // Every key frame so far (the map's and those of maps restarted since), in
  // order: T_w_c, updated by local BA; the map's key frame j is number
  // map_keyframes_offset_ + j.
  std::vector<Pose> keyframe_poses_;
  size_t map_keyframes_offset_ = 0;
  // The last key frame and those most covisible with it (indices into
  // map_.keyframes()), set by MU: where relocalisation searches first.
  std::vector<int> relocalisation_keyframes_;
  // Per committed frame: its reference key frame (index into keyframe_poses_,
  // -1 before the first) and its pose relative to it, T_kf_c.
  std::vector<int> reference_keyframe_;
  std::vector<Pose> T_kf_c_;
  std::vector<double> timestamps_;  // per committed frame
};

}  // namespace eslam::slam
