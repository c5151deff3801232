// The guided mode end to end (docs/spec.md 9.1) on real TUM frames: the
// verilated accelerator extracts a frame and matches its features, straight
// from the extractor, against the previous frame's at their level-0 positions
// (one register write runs both, QUERY_SOURCE 0), and every feature and
// guided match record equals the golden model (extract_features,
// match_guided). Also the windows of the tracker at two radii, the map in a
// permuted order refused and the next frame correct, and the matching cycles
// after the extraction printed (issue 18's FM).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "common/tables.h"
#include "feature/extractor.h"
#include "io/image_io.h"
#include "match/guided_map.h"
#include "match/guided_matcher.h"
#include "sim/rtl_accelerator.h"
#include "support/errors.h"
#include "support/tum_data.h"

namespace {

using eslam::ExtractorConfig;
using eslam::Feature;
using eslam::GreyImage;
using eslam::GuidedConfig;
using eslam::GuidedMap;
using eslam::MatchResult;

TEST(GuidedFrames, FollowingTheExtractorEqualsTheModel) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  ASSERT_GE(frames.size(), 3u);
  eslam::sim::RtlOptions options;
  options.stall = 0.1;
  eslam::sim::RtlAccelerator acc(options);
  const ExtractorConfig cfg;
  std::vector<Feature> previous = eslam::extract_features(eslam::load_grey_image(frames[0]), cfg);
  for (size_t i = 1; i < 3; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const GreyImage img = eslam::load_grey_image(frames[i]);
    const std::vector<Feature> want = eslam::extract_features(img, cfg);
    GuidedConfig g;
    g.grid = eslam::guided_grid(img.width, img.height);
    g.radius = eslam::guided_radii(i == 1 ? 15.0 : 40.0);
    const GuidedMap map = eslam::guided_map(eslam::predictions_at(previous), g.grid);
    const eslam::sim::RtlFrameRun got = acc.session().extract_and_match_guided(img, cfg, map.entries, g);
    ASSERT_EQ(got.extraction.features.size(), want.size());
    for (size_t k = 0; k < want.size(); ++k)
      ASSERT_TRUE(got.extraction.features[k] == want[k]) << "record " << k;
    const std::vector<MatchResult> want_matches =
        eslam::match_guided(eslam::guided_queries(want), map.entries, g);
    ASSERT_EQ(got.matching.matches.size(), want_matches.size());
    int found = 0;
    for (size_t k = 0; k < want_matches.size(); ++k) {
      ASSERT_EQ(got.matching.matches[k], want_matches[k]) << "guided record " << k;
      if (want_matches[k].best_index != eslam::kNoIndex) ++found;
    }
    EXPECT_GT(found, static_cast<int>(want.size()) / 2) << "most features have a candidate";
    std::printf("frame %zu: %zu features x %zu map entries, radii %d..%d: %d with candidates, "
                "matching %u cycles after the extraction's %u\n",
                i, want.size(), map.entries.size(), g.radius[0], g.radius[3], found,
                got.matching.cycles - got.extraction.cycles, got.extraction.cycles);
    previous = want;
  }
}

TEST(GuidedFrames, AMapOutOfCellOrderIsRefusedAndTheNextFrameIsCorrect) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  ASSERT_GE(frames.size(), 2u);
  eslam::sim::RtlAccelerator acc(eslam::sim::RtlOptions{});
  const ExtractorConfig cfg;
  const std::vector<Feature> previous =
      eslam::extract_features(eslam::load_grey_image(frames[0]), cfg);
  const GreyImage img = eslam::load_grey_image(frames[1]);
  GuidedConfig g;
  g.grid = eslam::guided_grid(img.width, img.height);
  g.radius = eslam::guided_radii(15.0);
  GuidedMap map = eslam::guided_map(eslam::predictions_at(previous), g.grid);
  std::vector<eslam::GuidedEntry> shuffled = map.entries;
  std::reverse(shuffled.begin(), shuffled.end());
  const std::string err =
      eslam::test::error_of([&] { acc.session().extract_and_match_guided(img, cfg, shuffled, g); });
  EXPECT_NE(err.find("BAD_MAP"), std::string::npos) << err;
  const eslam::sim::RtlFrameRun got = acc.session().extract_and_match_guided(img, cfg, map.entries, g);
  EXPECT_EQ(got.matching.matches,
            eslam::match_guided(eslam::guided_queries(eslam::extract_features(img, cfg)), map.entries, g));
}

}  // namespace
