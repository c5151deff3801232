// Golden-model extraction stage by stage, to see where the time of
// extract_features goes (docs/performance.md, golden against cv::ORB).
//   build/eslam_bench_stages [--frames N] [google benchmark flags]
// Every benchmark runs one stage over all pyramid levels of each of N real
// fr1/rpy frames (evenly spaced) and reports the mean time per frame.
// The inputs of a stage are the outputs of the stages before it, computed once
// beforehand, as extract_features computes them for the main threshold (the
// path of the frames whose strong corners fill the 1024 places); "_fallback"
// runs the two-threshold pass of the frames that do not.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "bench/bench_frames.h"
#include "common/tables.h"
#include "feature/descriptor.h"
#include "feature/extractor.h"
#include "feature/fast.h"
#include "feature/harris.h"
#include "feature/nms.h"
#include "feature/orientation.h"
#include "feature/pyramid.h"
#include "feature/smooth.h"
#include "feature/top_n.h"
#include "io/data_root.h"
#include "io/image_io.h"

namespace {

using namespace eslam;

constexpr int kLevels = tables::kPyramidLevels;
constexpr int kBorder = tables::kFeatureBorder;
constexpr int kHigh = tables::kFastThresholdDefault, kLow = tables::kFastThresholdLowDefault;

// One frame and every stage's output on it, for the main threshold alone.
struct Staged {
  GreyImage frame;
  std::vector<GreyImage> pyramid;
  std::vector<std::vector<FastCorner>> fast;  // per level
  std::vector<std::vector<Corner>> scored;    // per level, Harris scores set
  std::vector<Candidate> candidates;          // NMS survivors of all levels
  std::vector<Candidate> kept;                // the top N
  std::vector<GreyImage> smoothed;            // per level
};

std::vector<Corner> as_corners(const std::vector<FastCorner>& fast) {
  std::vector<Corner> out;
  out.reserve(fast.size());
  for (const FastCorner& p : fast) out.push_back({p.x, p.y, 0, p.strong});
  return out;
}

Staged stage(GreyImage frame) {
  Staged s;
  s.frame = std::move(frame);
  s.pyramid = build_pyramid(s.frame, kLevels);
  for (int l = 0; l < kLevels; ++l) {
    const GreyImage& img = s.pyramid[l];
    s.fast.push_back(detect_fast9_two(img, kHigh, kHigh, kBorder - 1));
    s.scored.push_back(as_corners(s.fast.back()));
    harris_scores(img, s.scored.back());
    for (const Corner& c : suppress_non_maxima(s.scored.back(), img.width, img.height, kBorder))
      s.candidates.push_back({l, c.x, c.y, c.score, c.strong});
    s.smoothed.push_back(smooth_image(img));
  }
  s.kept = select_top_n(s.candidates, tables::kMaxFeatures);
  return s;
}

std::vector<Staged>& frames() {
  static std::vector<Staged> f;
  return f;
}

// Iteration i works on frame i mod N, so the time per iteration is the mean
// time per frame.
template <typename Body>
void per_frame(benchmark::State& st, Body body) {
  size_t i = 0;
  for (auto _ : st) body(frames()[i++ % frames().size()]);
}

void register_stages() {
  const auto unit = benchmark::kMicrosecond;
  auto reg = [&](const char* name, void (*fn)(benchmark::State&)) {
    benchmark::RegisterBenchmark(name, fn)->Unit(unit);
  };
  reg("extract_features", [](benchmark::State& st) {
    const ExtractorConfig cfg;
    per_frame(st,
              [&](const Staged& s) { benchmark::DoNotOptimize(extract_features(s.frame, cfg)); });
  });
  reg("pyramid", [](benchmark::State& st) {
    per_frame(st,
              [](const Staged& s) { benchmark::DoNotOptimize(build_pyramid(s.frame, kLevels)); });
  });
  reg("fast", [](benchmark::State& st) {
    per_frame(st, [](const Staged& s) {
      for (const GreyImage& img : s.pyramid)
        benchmark::DoNotOptimize(detect_fast9_two(img, kHigh, kHigh, kBorder - 1));
    });
  });
  reg("fast_fallback", [](benchmark::State& st) {
    per_frame(st, [](const Staged& s) {
      for (const GreyImage& img : s.pyramid)
        benchmark::DoNotOptimize(detect_fast9_two(img, kLow, kHigh, kBorder - 1));
    });
  });
  reg("harris", [](benchmark::State& st) {
    std::vector<Corner> corners;
    per_frame(st, [&](const Staged& s) {
      for (int l = 0; l < kLevels; ++l) {
        corners = as_corners(s.fast[l]);
        harris_scores(s.pyramid[l], corners);
        benchmark::DoNotOptimize(corners.data());
      }
    });
  });
  reg("nms", [](benchmark::State& st) {
    per_frame(st, [](const Staged& s) {
      for (int l = 0; l < kLevels; ++l)
        benchmark::DoNotOptimize(
            suppress_non_maxima(s.scored[l], s.pyramid[l].width, s.pyramid[l].height, kBorder));
    });
  });
  reg("top_n", [](benchmark::State& st) {
    per_frame(st, [](const Staged& s) {
      benchmark::DoNotOptimize(select_top_n(s.candidates, tables::kMaxFeatures));
    });
  });
  reg("smooth", [](benchmark::State& st) {
    per_frame(st, [](const Staged& s) {
      for (const GreyImage& img : s.pyramid) benchmark::DoNotOptimize(smooth_image(img));
    });
  });
  reg("smooth_near_kept", [](benchmark::State& st) {
    per_frame(st, [](const Staged& s) {
      std::vector<std::vector<Pixel>> centres(kLevels);
      for (const Candidate& c : s.kept) centres[c.level].push_back({c.x, c.y});
      for (int l = 0; l < kLevels; ++l)
        if (!centres[l].empty())
          benchmark::DoNotOptimize(
              smooth_image_near(s.pyramid[l], centres[l], tables::kOrientRadius));
    });
  });
  reg("orientation", [](benchmark::State& st) {
    per_frame(st, [](const Staged& s) {
      for (const Candidate& c : s.kept)
        benchmark::DoNotOptimize(
            rsbrief_orientation_bin(centroid_moments(s.smoothed[c.level], c.x, c.y)));
    });
  });
  reg("rsbrief", [](benchmark::State& st) {
    per_frame(st, [](const Staged& s) {
      TestOffsets offsets[kLevels];
      for (int l = 0; l < kLevels; ++l)
        offsets[l] = test_offsets(tables::kRsBriefTests, s.smoothed[l].width);
      for (const Candidate& c : s.kept)
        benchmark::DoNotOptimize(
            rotate_descriptor(rsbrief_raw(s.smoothed[c.level], c.x, c.y, offsets[c.level]), 5));
    });
  });
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  const int frames_wanted = eslam::bench::take_frames_flag(argc, argv, 5, rest);
  const std::string seq = sequence_dir("rgbd_dataset_freiburg1_rpy");
  const std::vector<std::string> paths = eslam::bench::spaced_frames(seq, frames_wanted);
  if (paths.empty()) {
    std::cerr << "eslam_bench_stages: no frames under " << seq << "/rgb (set ESLAM_DATA)\n";
    return 1;
  }
  const int n = static_cast<int>(paths.size());
  for (const std::string& p : paths) frames().push_back(stage(load_grey_image(p)));
  register_stages();
  int rargc = static_cast<int>(rest.size());
  benchmark::Initialize(&rargc, rest.data());
  std::cout << "mean time per frame over " << n << " frames, all levels\n";
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
