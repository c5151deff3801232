// The ORB Extractor golden model end to end (feature/extractor.h): every real
// TUM frame, synthetic corner cases, configuration limits, and an independent
// reference pipeline built from the per-pixel stage functions and the header
// rules (FAST at the two thresholds, Harris, 3x3 NMS with the raster
// tie-break, the total order of top_n.h, orientation and RS-BRIEF).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/descriptor.h"
#include "feature/extractor.h"
#include "feature/fast.h"
#include "feature/harris.h"
#include "feature/orientation.h"
#include "feature/pyramid.h"
#include "feature/smooth.h"
#include "feature/top_n.h"
#include "io/image_io.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace eslam {
namespace {

using test::noise_image;

constexpr int kBorder = tables::kFeatureBorder;  // 18

// Frames are loaded once per sequence and shared by every test.
const std::vector<GreyImage>& load_frames(const std::string& sequence,
                                          const std::vector<std::string>& paths) {
  static std::map<std::string, std::vector<GreyImage>> cache;
  auto it = cache.find(sequence);
  if (it == cache.end()) {
    std::vector<GreyImage> images;
    images.reserve(paths.size());
    for (const std::string& p : paths) images.push_back(load_grey_image(p));
    it = cache.emplace(sequence, std::move(images)).first;
  }
  return it->second;
}

Candidate as_candidate(const Feature& f) { return Candidate{f.level, f.x, f.y, f.score, f.strong}; }

// Extent of pyramid level `level` for a level-0 extent n (pyramid.h).
int level_extent(int n, int level) {
  for (int l = 0; l < level; ++l) n = next_level_extent(n);
  return n;
}

ExtractorConfig config(int high, int low, int max_features = tables::kMaxFeatures,
                       DescriptorKind kind = DescriptorKind::kRsBrief) {
  ExtractorConfig c;
  c.fast_threshold = high;
  c.fast_threshold_low = low;
  c.max_features = max_features;
  c.descriptor = kind;
  return c;
}

// Properties every output must have: inside the border of its level, in
// rank order (which also rules out two features at one (level, x, y)),
// no duplicates, bins in range, at most max_features.
void check_output(const std::vector<Feature>& fs, const GreyImage& img, const ExtractorConfig& cfg,
                  const std::string& what) {
  ASSERT_LE(fs.size(), static_cast<size_t>(cfg.max_features)) << what;
  const int bins = cfg.descriptor == DescriptorKind::kRsBrief ? 32 : 30;
  std::set<std::tuple<int, int, int>> seen;
  for (size_t i = 0; i < fs.size(); ++i) {
    const Feature& f = fs[i];
    ASSERT_GE(f.level, 0) << what;
    ASSERT_LT(f.level, tables::kPyramidLevels) << what;
    const int w = level_extent(img.width, f.level), h = level_extent(img.height, f.level);
    ASSERT_GE(f.x, kBorder) << what << " feature " << i;
    ASSERT_LT(f.x, w - kBorder) << what << " feature " << i << " level " << f.level;
    ASSERT_GE(f.y, kBorder) << what << " feature " << i;
    ASSERT_LT(f.y, h - kBorder) << what << " feature " << i << " level " << f.level;
    ASSERT_GE(f.orientation, 0) << what;
    ASSERT_LT(f.orientation, bins) << what << " feature " << i;
    ASSERT_TRUE(seen.insert({f.level, f.x, f.y}).second)
        << what << " duplicate at level " << f.level << " " << f.x << "," << f.y;
    if (i > 0) {
      ASSERT_TRUE(ranks_before(as_candidate(fs[i - 1]), as_candidate(f)))
          << what << " features " << i - 1 << " and " << i << " out of order";
    }
  }
}

// Independent reference: per-pixel FAST (is_fast9_corner), Harris, NMS by the
// rule of nms.h, the order of top_n.h with std::sort, then orientation and
// descriptor from the smoothed level.
std::vector<Feature> reference_extract(const GreyImage& img, const ExtractorConfig& cfg) {
  const std::vector<GreyImage> pyr = build_pyramid(img, tables::kPyramidLevels);
  std::vector<Candidate> cands;
  for (int l = 0; l < tables::kPyramidLevels; ++l) {
    const GreyImage& p = pyr[l];
    // Corners that can matter lie within one pixel of the feature area.
    const int m = kBorder - 1;
    std::vector<int64_t> key(static_cast<size_t>(p.width) * p.height, INT64_MIN);
    for (int y = m; y < p.height - m; ++y)
      for (int x = m; x < p.width - m; ++x) {
        if (!is_fast9_corner(p, x, y, cfg.fast_threshold_low)) continue;
        const bool strong = is_fast9_corner(p, x, y, cfg.fast_threshold);
        key[static_cast<size_t>(y) * p.width + x] =
            (strong ? (int64_t{1} << 40) : 0) + harris_score(p, x, y);
      }
    for (int y = kBorder; y < p.height - kBorder; ++y)
      for (int x = kBorder; x < p.width - kBorder; ++x) {
        const int64_t k = key[static_cast<size_t>(y) * p.width + x];
        if (k == INT64_MIN) continue;
        bool keep = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0) continue;
            const int64_t q = key[static_cast<size_t>(y + dy) * p.width + x + dx];
            if (q == INT64_MIN) continue;
            const bool before = dy < 0 || (dy == 0 && dx < 0);
            if (before ? !(k > q) : !(k >= q)) keep = false;
          }
        if (!keep) continue;
        const bool strong = k >= (int64_t{1} << 39);
        cands.push_back({l, x, y, harris_score(p, x, y), strong});
      }
  }
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    if (a.strong != b.strong) return a.strong;
    if (a.score != b.score) return a.score > b.score;
    return std::make_tuple(a.level, a.y, a.x) < std::make_tuple(b.level, b.y, b.x);
  });
  if (cands.size() > static_cast<size_t>(cfg.max_features)) cands.resize(cfg.max_features);
  std::vector<Feature> out;
  std::vector<GreyImage> smoothed(tables::kPyramidLevels);
  for (const Candidate& c : cands) {
    if (smoothed[c.level].pixels.empty()) smoothed[c.level] = smooth_image(pyr[c.level]);
    const GreyImage& s = smoothed[c.level];
    Feature f;
    f.level = c.level;
    f.x = c.x;
    f.y = c.y;
    f.score = c.score;
    f.strong = c.strong;
    const Moments mo = centroid_moments(s, c.x, c.y);
    if (cfg.descriptor == DescriptorKind::kRsBrief) {
      f.orientation = rsbrief_orientation_bin(mo);
      f.descriptor = rsbrief_rotated_pattern(s, c.x, c.y, f.orientation);
    } else {
      f.orientation = steered_orientation_bin(mo);
      f.descriptor = steered_brief(s, c.x, c.y, f.orientation);
    }
    out.push_back(f);
  }
  return out;
}

void expect_equal_features(const std::vector<Feature>& a, const std::vector<Feature>& b,
                           const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i)
    ASSERT_TRUE(a[i] == b[i]) << what << " feature " << i << ": level " << a[i].level << " "
                              << a[i].x << "," << a[i].y << " score " << a[i].score << " vs level "
                              << b[i].level << " " << b[i].x << "," << b[i].y << " score "
                              << b[i].score;
}

// ---------------------------------------------------------------- real frames

class RealFrames : public ::testing::TestWithParam<std::string> {};

TEST_P(RealFrames, EveryFrameDefaultConfigAndStrongFeatures) {
  // Every frame: the default config gives >= 500 well-formed features. And
  // with the fallback (low 7) the strong features come first and are exactly
  // the output with low = 20: a weak corner never suppresses or displaces a
  // strong one, so the number of strong features is min(1024, strong
  // survivors). Where there are >= 1024 strong survivors the default output is
  // entirely strong and equals the low = 20 output.
  ESLAM_REQUIRE_FRAMES(paths, GetParam());
  const std::vector<GreyImage>& frames = load_frames(GetParam(), paths);
  const ExtractorConfig cfg;
  ASSERT_EQ(cfg.fast_threshold, 20);
  ASSERT_EQ(cfg.fast_threshold_low, 7);
  ASSERT_EQ(cfg.max_features, 1024);
  ASSERT_EQ(cfg.descriptor, DescriptorKind::kRsBrief);
  int full = 0, partial = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const std::vector<Feature> dflt = extract_features(frames[i], cfg);
    EXPECT_GE(dflt.size(), 500u) << paths[i];
    check_output(dflt, frames[i], cfg, paths[i]);
    if (HasFatalFailure()) return;

    const std::vector<Feature> high = extract_features(frames[i], config(20, 20));
    for (const Feature& f : high) ASSERT_TRUE(f.strong) << paths[i];
    size_t strong = 0;
    while (strong < dflt.size() && dflt[strong].strong) ++strong;
    for (size_t k = strong; k < dflt.size(); ++k) ASSERT_FALSE(dflt[k].strong) << paths[i];
    ASSERT_EQ(strong, high.size()) << paths[i];
    expect_equal_features(std::vector<Feature>(dflt.begin(), dflt.begin() + strong), high,
                          paths[i]);
    if (HasFatalFailure()) return;
    if (high.size() == 1024u) {
      ++full;
      expect_equal_features(dflt, high, paths[i] + " (1024 strong)");
    } else {
      ++partial;
    }
  }
  // The data has such frames in every sequence (all but 23 frames of rpy;
  // those 23 need the fallback to reach 1024).
  EXPECT_GE(full, 1) << "no frame with >= 1024 strong candidates";
  if (GetParam() == "rgbd_dataset_freiburg1_rpy") {
    EXPECT_GE(partial, 1) << "fallback never used";
  }
}

TEST_P(RealFrames, MatchesIndependentReference) {
  ESLAM_REQUIRE_FRAMES(paths, GetParam());
  const std::vector<GreyImage>& frames = load_frames(GetParam(), paths);
  for (size_t i = 0; i < frames.size(); i += 40) {
    for (const ExtractorConfig& cfg :
         {ExtractorConfig{}, config(20, 20, 1024, DescriptorKind::kSteeredBrief), config(35, 12, 300)}) {
      expect_equal_features(extract_features(frames[i], cfg), reference_extract(frames[i], cfg),
                            paths[i] + " thresholds " + std::to_string(cfg.fast_threshold) + "/" +
                                std::to_string(cfg.fast_threshold_low));
      if (HasFatalFailure()) return;
    }
  }
}

TEST_P(RealFrames, DeterministicAndMaxFeaturesIsAPrefix) {
  ESLAM_REQUIRE_FRAMES(paths, GetParam());
  const std::vector<GreyImage>& frames = load_frames(GetParam(), paths);
  for (size_t i = 0; i < frames.size(); i += 10) {
    const std::vector<Feature> full = extract_features(frames[i], ExtractorConfig{});
    expect_equal_features(extract_features(frames[i], ExtractorConfig{}), full,
                          paths[i] + " second run");
    // The kept set is a prefix of the total order, and a descriptor never
    // changes which features are kept, so N features are the first N of 1024.
    for (int n : {1, 100, 1024}) {
      const std::vector<Feature> fs = extract_features(frames[i], config(20, 7, n));
      check_output(fs, frames[i], config(20, 7, n), paths[i]);
      const size_t expect = std::min(full.size(), static_cast<size_t>(n));
      expect_equal_features(fs, std::vector<Feature>(full.begin(), full.begin() + expect),
                            paths[i] + " max_features " + std::to_string(n));
    }
    if (HasFatalFailure()) return;
  }
}

TEST_P(RealFrames, SteeredBriefKeepsPositionsAndScores) {
  ESLAM_REQUIRE_FRAMES(paths, GetParam());
  const std::vector<GreyImage>& frames = load_frames(GetParam(), paths);
  const ExtractorConfig steered = config(20, 7, 1024, DescriptorKind::kSteeredBrief);
  size_t differing_descriptors = 0, total = 0;
  for (size_t i = 0; i < frames.size(); i += 5) {
    const std::vector<Feature> rs = extract_features(frames[i], ExtractorConfig{});
    const std::vector<Feature> st = extract_features(frames[i], steered);
    check_output(st, frames[i], steered, paths[i] + " steered");
    ASSERT_EQ(rs.size(), st.size()) << paths[i];
    for (size_t k = 0; k < rs.size(); ++k) {
      ASSERT_EQ(std::make_tuple(rs[k].level, rs[k].x, rs[k].y, rs[k].score, rs[k].strong),
                std::make_tuple(st[k].level, st[k].x, st[k].y, st[k].score, st[k].strong))
          << paths[i] << " feature " << k;
      ASSERT_LT(st[k].orientation, 30) << paths[i] << " feature " << k;
      differing_descriptors += rs[k].descriptor != st[k].descriptor;
    }
    total += rs.size();
  }
  // Different test tables: nearly every descriptor differs.
  EXPECT_GT(differing_descriptors, total * 9 / 10);
}

TEST_P(RealFrames, EqualThresholdsMakeEveryFeatureStrong) {
  ESLAM_REQUIRE_FRAMES(paths, GetParam());
  const std::vector<GreyImage>& frames = load_frames(GetParam(), paths);
  for (size_t i = 0; i < frames.size(); i += 10) {
    for (int t : {7, 20, 40}) {
      const std::vector<Feature> fs = extract_features(frames[i], config(t, t));
      ASSERT_FALSE(fs.empty()) << paths[i] << " threshold " << t;
      for (const Feature& f : fs) ASSERT_TRUE(f.strong) << paths[i] << " threshold " << t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tum, RealFrames, ::testing::ValuesIn(test::kSequences),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// ---------------------------------------------------------------- synthetic images

TEST(Extractor, FlatImageHasNoFeatures) {
  for (int v : {0, 128, 255})
    for (const auto& [w, h] : {std::pair{64, 64}, std::pair{640, 480}, std::pair{1280, 1024}}) {
      const GreyImage img(w, h, static_cast<uint8_t>(v));
      EXPECT_TRUE(extract_features(img, ExtractorConfig{}).empty()) << w << "x" << h << " " << v;
      EXPECT_TRUE(extract_features(img, config(0, 0)).empty()) << w << "x" << h << " " << v;
    }
}

TEST(Extractor, SmallestAndLargestNoiseImages) {
  for (const auto& [w, h] : {std::pair{64, 64}, std::pair{1280, 1024}, std::pair{64, 1024},
                             std::pair{1280, 64}}) {
    const GreyImage img = noise_image(w, h, 1000 + w + h);
    const std::string what = std::to_string(w) + "x" + std::to_string(h);
    const std::vector<Feature> fs = extract_features(img, ExtractorConfig{});
    EXPECT_FALSE(fs.empty()) << what;
    check_output(fs, img, ExtractorConfig{}, what);
    // 64 -> 54 -> 45 -> 38: the feature area of level 3 is x, y in [18, 20).
    if (w == 64 && h == 64) {
      expect_equal_features(fs, reference_extract(img, ExtractorConfig{}), what);
    }
    if (w == 1280 && h == 1024) {
      ASSERT_EQ(fs.size(), 1024u);
      std::set<int> levels;
      for (const Feature& f : fs) levels.insert(f.level);
      EXPECT_EQ(levels.size(), 4u) << "noise should give corners on every level";
    }
  }
}

TEST(Extractor, NoiseMatchesReference) {
  for (const auto& [w, h] : {std::pair{200, 150}, std::pair{97, 131}}) {
    const GreyImage img = noise_image(w, h, 77 + w);
    for (const ExtractorConfig& cfg :
         {ExtractorConfig{}, config(60, 30, 50), config(0, 0, 1024, DescriptorKind::kSteeredBrief)})
      expect_equal_features(extract_features(img, cfg), reference_extract(img, cfg),
                            std::to_string(w) + "x" + std::to_string(h));
  }
}

TEST(Extractor, RejectsImageSizesOutsideRange) {
  for (const auto& [w, h] : {std::pair{63, 64}, std::pair{64, 63}, std::pair{1281, 1024},
                             std::pair{1280, 1025}, std::pair{0, 0}}) {
    const GreyImage img(w, h, 50);
    EXPECT_THROW(extract_features(img, ExtractorConfig{}), std::runtime_error) << w << "x" << h;
  }
}

TEST(Extractor, RejectsBadConfig) {
  const GreyImage img = noise_image(64, 64, 3);
  EXPECT_THROW(extract_features(img, config(256, 7)), std::runtime_error);
  EXPECT_THROW(extract_features(img, config(-1, 0)), std::runtime_error);
  EXPECT_THROW(extract_features(img, config(-1, -1)), std::runtime_error);
  EXPECT_THROW(extract_features(img, config(20, 21)), std::runtime_error);  // low > high
  EXPECT_THROW(extract_features(img, config(20, -1)), std::runtime_error);
  EXPECT_THROW(extract_features(img, config(20, 7, 0)), std::runtime_error);
  EXPECT_THROW(extract_features(img, config(20, 7, 1025)), std::runtime_error);
  EXPECT_THROW(extract_features(img, config(20, 7, -5)), std::runtime_error);
  // The limits themselves are accepted.
  EXPECT_NO_THROW(extract_features(img, config(255, 255)));
  EXPECT_NO_THROW(extract_features(img, config(255, 0)));
  EXPECT_NO_THROW(extract_features(img, config(0, 0)));
  EXPECT_NO_THROW(extract_features(img, config(20, 7, 1)));
  EXPECT_NO_THROW(extract_features(img, config(20, 7, 1024)));
}

TEST(Extractor, NoiseWithEqualThresholdsIsAllStrong) {
  const GreyImage img = noise_image(160, 120, 8);
  const std::vector<Feature> fs = extract_features(img, config(30, 30));
  ASSERT_FALSE(fs.empty());
  for (const Feature& f : fs) EXPECT_TRUE(f.strong);
}

}  // namespace
}  // namespace eslam
