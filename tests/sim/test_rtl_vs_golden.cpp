// End to end: real TUM frames through the verilated accelerator (eslam_top,
// programmed by the register-level driver over AXI4-Lite, its AXI4 master on a
// memory model with latency and random stalls) against the golden model,
// record by record. Each frame runs start to done (extraction, then the BRIEF
// Matcher on its features against the previous frame's as the map), and every
// match record is compared too. The first three frames of each sequence (two
// where there are two), under three stall seeds; $ESLAM_RTL_FRAMES sets another
// count (`make test-asan` in CI runs fewer). `make sim-regress` runs every frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "feature/extractor.h"
#include "io/image_io.h"
#include "match/brief_matcher.h"
#include "sim/rtl_accelerator.h"
#include "support/tum_data.h"

namespace {

// Frames per sequence and seed: $ESLAM_RTL_FRAMES, 3 when unset.
size_t frames_per_sequence() {
  const char* env = std::getenv("ESLAM_RTL_FRAMES");
  return env && *env ? static_cast<size_t>(std::stoul(env)) : 3;
}

void check_sequence(const std::string& sequence) {
  ESLAM_REQUIRE_FRAMES(frames, sequence);
  const eslam::ExtractorConfig cfg;
  for (uint32_t seed : {1u, 2u, 3u}) {
    eslam::sim::RtlOptions options;
    options.seed = seed;
    options.stall = 0.2;
    options.read_latency = 20 + 20 * seed;
    eslam::sim::RtlAccelerator accelerator(options);
    std::vector<eslam::Descriptor> map;  // the previous frame's
    for (size_t i = 0; i < std::min(frames_per_sequence(), frames.size()); ++i) {
      const eslam::GreyImage image = eslam::load_grey_image(frames[i]);
      const auto want = eslam::extract_features(image, cfg);
      const eslam::sim::RtlFrameRun frame = accelerator.extract_and_match(image, cfg, map);
      const eslam::sim::RtlRun& got = frame.extraction;
      ASSERT_EQ(got.features.size(), want.size()) << frames[i] << ", seed " << seed;
      for (size_t k = 0; k < want.size(); ++k)
        ASSERT_TRUE(got.features[k] == want[k])
            << frames[i] << ", seed " << seed << ": record " << k << " differs (level "
            << got.features[k].level << " (" << got.features[k].x << ", " << got.features[k].y
            << ") against level " << want[k].level << " (" << want[k].x << ", " << want[k].y << "))";
      EXPECT_LT(got.cycles, 900'000u) << frames[i];

      std::vector<eslam::Descriptor> queries;
      for (const auto& f : want) queries.push_back(f.descriptor);
      const std::vector<eslam::MatchResult> want_matches = eslam::match_descriptors(queries, map);
      ASSERT_EQ(frame.matching.matches.size(), want_matches.size()) << frames[i];
      for (size_t k = 0; k < want_matches.size(); ++k)
        ASSERT_TRUE(frame.matching.matches[k] == want_matches[k])
            << frames[i] << ", seed " << seed << ": match record " << k << " differs";
      map = queries;
    }
  }
}

TEST(RtlVsGolden, Freiburg1Rpy) { check_sequence("rgbd_dataset_freiburg1_rpy"); }
TEST(RtlVsGolden, Freiburg1Desk) { check_sequence("rgbd_dataset_freiburg1_desk"); }
TEST(RtlVsGolden, Freiburg1Xyz) { check_sequence("rgbd_dataset_freiburg1_xyz"); }
TEST(RtlVsGolden, Freiburg3LongOfficeHousehold) {
  check_sequence("rgbd_dataset_freiburg3_long_office_household");
}

}  // namespace
