// End to end: real TUM frames through the verilated accelerator (eslam_top,
// programmed by the register-level driver over AXI4-Lite, its AXI4 master on a
// memory model with latency and random stalls) against the golden model,
// record by record. Each frame runs start to done (extraction, then the BRIEF
// Matcher on its features), and every match record is compared too. The first
// three frames of each sequence (two where there are two), under three stall
// seeds; $ESLAM_RTL_FRAMES sets another count, at least 2 (`make test-asan` in
// CI runs 2). `make sim-regress` runs every frame.
//
// The map of frame 0 is empty (every record "no match"). The map of every
// later frame is larger than the matcher's Descriptor Cache (one tile of
// kMatchCacheSize, 1,024 in eslam_top), so the device runs it in tiles and
// merges their records: the previous frame's descriptors, then copies of them
// with 0 to 8 bits flipped, up to kMatchCacheSize + 5 (seed 1: a last tile of
// 5), + 517 (seed 2: a partial tile) or + kMatchCacheSize (seed 3: two full
// tiles) entries. A copy with no flip ties with its original in an earlier
// tile (the lower index must win); a copy with flips is now and then nearer
// to a query than the original, so the nearest entry lies in the first tile
// for some queries and in a later tile for others (checked per sequence).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "common/tables.h"
#include "feature/extractor.h"
#include "io/image_io.h"
#include "match/brief_matcher.h"
#include "sim/rtl_accelerator.h"
#include "support/tum_data.h"

namespace {

constexpr size_t kDefaultFrames = 3;
// Fewer frames compare no match record against a non-empty map.
constexpr size_t kMinFrames = 2;
constexpr size_t kTile = eslam::tables::kMatchCacheSize;

// Frames per sequence and seed: $ESLAM_RTL_FRAMES, kDefaultFrames when unset
// or empty; 0 when it is not a whole number (`text` gets the value).
size_t frames_per_sequence(std::string& text) {
  const char* env = std::getenv("ESLAM_RTL_FRAMES");
  text = env ? env : "";
  if (text.empty()) return kDefaultFrames;
  if (text.size() > 6 || text.find_first_not_of("0123456789") != std::string::npos) return 0;
  return static_cast<size_t>(std::stoul(text));
}

// The map frame i (> 0) is matched against: `previous` (the previous frame's
// descriptors), then flipped copies of it up to kTile + extra entries (see the
// header).
std::vector<eslam::Descriptor> tiled_map(const std::vector<eslam::Descriptor>& previous,
                                         size_t extra, uint32_t seed) {
  std::vector<eslam::Descriptor> map = previous;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> bit(0, 255);
  for (size_t j = previous.size(); j < kTile + extra; ++j) {
    eslam::Descriptor d = previous[j % previous.size()];
    for (size_t f = 0; f < j % 9; ++f) {
      const int b = bit(rng);
      d[static_cast<size_t>(b / 8)] ^= static_cast<uint8_t>(1u << (b % 8));
    }
    map.push_back(d);
  }
  return map;
}

std::string describe(const eslam::MatchResult& m) {
  return "(index " + std::to_string(m.best_index) + ", best " + std::to_string(m.best_distance) +
         ", second " + std::to_string(m.second_distance) + ")";
}

void check_sequence(const std::string& sequence) {
  std::string text;
  const size_t count = frames_per_sequence(text);
  ASSERT_GE(count, kMinFrames) << "ESLAM_RTL_FRAMES='" << text
                               << "': set it to a whole number of at least " << kMinFrames
                               << " (or leave it unset for " << kDefaultFrames
                               << "); with fewer frames no match record is compared against a "
                                  "non-empty map";
  ESLAM_REQUIRE_FRAMES(frames, sequence);
  const size_t n = std::min(count, frames.size());
  ASSERT_GE(n, kMinFrames) << sequence << " has " << frames.size() << " frames";
  const eslam::ExtractorConfig cfg;
  size_t best_in_first_tile = 0, best_in_later_tile = 0;
  for (uint32_t seed : {1u, 2u, 3u}) {
    eslam::sim::RtlOptions options;
    options.seed = seed;
    options.stall = 0.2;
    options.read_latency = 20 + 20 * seed;
    eslam::sim::RtlAccelerator accelerator(options);
    const size_t extra = seed == 1 ? 5 : seed == 2 ? 517 : kTile;
    std::vector<eslam::Descriptor> previous;
    for (size_t i = 0; i < n; ++i) {
      SCOPED_TRACE(frames[i] + ", seed " + std::to_string(seed));
      const eslam::GreyImage image = eslam::load_grey_image(frames[i]);
      const auto want = eslam::extract_features(image, cfg);
      if (i > 0) {
        ASSERT_FALSE(previous.empty()) << "the previous frame has no features";
      }
      const std::vector<eslam::Descriptor> map =
          i == 0 ? std::vector<eslam::Descriptor>{} : tiled_map(previous, extra, seed);
      const eslam::sim::RtlFrameRun frame = accelerator.session().extract_and_match(image, cfg, map);
      const eslam::sim::RtlRun& got = frame.extraction;
      ASSERT_EQ(got.features.size(), want.size());
      for (size_t k = 0; k < want.size(); ++k)
        ASSERT_TRUE(got.features[k] == want[k])
            << "record " << k << " differs (level " << got.features[k].level << " ("
            << got.features[k].x << ", " << got.features[k].y << ") against level " << want[k].level
            << " (" << want[k].x << ", " << want[k].y << "))";
      // About 771,000 pixel beats at 1 pixel a clock, a lane count's share at 2 or 4.
      EXPECT_LT(got.cycles, 900'000u / eslam::sim::RtlAccelerator::kExtractLanes);

      std::vector<eslam::Descriptor> queries;
      for (const auto& f : want) queries.push_back(f.descriptor);
      const std::vector<eslam::MatchResult> want_matches = eslam::match_descriptors(queries, map);
      ASSERT_EQ(frame.matching.matches.size(), want_matches.size()) << "map of " << map.size();
      for (size_t k = 0; k < want_matches.size(); ++k)
        ASSERT_TRUE(frame.matching.matches[k] == want_matches[k])
            << "map of " << map.size() << ": match record " << k << " is "
            << describe(frame.matching.matches[k]) << ", the model's " << describe(want_matches[k]);
      if (i > 0) {
        ASSERT_GT(map.size(), kTile) << "the map must span more than one matcher tile";
        for (const eslam::MatchResult& m : want_matches)
          ++(m.best_index < kTile ? best_in_first_tile : best_in_later_tile);
      }
      previous = queries;
    }
  }
  // The data exercises both outcomes of the merge of tiles.
  EXPECT_GT(best_in_first_tile, 0u);
  EXPECT_GT(best_in_later_tile, 0u);
}

TEST(RtlVsGolden, Freiburg1Rpy) { check_sequence("rgbd_dataset_freiburg1_rpy"); }
TEST(RtlVsGolden, Freiburg1Desk) { check_sequence("rgbd_dataset_freiburg1_desk"); }
TEST(RtlVsGolden, Freiburg1Xyz) { check_sequence("rgbd_dataset_freiburg1_xyz"); }
TEST(RtlVsGolden, Freiburg3LongOfficeHousehold) {
  check_sequence("rgbd_dataset_freiburg3_long_office_household");
}

}  // namespace
