// Writes a synthetic RGB-D sequence in the TUM layout, as the real sequences
// under ../shared/data/tum are (their SOURCES.md):
//   DIR/rgb/<stamp>.png     640x480 8-bit, 3 channels (grey in each)
//   DIR/depth/<stamp>.png   16-bit, round(depth_m * 5000), 0 = no reading
//   DIR/rgb.txt, DIR/depth.txt      3 '#' lines, then "stamp rgb/<stamp>.png"
//   DIR/groundtruth.txt     3 '#' lines, then "stamp tx ty tz qx qy qz qw" (T_w_c)
//   DIR/associations.txt    "stamp rgb/<stamp>.png stamp depth/<stamp>.png"
//   DIR/settings.yaml       ORB-SLAM-style camera (camera/camera.h reads it):
//                           freiburg1 intrinsics, no distortion, DepthMapFactor 5000
// Frame k has the stamp 1000000000 + k / fps s (6 decimals) for RGB, depth and
// ground truth alike. The output is byte-identical for equal options.
#pragma once

#include <cstdint>
#include <string>

namespace eslam::synth {

struct SequenceOptions {
  int frames = 120;
  uint64_t seed = 1;
  double fps = 30;
};

struct SequenceSummary {
  int frames = 0;
  int boxes = 0;
  double min_depth_m = 0, median_depth_m = 0, max_depth_m = 0;  // over all valid pixels
  double path_length_m = 0;
};

// "1000000000.033333" for k = 1 at 30 fps: whole microseconds, rounded.
std::string frame_stamp(int k, double fps);

// Creates DIR (and DIR/rgb, DIR/depth) as needed and writes every file. Throws
// std::runtime_error naming the file when a folder cannot be made or a file
// cannot be written, and for frames < 1 or fps <= 0.
SequenceSummary write_sequence(const std::string& dir, const SequenceOptions& options);

}  // namespace eslam::synth
