// The SLAM with the verilated accelerator as its front end (`eslam run
// --backend rtl`) gives exactly the golden back end's trajectory on the first
// 30 real fr1/rpy frames, pipelined, with FM as one guided matcher run a
// frame, and reports the accelerator's cycles and register accesses.
// $ESLAM_RTL_SLAM_FRAMES sets another count (the sanitizer pass in CI uses
// fewer; docs/reliability.md). The same with the tiles (`--tiled-fm`, one
// matcher run per tile and level) on 10 frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim/rtl_accelerator.h"
#include "sim/rtl_front_end.h"
#include "slam/front_end.h"
#include "slam/runner.h"
#include "slam/tum_frame_source.h"
#include "tests/slam/slam_data.h"

namespace eslam::slam {
namespace {

size_t frame_count() {
  const char* env = std::getenv("ESLAM_RTL_SLAM_FRAMES");
  const long n = env ? std::strtol(env, nullptr, 10) : 30;
  return n >= 2 ? static_cast<size_t>(n) : 30;
}

TEST(RtlSlam, TrajectoryEqualsTheGoldenBackEndOnRealFrames) {
  ESLAM_REQUIRE_SEQUENCE(seq, test::kRpy);
  const size_t n = frame_count();
  const Camera cam = camera_for_sequence(*seq);
  const ExtractorConfig extractor;
  TumFrameSource golden_source(*seq, cam, n);
  const std::unique_ptr<FrontEnd> golden = make_front_end("golden", extractor);
  const RunResult want = run_slam(golden_source, *golden, cam, TrackerConfig{}, RunOptions{});

  sim::RtlOptions options;
  options.stall = 0.1;
  sim::RtlFrontEnd rtl(extractor, options);
  TumFrameSource rtl_source(*seq, cam, n);
  const RunResult got = run_slam(rtl_source, rtl, cam, TrackerConfig{}, RunOptions{});

  ASSERT_EQ(got.frames.size(), n);
  ASSERT_EQ(want.frames.size(), n);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_EQ(got.frames[i].state, want.frames[i].state) << "frame " << i;
    EXPECT_EQ(got.frames[i].keyframe, want.frames[i].keyframe) << "frame " << i;
    EXPECT_EQ(got.frames[i].inliers, want.frames[i].inliers) << "frame " << i;
    EXPECT_TRUE(got.frames[i].T_w_c.matrix() == want.frames[i].T_w_c.matrix())
        << "frame " << i << ": poses differ";
  }
  const CycleTotals cycles = rtl.cycle_totals();
  EXPECT_EQ(cycles.fe_calls, n);
  // A 640x480 frame is about 771,000 pixel beats at 1 pixel a clock, a
  // lane count's share of that at 2 or 4 (the configuration verilated).
  const uint64_t lanes = sim::RtlAccelerator::kExtractLanes;
  EXPECT_GT(cycles.fe_cycles / cycles.fe_calls, 700'000u / lanes);
  EXPECT_LT(cycles.fe_cycles / cycles.fe_calls, 900'000u / lanes);
  // The first frame has no map; from the second on FM is one run a frame,
  // after MU, never redone (the refine search after PO is software).
  EXPECT_EQ(cycles.fm_calls, n - 1);
  EXPECT_GT(cycles.register_accesses, 0u);
  EXPECT_LT(cycles.register_accesses / n, 200u) << "a frame's runs take tens of register accesses";
  std::printf("guided FM: %llu runs for %zu frames, %llu cycles a run, %llu register accesses "
              "and %llu status polls a frame\n",
              static_cast<unsigned long long>(cycles.fm_calls), n,
              static_cast<unsigned long long>(cycles.fm_cycles / std::max<uint64_t>(1, cycles.fm_calls)),
              static_cast<unsigned long long>(cycles.register_accesses / n),
              static_cast<unsigned long long>(cycles.status_polls / n));
}

TEST(RtlSlam, TiledFmTrajectoryEqualsTheGoldenBackEnd) {
  ESLAM_REQUIRE_SEQUENCE(seq, test::kRpy);
  const size_t n = std::min<size_t>(frame_count(), 10);
  const Camera cam = camera_for_sequence(*seq);
  const ExtractorConfig extractor;
  TrackerConfig config;
  use_tiled_fm(config);
  TumFrameSource golden_source(*seq, cam, n);
  const std::unique_ptr<FrontEnd> golden = make_front_end("golden", extractor);
  const RunResult want = run_slam(golden_source, *golden, cam, config, RunOptions{});

  sim::RtlFrontEnd rtl(extractor, sim::RtlOptions{});
  TumFrameSource rtl_source(*seq, cam, n);
  const RunResult got = run_slam(rtl_source, rtl, cam, config, RunOptions{});
  ASSERT_EQ(got.frames.size(), n);
  ASSERT_EQ(want.frames.size(), n);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_EQ(got.frames[i].inliers, want.frames[i].inliers) << "frame " << i;
    EXPECT_TRUE(got.frames[i].T_w_c.matrix() == want.frames[i].T_w_c.matrix())
        << "frame " << i << ": poses differ";
  }
  const CycleTotals cycles = rtl.cycle_totals();
  EXPECT_EQ(cycles.fe_calls, n);
  EXPECT_GT(cycles.fm_calls, 20 * (n - 1)) << "one matcher run per tile and level";
}

}  // namespace
}  // namespace eslam::slam
