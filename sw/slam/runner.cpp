#include "slam/runner.h"

#include <cstdio>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "slam/frame_prefetcher.h"
#include "slam/stopwatch.h"

namespace eslam::slam {
namespace {

// Decoded frames the prefetcher may hold (about 1.5 MB each at 640 x 480):
// enough to run ahead through a key frame's MU, when FE/FM wait.
constexpr size_t kPrefetchDepth = 4;

// FE of one frame (its loading timed apart). frame.index counts the frames
// the tracker has seen; `index` is the frame's in the source (more once bad
// frames were skipped).
struct Prepared {
  Frame frame;
  int index = 0;
  double load_ms = 0;
  double fe_ms = 0;
  std::string input_warning;  // something wrong with the frame's files
};

Prepared prepare(const LoadedFrame& loaded, size_t index, int tracker_index, FrontEnd& front_end,
                 const Camera& camera, const TrackerConfig& config) {
  Prepared p;
  const SlamInput& in = loaded.in;
  p.index = static_cast<int>(index);
  p.load_ms = loaded.load_ms;
  if (in.depth_m.empty() || cv::countNonZero(in.depth_m) == 0)
    p.input_warning = "no depth reading in the whole depth image: the frame adds no map points";
  Stopwatch fe;
  std::vector<Feature> features = front_end.extract(in.grey);
  p.frame =
      make_frame(tracker_index, in.timestamp, in.timestamp_text, std::move(features),
                 front_end, camera, in.depth_m, config.min_depth_m, config.max_depth_m);
  p.fe_ms = fe.ms();
  return p;
}

struct Matched {
  MatchSet matches;
  double fm_ms = 0;
};

Matched feature_matching(const Frame& frame, const Map& map, const std::optional<Pose>& prior,
                         const Camera& camera, const TrackerConfig& config, FrontEnd& front_end) {
  Stopwatch fm;
  Matched m;
  m.matches = match_local_map(frame, map, prior, camera, config.matcher, front_end);
  m.fm_ms = fm.ms();
  return m;
}

// PE, PO and the key-frame decision of the frame FM has matched.
struct Tracked {
  FrameResult result;
  Estimate estimate;
};

// The frame's rolling-shutter rectification (Tracker::rectify: its uv move,
// after FM, which matches raw pixels), then PE, PO and the key-frame decision.
// `last_stamp`: the time stamp of the frame before (none for the first),
// `last_dt` the interval before it (0: not known yet).
Tracked track_frame(Tracker& tracker, Prepared& p, const Matched& m,
                    std::optional<double>& last_stamp, double& last_dt) {
  Tracked t;
  tracker.rectify(p.frame);
  t.estimate = tracker.estimate(p.frame, m.matches);
  const Estimate& e = t.estimate;
  FrameResult& r = t.result;
  r.keyframe = tracker.commit(p.frame, e);
  r.index = p.index;
  r.timestamp = p.frame.timestamp;
  r.timestamp_text = p.frame.timestamp_text;
  r.T_w_c = e.T_c_w.inverse();
  r.state = e.state;
  r.features = static_cast<int>(p.frame.size());
  r.matches = static_cast<int>(e.matches.matches.size());
  r.inliers = e.inliers;
  r.ms[kFe] = p.fe_ms;
  r.ms[kFm] = m.fm_ms;
  r.ms[kPe] = e.pe_ms;
  r.ms[kPo] = e.po_ms;
  r.load_ms = p.load_ms;
  std::vector<std::string> warnings;
  if (last_stamp && p.frame.timestamp <= *last_stamp) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "time stamp %.6f is not after the previous frame's %.6f (duplicated or out of "
                  "order); tracked as the next frame",
                  p.frame.timestamp, *last_stamp);
    warnings.push_back(buf);
  }
  // A gap: frames missing from the sequence (tracked from the motion model's
  // prior as any other frame, with a wider change to find).
  if (last_stamp && last_dt > 0 && p.frame.timestamp - *last_stamp > 2.5 * last_dt) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "a gap of %.3f s after the previous frame, %.1f times the interval before it "
                  "(frames missing?)",
                  p.frame.timestamp - *last_stamp, (p.frame.timestamp - *last_stamp) / last_dt);
    warnings.push_back(buf);
  }
  // The newest stamp so far: after an out-of-order frame, the next in-order
  // one is measured from the frames before it, not from the stray stamp.
  if (last_stamp && p.frame.timestamp > *last_stamp) last_dt = p.frame.timestamp - *last_stamp;
  if (!last_stamp || p.frame.timestamp > *last_stamp) last_stamp = p.frame.timestamp;
  if (!p.input_warning.empty()) warnings.push_back(p.input_warning);
  const std::string prefix =
      "frame " + std::to_string(p.index) + " (" + p.frame.timestamp_text + "): ";
  for (std::string& w : warnings) w = prefix + w;
  if (!e.warning.empty()) {
    // The tracker names the frame by its own count (frames skipped before it
    // not counted); the user knows it by the source's, as the warnings above.
    const std::string own =
        "frame " + std::to_string(p.frame.index) + " (" + p.frame.timestamp_text + "): ";
    warnings.push_back(e.warning.compare(0, own.size(), own) == 0
                           ? prefix + e.warning.substr(own.size())
                           : e.warning);
  }
  for (size_t i = 0; i < warnings.size(); ++i) r.warning += (i ? "; " : "") + warnings[i];
  return t;
}

// MU on key frames; then the map size for the record.
void map_update(Tracker& tracker, const Prepared& p, Tracked& t) {
  if (t.result.keyframe) t.result.ms[kMu] = tracker.update_map(p.frame, t.estimate);
  t.result.map_points = static_cast<int>(tracker.map().points().size());
}

// The final bundle adjustment of the whole map (Tracker::adjust_whole_map),
// then every frame's pose from its reference key frame as it left it (the
// tracker's frame i is out.frames[i]).
void finish(Tracker& tracker, RunResult& out) {
  const Stopwatch ba;
  out.final_bundle = tracker.adjust_whole_map();
  out.final_bundle_ms = ba.ms();
  for (size_t i = 0; i < out.frames.size(); ++i)
    out.frames[i].T_w_c = tracker.refined_pose(static_cast<int>(i));
}

// A frame loaded with bad files, and its index in the source.
struct BadFrame {
  size_t index = 0;
  LoadedFrame loaded;
};

// "frame N (stamp): " or "frame N: " when the stamp is not known.
std::string frame_prefix(size_t index, const std::string& stamp) {
  return "frame " + std::to_string(index) + (stamp.empty() ? "" : " (" + stamp + ")") + ": ";
}

}  // namespace

const char* stage_name(int stage) {
  static const char* const kNames[kStages] = {"FE", "FM", "PE", "PO", "MU"};
  return stage >= 0 && stage < kStages ? kNames[stage] : "?";
}

RunResult run_slam(FrameSource& source, FrontEnd& front_end, const Camera& camera,
                   const TrackerConfig& config, const RunOptions& options) {
  Tracker tracker(camera, config);
  RunResult out;
  const size_t n = source.size();
  out.frames.reserve(n);
  Stopwatch wall;
  std::optional<double> last_stamp;
  double last_dt = 0;
  size_t done = 0;  // frames reported, skipped ones included
  const auto report = [&](FrameResult r) {
    out.frames.push_back(std::move(r));
    ++done;
    if (options.on_frame) options.on_frame(out.frames.back(), done, n);
  };
  // Bad frames, in order: each skipped, or with `strict` the end of the run
  // (then false).
  const auto skip = [&](std::vector<BadFrame>& bad) {
    for (BadFrame& b : bad) {
      const std::string prefix = frame_prefix(b.index, b.loaded.in.timestamp_text);
      if (options.strict) {
        out.stopped = prefix + b.loaded.bad;
        return false;
      }
      FrameResult r;
      r.index = static_cast<int>(b.index);
      r.timestamp_text = b.loaded.in.timestamp_text;
      r.load_ms = b.loaded.load_ms;
      r.skipped = true;
      r.warning = prefix + "skipped, no pose: " + b.loaded.bad;
      out.skipped.push_back(std::move(r));
      ++done;
      if (options.on_frame) options.on_frame(out.skipped.back(), done, n);
    }
    bad.clear();
    return true;
  };

  if (!options.pipeline) {
    std::vector<BadFrame> bad;
    for (size_t k = 0; k < n; ++k) {
      LoadedFrame loaded = load_frame(source, k);
      if (!loaded.bad.empty()) {
        bad.push_back({k, std::move(loaded)});
        if (!skip(bad)) break;
        continue;
      }
      const int t = tracker.frames();
      Prepared p = prepare(loaded, k, t, front_end, camera, config);
      const Matched m = feature_matching(p.frame, tracker.map(), tracker.fm_prediction(t), camera,
                                         config, front_end);
      Tracked tracked = track_frame(tracker, p, m, last_stamp, last_dt);
      map_update(tracker, p, tracked);
      report(std::move(tracked.result));
    }
    finish(tracker, out);
    out.wall_s = wall.ms() / 1000.0;
    return out;
  }

  if (n == 0) return out;
  // Frames decoded on a thread of their own, a few ahead (frame_prefetcher.h).
  FramePrefetcher frames(source, kPrefetchDepth);
  // FE of the next frame with usable files, its images then handed back to
  // the prefetcher; the bad frames before it go to `bad` (and with `strict`
  // the first of them ends the search). None when no such frame is left.
  const auto prepare_next = [&](int tracker_index, std::vector<BadFrame>& bad) {
    std::optional<Prepared> p;
    while (frames.taken() < n) {
      const size_t index = frames.taken();
      LoadedFrame loaded = frames.next();
      if (!loaded.bad.empty()) {
        bad.push_back({index, std::move(loaded)});
        if (options.strict) break;
        continue;
      }
      p = prepare(loaded, index, tracker_index, front_end, camera, config);
      frames.recycle(std::move(loaded.in));
      break;
    }
    return p;
  };
  struct Next {
    std::optional<Prepared> prepared;
    std::vector<BadFrame> bad;  // skipped on the way to it
  };
  Next first;
  first.prepared = prepare_next(0, first.bad);
  if (!skip(first.bad) || !first.prepared) {
    finish(tracker, out);
    out.wall_s = wall.ms() / 1000.0;
    return out;
  }
  Prepared current = std::move(*first.prepared);
  while (true) {
    const int t = tracker.frames();  // current's
    // FM of this frame on the map MU has left, before FE of the next starts:
    // the front end runs one call at a time.
    const Matched current_fm = feature_matching(current.frame, tracker.map(),
                                                tracker.fm_prediction(t), camera, config,
                                                front_end);
    // FE of the next frame beside PE, PO and MU of this one. Only one worker
    // at a time takes frames from the prefetcher.
    std::future<Next> next;
    if (frames.taken() < n) {
      next = std::async(std::launch::async, [&, t]() {
        Next x;
        x.prepared = prepare_next(t + 1, x.bad);
        return x;
      });
    }
    Tracked tracked;
    try {
      tracked = track_frame(tracker, current, current_fm, last_stamp, last_dt);
      map_update(tracker, current, tracked);
    } catch (...) {
      if (next.valid()) next.wait();  // never leave the worker on a dying tracker
      throw;
    }
    std::optional<Next> got;
    if (next.valid()) got = next.get();
    report(std::move(tracked.result));
    if (!got || !skip(got->bad) || !got->prepared) break;
    current = std::move(*got->prepared);
  }
  finish(tracker, out);
  out.wall_s = wall.ms() / 1000.0;
  return out;
}

std::vector<StampedPose> trajectory_of(const RunResult& run) {
  std::vector<StampedPose> out;
  out.reserve(run.frames.size());
  for (const FrameResult& f : run.frames) {
    StampedPose p;
    p.timestamp = f.timestamp;
    p.timestamp_text = f.timestamp_text;
    p.t = f.T_w_c.translation();
    p.q = Eigen::Quaterniond(f.T_w_c.rotation()).normalized();
    out.push_back(p);
  }
  return out;
}

StageSummary summarize(const std::vector<FrameResult>& frames, bool keyframes) {
  StageSummary s;
  for (const FrameResult& f : frames) {
    if (f.keyframe != keyframes) continue;
    ++s.frames;
    for (int i = 0; i < kStages; ++i) s.ms[i] += f.ms[i];
  }
  if (s.frames > 0)
    for (double& v : s.ms) v /= s.frames;
  return s;
}

}  // namespace eslam::slam
