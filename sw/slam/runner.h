// The runner: feeds frames through FE -> FM -> PE -> PO (-> MU on key frames)
// and times every stage. With `pipeline` it follows the paper's Fig. 7 for
// key frames, for every frame: while this thread does PE, PO and MU of frame
// k, a second thread runs FE of frame k + 1; FM of k + 1 waits for MU, with
// the prior from the poses of frames <= k (Tracker::fm_prediction). So FM is
// one accelerator run a frame, never redone, and both orders give identical
// trajectories (tracker.h has the argument). The paper's normal frames run FM
// beside PE and PO too; here that would match against a prior one frame
// older and be redone after every key frame (docs/accuracy.md, one FM run a
// frame).
// The frames' files are decoded on a third thread, a few frames ahead
// (frame_prefetcher.h); without the pipeline everything runs on this thread.
//
// A frame whose files are bad (FrameSource::load threw BadFrameError) is
// skipped in either order: it gets no pose, and the tracker sees the next
// frame as the one after the last tracked, as if the frame were not in the
// sequence (a FrameResult with `skipped`, in RunResult::skipped). With
// RunOptions::strict the run ends before it instead (RunResult::stopped).
// Any other exception stops the run and passes to the caller.
#pragma once

#include <cstddef>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "common/image.h"
#include "eval/trajectory.h"
#include "slam/frame_source.h"
#include "slam/front_end.h"
#include "slam/tracker.h"
#include "slam/tracker_config.h"

namespace eslam::slam {

enum Stage { kFe = 0, kFm, kPe, kPo, kMu, kStages };
const char* stage_name(int stage);

struct FrameResult {
  int index = 0;  // in the source (FrameSource::load), skipped frames counted
  double timestamp = 0;
  std::string timestamp_text;
  // In RunOptions::on_frame, the pose as tracked; in RunResult, the pose
  // with the later corrections of local BA and of the final bundle
  // adjustment (Tracker::refined_pose).
  Pose T_w_c = Pose::Identity();
  TrackState state = TrackState::kLost;
  bool keyframe = false;
  int features = 0;
  int matches = 0;
  int inliers = 0;
  int map_points = 0;  // after this frame
  double ms[kStages] = {0, 0, 0, 0, 0};
  double load_ms = 0;
  std::string warning;
  // Its files could not be used (the warning says why, naming the file): no
  // pose, and only index, timestamp_text, load_ms and warning are set.
  bool skipped = false;
};

struct RunOptions {
  bool pipeline = true;
  // Stop at the first bad frame (RunResult::stopped) instead of skipping it.
  bool strict = false;
  // Called on the calling thread after every frame, skipped ones included,
  // in the source's order (progress, warnings); `done` counts both.
  std::function<void(const FrameResult&, size_t done, size_t total)> on_frame;
};

struct RunResult {
  std::vector<FrameResult> frames;   // the frames with a pose, in order
  std::vector<FrameResult> skipped;  // the bad frames skipped, in order
  // With RunOptions::strict, the bad frame the run stopped at ("frame N
  // (stamp): " and why, naming the file); `frames` are those before it.
  // Empty when the run went through.
  std::string stopped;
  // The bundle adjustment of the whole map after the last frame
  // (Tracker::adjust_whole_map; zeros when TrackerConfig turns it off), and
  // its time, which wall_s includes.
  LocalBundleStats final_bundle;
  double final_bundle_ms = 0;
  double wall_s = 0;
};

RunResult run_slam(FrameSource& source, FrontEnd& front_end, const Camera& camera,
                   const TrackerConfig& config, const RunOptions& options);

// The run's trajectory as TUM poses (T_w_c, one per frame with a pose, in
// order: skipped frames have none).
std::vector<StampedPose> trajectory_of(const RunResult& run);

// Mean milliseconds per stage and the frame count, for normal or key frames.
struct StageSummary {
  int frames = 0;
  double ms[kStages] = {0, 0, 0, 0, 0};
};
StageSummary summarize(const std::vector<FrameResult>& frames, bool keyframes);

}  // namespace eslam::slam
