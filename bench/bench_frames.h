// What both benchmarks (bench_extract.cpp, bench_stages.cpp) take from the
// command line and the data: the --frames N flag, and N evenly spaced frames
// of a TUM sequence under $ESLAM_DATA.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace eslam::bench {

// The value of --frames (else `fallback`); `rest` gets argv without it, for
// benchmark::Initialize.
inline int take_frames_flag(int argc, char** argv, int fallback, std::vector<char*>& rest) {
  int frames = fallback;
  rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--frames" && i + 1 < argc) {
      frames = std::atoi(argv[++i]);
    } else {
      rest.push_back(argv[i]);
    }
  }
  return frames;
}

// The paths of `wanted` (at least 1) frames spread evenly over seq_dir/rgb,
// the first included; empty when there are none.
inline std::vector<std::string> spaced_frames(const std::string& seq_dir, int wanted) {
  std::vector<std::string> all;
  cv::glob(seq_dir + "/rgb/*.png", all, false);
  std::sort(all.begin(), all.end());
  std::vector<std::string> out;
  if (all.empty()) return out;
  const int n = std::max(1, std::min<int>(wanted, static_cast<int>(all.size())));
  for (int i = 0; i < n; ++i) out.push_back(all[static_cast<size_t>(i) * all.size() / n]);
  return out;
}

}  // namespace eslam::bench
