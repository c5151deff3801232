// FM: matches a frame's features to map points with the front end's matcher.
//
// With a predicted pose, MatcherConfig::guided and a front end whose features
// lie on the accelerator's pyramid (FrontEnd::guided), FM is one guided
// matching run (docs/spec.md 9.1): each feature against the visible points
// (MATCH_CACHE_SIZE of them, the most often found first) predicted within
// window_px * 1.2^level of it, at their distorted projections, then the
// acceptance below. Otherwise (OpenCV's ORB, or `eslam run --tiled-fm`) the
// map points are projected into the predicted view and the image is cut into
// square tiles; the features of one tile and one
// pyramid level are matched (one FrontEnd::match call) against the points
// projecting within that level's window (window_px * 1.2^level) of the tile,
// so every query only competes with points near it and the
// best/second-best ratio is a local one. A match is accepted when
//   best_distance <= max_distance,
//   best_distance < ratio * second_distance (a lone candidate passes),
//   the point's projection lies within window_px * 1.2^level of the feature,
// and, when two features claim one point, only the closer (then the lower
// feature index) keeps it. Without a prediction every feature is matched
// against the whole map in one call (relocalisation). With a prediction, only
// the map's local points are projected when MU has set them
// (Map::local_points: the points of the key frames covisible with the last).
//
// A pure function of (frame, map, prediction): it writes nothing. Guided FM
// reads the points' counters too (which PO's commit changes), so the runner
// calls it only where nothing else runs on the map (runner.h).
#pragma once

#include <optional>
#include <vector>

#include "camera/camera.h"
#include "slam/frame.h"
#include "slam/front_end.h"
#include "slam/map.h"

namespace eslam::slam {

struct MatcherConfig {
  int max_distance = 64;  // of 256 bits
  double ratio = 0.8;     // best < ratio * second
  // Search radius around the prediction, level-0 pixels: 35 since FM follows
  // MU with the newest prior (40 before; docs/accuracy.md).
  double window_px = 35;
  int tile_px = 80;       // tile side
  // One guided matching run instead of the tiles (docs/spec.md 9.1; `eslam
  // run --tiled-fm` turns it off): MATCH_CACHE_SIZE points searched, the most
  // often found first. Front ends without the accelerator's pyramid
  // (FrontEnd::guided) use the tiles either way.
  bool guided = true;
};

struct FeatureMatch {
  int feature = 0;  // index into Frame::features
  int point = 0;    // index into Map::points()
  int distance = 0;
};

struct MatchSet {
  uint64_t map_version = 0;
  std::vector<FeatureMatch> matches;  // by feature index
  std::vector<int> visible_points;    // points that projected into the view
};

MatchSet match_local_map(const Frame& frame, const Map& map, const std::optional<Pose>& T_c_w_pred,
                         const Camera& camera, const MatcherConfig& config, FrontEnd& front_end);

// Every feature against the whole map with the software matcher
// (match_descriptors, the hardware's semantics): relocalisation runs on the
// tracker thread, where the front end's matcher may be busy with the next frame.
MatchSet match_whole_map(const Frame& frame, const Map& map, const MatcherConfig& config);

// The same against the points `candidates` (indices into map.points()) only:
// relocalisation against the local map of the last key frame. With
// cross_check, a match stays only when the feature is also the nearest of
// the frame's features to its point (mutual nearest neighbours).
MatchSet match_points(const Frame& frame, const Map& map, const std::vector<int>& candidates,
                      const MatcherConfig& config, bool cross_check = false);

// Every feature against the looks key frame `keyframe` had of its points
// (Observation::descriptor; points no longer in the map left out), the same
// acceptance, mutual nearest neighbours only: relocalisation against one key
// frame, as ORB-SLAM's (with brute force instead of its vocabulary).
MatchSet match_keyframe(const Frame& frame, const Map& map, size_t keyframe,
                        const MatcherConfig& config);

}  // namespace eslam::slam
