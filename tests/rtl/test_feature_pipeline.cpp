// eslam_feature_pipeline (one pyramid level, pixels in, feature records out)
// against level_features (sw/feature/extractor.h): every record, in order,
// bit for bit, on synthetic and real level images (down to the level 3 of
// small legal images, which must give records), under random input gaps and
// output stalls.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "Veslam_feature_pipeline.h"
#include "feature/extractor.h"
#include "feature/pyramid.h"
#include "io/image_io.h"
#include "io/records.h"
#include "sim/sim_ctrl.h"
#include "support/images.h"
#include "support/tum_data.h"
#define ESLAM_LANES_DEFAULT 1  // the pipeline's default
#include "tests/rtl/lanes.h"

namespace {

using eslam::Feature;


std::string show(const Feature& f) {
  return "level " + std::to_string(f.level) + " (" + std::to_string(f.x) + ", " +
         std::to_string(f.y) + ") score " + std::to_string(f.score) + " strong " +
         std::to_string(f.strong) + " bin " + std::to_string(f.orientation);
}

struct FrameResult {
  uint64_t cycles;  // start to frame_done
  size_t records;   // records compared with the model
  uint64_t drain;   // last pixel handshake to frame_done
};

// Runs one frame. start_i comes after `idle` cycles with no input; with 0 it
// comes in the first cycle frame_done_o of the previous frame is high.
FrameResult run_frame(eslam::sim::SimCtrl<Veslam_feature_pipeline>& sim,
                      const eslam::GreyImage& img, int level, const eslam::ExtractorConfig& cfg,
                      uint32_t seed, double p_valid, double p_ready, int idle = 0) {
  auto& top = sim.top();
  const std::vector<Feature> want = eslam::level_features(img, level, cfg);
  std::mt19937 rng(seed);
  std::bernoulli_distribution valid_coin(p_valid), ready_coin(p_ready);
  top.in_valid_i = 0;
  top.out_ready_i = 0;
  top.start_i = 0;
  for (int i = 0; i < idle; ++i) sim.tick();
  top.width_i = static_cast<uint16_t>(img.width);
  top.height_i = static_cast<uint16_t>(img.height);
  top.level_i = static_cast<uint8_t>(level);
  top.thresh_hi_i = static_cast<uint8_t>(cfg.fast_threshold);
  top.thresh_lo_i = static_cast<uint8_t>(cfg.fast_threshold_low);
  top.in_valid_i = 0;
  top.out_ready_i = 0;
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  const uint64_t t0 = sim.cycle();
  // A row is ceil(W / kLanes) beats; lane k of beat b is column b * kLanes + k,
  // and the lanes past the row's end carry garbage.
  const size_t beats = eslam::test::row_beats(img.width) * static_cast<size_t>(img.height);
  std::uniform_int_distribution<int> garbage(0, 255);
  size_t next = 0, got = 0;
  uint64_t last_pixel = t0;
  int mismatches = 0;
  bool have = false;
  uint32_t data = 0;
  const uint64_t limit = t0 + 40 * img.pixels.size() + 100000;
  while (!(top.frame_done_o && next == beats)) {
    if (!have && next < beats && valid_coin(rng)) {
      have = true;
      data = eslam::test::image_beat(img, next, [&](size_t, int) { return garbage(rng); });
    }
    top.in_valid_i = have;
    if (have) top.in_data_i = data;
    top.out_ready_i = ready_coin(rng);
    top.eval();
    if (top.out_valid_o && top.out_ready_i) {
      eslam::FeatureRecord rec{};
      for (int i = 0; i < 48; ++i) rec[i] = static_cast<uint8_t>(top.out_rec_o[i / 4] >> (8 * (i % 4)));
      const Feature f = eslam::unpack_feature(rec);
      if (got >= want.size()) {
        if (++mismatches <= 5) ADD_FAILURE() << "extra record " << show(f) << ", seed " << seed;
      } else if (!(f == want[got])) {
        if (++mismatches <= 5)
          ADD_FAILURE() << "record " << got << ": rtl " << show(f) << ", model " << show(want[got])
                        << (f.descriptor != want[got].descriptor ? " (descriptor differs)" : "")
                        << ", seed " << seed;
      }
      ++got;
    }
    if (top.in_valid_i && top.in_ready_o) {
      have = false;
      ++next;
      last_pixel = sim.cycle();
    }
    sim.tick();
    if (sim.cycle() > limit) {
      ADD_FAILURE() << "hang: " << next << " of " << beats << " beats in, " << got
                    << " records out, seed " << seed;
      break;
    }
  }
  // No pixel beyond the frame: frame_done_o may come with the last handshake.
  top.in_valid_i = 0;
  EXPECT_EQ(got, want.size()) << img.width << "x" << img.height << ", seed " << seed;
  std::cout << img.width << "x" << img.height << " level " << level << ": " << got
            << " records, frame_done " << sim.cycle() - last_pixel
            << " cycles after the last pixel\n";
  EXPECT_EQ(mismatches, 0) << img.width << "x" << img.height << ", seed " << seed;
  return {sim.cycle() - t0, got, sim.cycle() - last_pixel};
}

// Noise with bright squares: many corners, ties at saturated edges.
eslam::GreyImage blocks(int w, int h, uint64_t seed) {
  eslam::GreyImage img = eslam::test::noise_image(w, h, seed, 60, 120);
  for (int k = 0; k < w * h / 400; ++k) {
    const int x0 = static_cast<int>((seed * 7919 + k * 104729) % (w - 8));
    const int y0 = static_cast<int>((seed * 31 + k * 7177) % (h - 8));
    for (int y = y0; y < y0 + 6; ++y)
      for (int x = x0; x < x0 + 6; ++x) img.at(x, y) = 255;
  }
  return img;
}

TEST(FeaturePipelineRtl, SyntheticLevels) {
  eslam::sim::SimCtrl<Veslam_feature_pipeline> sim;
  sim.reset();
  const eslam::ExtractorConfig cfg;
  run_frame(sim, blocks(96, 72, 1), 0, cfg, 1, 1.0, 1.0);
  run_frame(sim, blocks(80, 64, 2), 2, cfg, 2, 0.7, 0.6);
  const eslam::GreyImage flat(64, 64, 128);
  EXPECT_EQ(run_frame(sim, flat, 1, cfg, 3, 1.0, 1.0).records, 0u);
}

TEST(FeaturePipelineRtl, SmallLevels) {
  // Level 3 of small legal images: 96x96 gives 56x56 (an 18x18 feature area),
  // 96x72 gives 56x42 (18x4). Both must give records, all equal to the model's.
  eslam::sim::SimCtrl<Veslam_feature_pipeline> sim;
  sim.reset();
  const eslam::ExtractorConfig cfg;
  for (const auto& [w, h, seed] : {std::tuple{96, 96, 5u}, std::tuple{96, 72, 6u}}) {
    const auto pyramid = eslam::build_pyramid(blocks(w, h, seed), 4);
    const FrameResult r = run_frame(sim, pyramid[3], 3, cfg, seed, 0.8, 0.7);
    EXPECT_GT(r.records, 0u) << "level 3 of " << w << "x" << h << " compared no record";
  }
  // The smallest legal image, 64x64, has a 37x37 level 3 whose feature area
  // (19 <= x < 37 - 19) is empty: no record may come out.
  const auto smallest = eslam::build_pyramid(blocks(64, 64, 4), 4);
  ASSERT_EQ(smallest[3].width, 37);
  ASSERT_EQ(smallest[3].height, 37);
  EXPECT_EQ(run_frame(sim, smallest[3], 3, cfg, 4, 1.0, 1.0).records, 0u);
}

// A fresh model: a level-0 frame blocks(64, height, seed), and right after it
// level 3 of blocks(96, 96, 5), which must give records.
void expect_records_right_after_a_frame_of_height(int height, uint32_t seed) {
  eslam::sim::SimCtrl<Veslam_feature_pipeline> sim;
  sim.reset();
  const eslam::ExtractorConfig cfg;
  run_frame(sim, blocks(64, height, seed), 0, cfg, seed, 1.0, 1.0);
  const auto pyramid = eslam::build_pyramid(blocks(96, 96, 5), 4);
  EXPECT_GT(run_frame(sim, pyramid[3], 3, cfg, 5, 1.0, 1.0).records, 0u);
}

// Frames of height 37 and 38 (sub-image at most 30 rows: no descriptor
// window) once raised frame_done_o with the last pixel, while the frame's last
// keys were still in the Image Cache and the detect pipeline; a start_i within
// about 7 cycles let them into the next frame (records shifted by +6 in x, or
// a hang). frame_done_o now waits for the frame's last NMS result, so the next
// frame may start in the same cycle. The next frame must give records: that is
// what shows the leak.
TEST(FeaturePipelineRtl, StartRightAfterAFrameOfHeight37) {
  expect_records_right_after_a_frame_of_height(37, 4);
}

TEST(FeaturePipelineRtl, StartRightAfterAFrameOfHeight38) {
  expect_records_right_after_a_frame_of_height(38, 7);
}

// Back to back at the smallest heights (and widths), 0 and 1 idle cycles
// between frames, at full rate and under input gaps and output stalls: every
// frame bit for bit as the model, and a frame with records after each one.
TEST(FeaturePipelineRtl, BackToBackSmallestHeights) {
  const eslam::ExtractorConfig cfg;
  const auto pyramid = eslam::build_pyramid(blocks(96, 96, 5), 4);  // level 3: 56x56
  const eslam::GreyImage& with_records = pyramid[3];
  ASSERT_GT(eslam::level_features(with_records, 3, cfg).size(), 0u);
  const std::vector<std::pair<int, int>> sizes{{37, 37}, {37, 38}, {64, 37}, {41, 38},
                                               {37, 39}, {64, 39}, {40, 40}};
  for (const int idle : {0, 1}) {
    for (const double rate : {1.0, 0.7}) {
      eslam::sim::SimCtrl<Veslam_feature_pipeline> sim;
      sim.reset();
      uint32_t seed = 20 + static_cast<uint32_t>(idle) * 100 + (rate < 1.0 ? 50u : 0u);
      for (const auto& [w, h] : sizes) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + ", idle " +
                     std::to_string(idle) + (rate < 1.0 ? ", gaps and stalls" : ", full rate"));
        const FrameResult small =
            run_frame(sim, blocks(w, h, seed), 0, cfg, seed, rate, rate, idle);
        if (rate == 1.0) {
          // With no stall, frame_done_o waits for the last NMS result (H <= 38:
          // 20 cycles, 19 before the Harris squares moved into DSP48E1s (14
          // stages instead of 13), 12 before the Harris score took 13 stages
          // instead of 6; it once came after 1), else for the last descriptor
          // window (27 cycles: 14 before the 7 Harris and 3 moments stages
          // were added, 24 before the moments took eslam_moments_lanes' 8
          // stages instead of 6, 26 before the squares' stage) and the records
          // of the last feature row still leaving (up to 9 more: the record
          // FIFO takes 3 cycles, the orientation bin 5).
          if (h <= 38) {
            EXPECT_EQ(small.drain, 20u);
          } else {
            EXPECT_GE(small.drain, 27u);
            EXPECT_LE(small.drain, 36u);
          }
        }
        ++seed;
        // Two small frames in a row, then one with records.
        run_frame(sim, blocks(w, h, seed), 0, cfg, seed, rate, rate, idle);
        ++seed;
        EXPECT_GT(run_frame(sim, with_records, 3, cfg, seed, rate, rate, idle).records, 0u);
        ++seed;
      }
    }
  }
}

TEST(FeaturePipelineRtl, RealFrameAllLevels) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  const auto pyramid = eslam::build_pyramid(eslam::load_grey_image(frames[0]), 4);
  eslam::sim::SimCtrl<Veslam_feature_pipeline> sim;
  sim.reset();
  const eslam::ExtractorConfig cfg;
  for (int l = 0; l < 4; ++l) {
    const uint64_t cycles =
        run_frame(sim, pyramid[l], l, cfg, 10 + l, 1.0, l == 1 ? 0.7 : 1.0).cycles;
    std::cout << "level " << l << " " << pyramid[l].width << "x" << pyramid[l].height << ": "
              << cycles << " cycles\n";
  }
}

}  // namespace
