// eslam_orb_extractor (the whole ORB Extractor behind its AXI4 master) against
// extract_features: the result buffer holds exactly the golden model's
// records, for real frames and synthetic images, under AXI latency and random
// stalls on every channel; setup errors end the run with no bus traffic.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <vector>

#include "Veslam_orb_extractor.h"
#include "feature/extractor.h"
#include "feature/rank_order.h"
#include "io/image_io.h"
#include "io/records.h"
#include "sim/axi_mem.h"
#include "sim/sim_ctrl.h"
#include "support/images.h"
#include "support/tum_data.h"
#include "tests/rtl/flat_axi.h"

namespace {

using eslam::Feature;

constexpr uint32_t kImage = 0x10000000, kScratch = 0x20000000, kResult = 0x30000000;
constexpr uint32_t kScratchSize = 1u << 20, kResultSize = 48 * 1024;

struct RunResult {
  std::vector<Feature> features;
  uint32_t errors = 0;
  uint32_t count = 0;
  uint64_t cycles = 0;
  eslam::sim::AxiMemStats stats;
};

// The image is stored with `stride` bytes per row (0: width rounded up to 8).
RunResult run(const eslam::GreyImage& img, const eslam::ExtractorConfig& cfg, unsigned latency,
              double stall, uint32_t seed, uint32_t result_size = kResultSize,
              uint32_t stride = 0) {
  if (stride == 0) stride = (static_cast<uint32_t>(img.width) + 7) / 8 * 8;
  // The extractor with the m_axi_* names of its axi_req_o / axi_rsp_i (for AxiMem).
  eslam::sim::SimCtrl<eslam::test::FlatAxiMaster<Veslam_orb_extractor>> sim;
  auto& top = sim.top();
  eslam::sim::AxiMemConfig mc;
  mc.read_latency = latency;
  mc.write_latency = latency / 2 + 1;
  mc.stalls = eslam::sim::AxiStalls::all(stall);
  mc.seed = seed;
  eslam::sim::AxiMem mem(mc);
  mem.add_region(kImage, static_cast<uint64_t>(stride) * img.height + 64);
  mem.add_region(kScratch, kScratchSize);
  mem.add_region(kResult, kResultSize + 4096);
  for (int y = 0; y < img.height; ++y) mem.write(kImage + y * stride, img.row(y), img.width);
  mem.fill(kResult, kResultSize + 4096, 0xA5);  // guard: nothing past result_size changes
  mem.connect(eslam::sim::axi_read_port(top));
  mem.connect(eslam::sim::axi_write_port(top));
  mem.attach(sim);

  top.image_base_i = kImage;
  top.image_stride_i = stride;
  top.image_width_i = static_cast<uint16_t>(img.width);
  top.image_height_i = static_cast<uint16_t>(img.height);
  top.scratch_base_i = kScratch;
  top.scratch_size_i = kScratchSize;
  top.result_base_i = kResult;
  top.result_size_i = result_size;
  top.thresh_hi_i = static_cast<uint8_t>(cfg.fast_threshold);
  top.thresh_lo_i = static_cast<uint8_t>(cfg.fast_threshold_low);
  top.max_features_i = static_cast<uint16_t>(cfg.max_features);
  sim.reset();
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  sim.run_until([&] { return top.done_o != 0; }, 20'000'000);
  RunResult r;
  r.errors = top.error_o;
  r.count = top.feature_count_o;
  r.cycles = top.cycles_o;
  r.stats = mem.stats();
  const std::vector<uint8_t> bytes = mem.read(kResult, kResultSize + 4096);
  for (uint32_t i = 0; i < r.count; ++i) {
    eslam::FeatureRecord rec{};
    std::copy(bytes.begin() + 48 * i, bytes.begin() + 48 * (i + 1), rec.begin());
    r.features.push_back(eslam::unpack_feature(rec));
  }
  for (size_t b = result_size; b < bytes.size(); ++b) {
    if (bytes[b] != 0xA5) {
      ADD_FAILURE() << "byte " << b << " past the result buffer was written";
      break;
    }
  }
  return r;
}

// The result buffer in slot order, put in rank order, is the model's list.
void expect_same(const std::vector<Feature>& heap_order, const std::vector<Feature>& want) {
  const std::vector<Feature> got = eslam::in_rank_order(heap_order);
  ASSERT_EQ(got.size(), want.size());
  int bad = 0;
  for (size_t i = 0; i < want.size(); ++i)
    if (!(got[i] == want[i]) && ++bad <= 5)
      ADD_FAILURE() << "record " << i << ": rtl level " << got[i].level << " (" << got[i].x << ", "
                    << got[i].y << ") score " << got[i].score << ", model level " << want[i].level
                    << " (" << want[i].x << ", " << want[i].y << ") score " << want[i].score;
  EXPECT_EQ(bad, 0);
}

TEST(OrbExtractorRtl, SyntheticImageUnderStalls) {
  eslam::GreyImage img = eslam::test::noise_image(160, 120, 3, 40, 200);
  const eslam::ExtractorConfig cfg{20, 7, 300, eslam::DescriptorKind::kRsBrief};
  const RunResult r = run(img, cfg, 30, 0.3, 1);
  EXPECT_EQ(r.errors, 0u);
  expect_same(r.features, eslam::extract_features(img, cfg));
}

TEST(OrbExtractorRtl, SmallestAndOddSizes) {
  // Image size is a run-time value: the smallest image (level 3 is 37x37, too
  // small for features) and odd sizes whose rows are not whole words.
  const eslam::ExtractorConfig cfg;
  uint32_t seed = 7;
  for (auto [w, h] : std::vector<std::pair<int, int>>{{64, 64}, {101, 77}, {203, 64}}) {
    const eslam::GreyImage img = eslam::test::noise_image(w, h, seed, 30, 220);
    const RunResult r = run(img, cfg, 10, 0.2, seed++);
    EXPECT_EQ(r.errors, 0u) << w << "x" << h;
    expect_same(r.features, eslam::extract_features(img, cfg));
  }
}

TEST(OrbExtractorRtl, RealFrame640x480) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_xyz");
  const eslam::GreyImage img = eslam::load_grey_image(frames[0]);
  const eslam::ExtractorConfig cfg;
  const RunResult r = run(img, cfg, 40, 0.0, 2);
  EXPECT_EQ(r.errors, 0u);
  expect_same(r.features, eslam::extract_features(img, cfg));
  std::cout << "640x480, N = 1024, read latency 40: " << r.cycles << " cycles start to done, "
            << r.count << " records\n";
}

TEST(OrbExtractorRtl, TruncatedResultBufferIsFlaggedAndBounded) {
  eslam::GreyImage img = eslam::test::noise_image(128, 96, 5, 40, 200);
  const eslam::ExtractorConfig cfg{20, 7, 200, eslam::DescriptorKind::kRsBrief};
  const RunResult r = run(img, cfg, 5, 0.1, 3, 48 * 10);
  EXPECT_EQ(r.errors, 1u << 6);  // RESULT_TRUNCATED
  ASSERT_EQ(r.count, 10u);
  // The buffer holds 10 of the kept records (slots 0..9),
  // each once.
  const auto want = eslam::extract_features(img, cfg);
  ASSERT_GT(want.size(), 10u);
  const std::vector<Feature> got = eslam::in_rank_order(r.features);
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NE(std::find(want.begin(), want.end(), got[i]), want.end())
        << "record " << i << " at level " << got[i].level << " (" << got[i].x << ", " << got[i].y
        << ") is not one of the model's";
    if (i > 0) {
      EXPECT_FALSE(got[i] == got[i - 1]) << "record " << i << " twice";
    }
  }
}

TEST(OrbExtractorRtl, SetupErrorsEndWithoutBusTraffic) {
  const eslam::ExtractorConfig ok;
  struct Case {
    int w, h;
    eslam::ExtractorConfig cfg;
    uint32_t flag;
    uint32_t stride;
  };
  const Case cases[] = {
      {63, 64, ok, 1u << 0, 0},                                              // BAD_SIZE
      {1281, 64, ok, 1u << 0, 0},                                            // BAD_SIZE
      {64, 1025, ok, 1u << 0, 0},                                            // BAD_SIZE
      {64, 64, {20, 7, 0, eslam::DescriptorKind::kRsBrief}, 1u << 2, 0},     // BAD_N
      {64, 64, {20, 7, 1025, eslam::DescriptorKind::kRsBrief}, 1u << 2, 0},  // BAD_N
      {64, 64, {7, 20, 10, eslam::DescriptorKind::kRsBrief}, 1u << 3, 0},    // BAD_THRESHOLD
      {100, 64, ok, 1u << 1, 100},  // stride not a multiple of 8: BAD_ALIGN
      {96, 64, ok, 1u << 1, 88},    // stride below the width: BAD_ALIGN
  };
  for (const Case& c : cases) {
    const RunResult r = run(eslam::GreyImage(c.w, c.h, 9), c.cfg, 1, 0.0, 4, kResultSize, c.stride);
    EXPECT_EQ(r.errors, c.flag) << c.w << "x" << c.h;
    EXPECT_EQ(r.stats.ar + r.stats.aw, 0u) << c.w << "x" << c.h;
  }
}

}  // namespace
