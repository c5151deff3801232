// The ORB Extractor golden model end to end (feature/extractor.h): every real
// TUM frame, synthetic corner cases, configuration limits, and an independent
// reference extractor (naive_orb.h) written from docs/spec.md without calling
// anything in sw/feature: naive resize, FAST-9 at the two thresholds, Harris,
// 3x3 NMS with the raster tie-break, the total order of the selection, the
// 7x7 smoothing, the orientation disc and bin, RS-BRIEF and its rotator,
// steered BRIEF. The model's output must equal it feature by feature, every
// field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common/image.h"
#include "common/tables.h"
#include "feature/extractor.h"
#include "feature/naive_orb.h"
#include "feature/orientation.h"  // only to hold the model's bins against the naive ones
#include "io/image_io.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace eslam {
namespace {

using test::noise_image;

constexpr int kBorder = tables::kFeatureBorder;  // 19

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

naive::Survivor as_survivor(const Feature& f) {
  return naive::Survivor{f.level, f.x, f.y, f.score, f.strong};
}

// Extent of pyramid level `level` for a level-0 extent n (spec section 1).
int level_extent(int n, int level) {
  for (int l = 0; l < level; ++l) n = naive::level_extent(n);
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

std::string describe(const ExtractorConfig& c) {
  return "thresholds " + std::to_string(c.fast_threshold) + "/" +
         std::to_string(c.fast_threshold_low) + " N " + std::to_string(c.max_features) +
         (c.descriptor == DescriptorKind::kRsBrief ? " RS-BRIEF" : " steered BRIEF");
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
      ASSERT_TRUE(naive::ranks_before(as_survivor(fs[i - 1]), as_survivor(f)))
          << what << " features " << i - 1 << " and " << i << " out of order";
    }
  }
}

// The independent reference (naive_orb.h) for an ExtractorConfig.
std::vector<Feature> reference_extract(const GreyImage& img, const ExtractorConfig& cfg) {
  naive::Config c;
  c.t_hi = cfg.fast_threshold;
  c.t_lo = cfg.fast_threshold_low;
  c.n = cfg.max_features;
  c.kind = cfg.descriptor;
  return naive::extract(img, c);
}

std::string hex(const Descriptor& d) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (uint8_t b : d) s += std::string{digits[b >> 4], digits[b & 15]};
  return s;
}

std::string show(const Feature& f) {
  std::ostringstream o;
  o << "level " << f.level << " (" << f.x << ", " << f.y << ") score " << f.score
    << (f.strong ? " strong" : " weak") << " bin " << f.orientation << " descriptor "
    << hex(f.descriptor);
  return o.str();
}

// Feature by feature, every field; the first difference names the field.
void expect_equal_features(const std::vector<Feature>& got, const std::vector<Feature>& want,
                           const std::string& what) {
  const size_t n = std::min(got.size(), want.size());
  for (size_t i = 0; i < n; ++i) {
    const Feature& a = got[i];
    const Feature& b = want[i];
    std::string field;
    if (a.level != b.level) field = "level";
    else if (a.x != b.x) field = "x";
    else if (a.y != b.y) field = "y";
    else if (a.score != b.score) field = "score";
    else if (a.strong != b.strong) field = "strong";
    else if (a.orientation != b.orientation) field = "orientation";
    else if (a.descriptor != b.descriptor) field = "descriptor";
    ASSERT_TRUE(field.empty() && a == b)
        << what << ": feature " << i << " differs in " << field << "\n  got       " << show(a)
        << "\n  reference " << show(b);
  }
  ASSERT_EQ(got.size(), want.size()) << what << ": feature counts differ";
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

// A few frames of each sequence (the first, and every 60th of fr1/rpy)
// against the naive reference. The configurations cover: the default (the
// fallback threshold used where strong corners run short), steered BRIEF, a
// small N (the selection cuts the order), a high main threshold (strong and
// weak features mixed on most frames), and a main threshold no pixel passes
// (every feature weak: the model's fallback pass always runs).
TEST_P(RealFrames, MatchesIndependentReference) {
  ESLAM_REQUIRE_FRAMES(paths, GetParam());
  const std::vector<GreyImage>& frames = load_frames(GetParam(), paths);
  const ExtractorConfig configs[] = {ExtractorConfig{},
                                     config(20, 20, 1024, DescriptorKind::kSteeredBrief),
                                     config(35, 12, 300), config(70, 15, 1024),
                                     config(255, 25, 600)};
  size_t compared = 0, weak = 0, strong = 0;
  std::set<int> levels, bins;
  for (size_t i = 0; i < frames.size(); i += 60) {
    for (const ExtractorConfig& cfg : configs) {
      const std::vector<Feature> got = extract_features(frames[i], cfg);
      expect_equal_features(got, reference_extract(frames[i], cfg), paths[i] + " " + describe(cfg));
      if (HasFatalFailure()) return;
      for (const Feature& f : got) {
        (f.strong ? strong : weak) += 1;
        levels.insert(f.level);
        if (cfg.descriptor == DescriptorKind::kRsBrief) bins.insert(f.orientation);
      }
      compared += got.size();
    }
  }
  // What the comparison covered.
  EXPECT_GT(weak, 0u) << "no weak (fallback) feature compared";
  EXPECT_GT(strong, 0u);
  EXPECT_EQ(levels.size(), static_cast<size_t>(tables::kPyramidLevels));
  EXPECT_EQ(bins.size(), 32u) << "not every RS-BRIEF bin compared";
  RecordProperty("features_compared", static_cast<int>(compared));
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
    // 64 -> 53 -> 44 -> 37: level 2's feature area is x, y in [19, 25), level 3 has none.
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
  // 97 and 99 x 135 reach extents n with 5 n = 6 k + 3 (97 -> 81 -> 67.5 -> 68,
  // 99 -> 82.5 -> 83, 135 -> 112.5 -> 113): the resize's half-up rounding
  // decides where the last feature column or row lies.
  for (const auto& [w, h] : {std::pair{200, 150}, std::pair{97, 131}, std::pair{99, 135}}) {
    const GreyImage img = noise_image(w, h, 77 + w);
    for (const ExtractorConfig& cfg :
         {ExtractorConfig{}, config(60, 30, 50), config(0, 0, 1024, DescriptorKind::kSteeredBrief)})
      expect_equal_features(extract_features(img, cfg), reference_extract(img, cfg),
                            std::to_string(w) + "x" + std::to_string(h));
  }
}

// The reference's own resizer gives the extents of spec section 1's table.
TEST(NaiveReference, PyramidExtentsAreTheSpecTable) {
  const int table[3][4][2] = {{{640, 480}, {533, 400}, {444, 333}, {370, 278}},
                              {{64, 64}, {53, 53}, {44, 44}, {37, 37}},
                              {{1280, 1024}, {1067, 853}, {889, 711}, {741, 593}}};
  for (const auto& row : table) {
    const std::vector<GreyImage> pyr = naive::pyramid(GreyImage(row[0][0], row[0][1], 9));
    ASSERT_EQ(pyr.size(), 4u);
    for (int l = 0; l < 4; ++l) {
      EXPECT_EQ(pyr[l].width, row[l][0]) << row[0][0] << " level " << l;
      EXPECT_EQ(pyr[l].height, row[l][1]) << row[0][1] << " level " << l;
    }
  }
}

// Real frames almost never put a feature's moments exactly on a bin
// boundary, so the two bin rules are also compared stage against stage on
// every boundary: the RS-BRIEF thresholds (a, b) = k (4096, tan_i) and their
// neighbours in every quadrant, the axes, and the steered boundary rays.
TEST(NaiveReference, OrientationBinsAgreeWithTheModelOnEveryBoundary) {
  std::vector<std::pair<int64_t, int64_t>> first_quadrant = {{1, 0}, {1000, 0}, {1, 1}, {1, 1000}};
  for (int64_t k : {1, 2, 3, 37, 500})
    for (int i = 0; i < 8; ++i)
      for (int64_t da = -1; da <= 1; ++da)
        for (int64_t db = -1; db <= 1; ++db)
          first_quadrant.push_back({4096 * k + da, tables::kOrientTanQ12[i] * k + db});
  int n = 0;
  for (auto [u, v] : first_quadrant) {
    for (int turn = 0; turn < 4; ++turn) {
      const Moments m{u, v};
      ASSERT_EQ(rsbrief_orientation_bin(m), naive::rsbrief_bin(naive::Moments{u, v}))
          << "m10 " << u << " m01 " << v;
      ++n;
      std::tie(u, v) = std::make_pair(-v, u);  // a quarter turn
    }
  }
  EXPECT_EQ(naive::rsbrief_bin(naive::Moments{0, 0}), rsbrief_orientation_bin(Moments{0, 0}));
  for (int i = 0; i < tables::kOrbBins; ++i)
    for (int64_t k : {1, 3, 100})
      for (int64_t dx = -1; dx <= 1; ++dx)
        for (int64_t dy = -1; dy <= 1; ++dy) {
          const int64_t u = tables::kOrbBoundaryQ14[i][0] * k + dx;
          const int64_t v = tables::kOrbBoundaryQ14[i][1] * k + dy;
          ASSERT_EQ(steered_orientation_bin(Moments{u, v}), naive::steered_bin(naive::Moments{u, v}))
              << "m10 " << u << " m01 " << v;
        }
  EXPECT_GT(n, 800);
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
