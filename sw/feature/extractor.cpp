#include "feature/extractor.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/tables.h"
#include "feature/descriptor.h"
#include "feature/fast.h"
#include "feature/harris.h"
#include "feature/nms.h"
#include "feature/orientation.h"
#include "feature/pyramid.h"
#include "feature/smooth.h"
#include "feature/top_n.h"

namespace eslam {
namespace {

void check_config(const ExtractorConfig& c) {
  if (c.fast_threshold < 0 || c.fast_threshold > 255)
    throw std::runtime_error("FAST threshold " + std::to_string(c.fast_threshold) +
                             " is outside 0..255");
  if (c.fast_threshold_low < 0 || c.fast_threshold_low > c.fast_threshold)
    throw std::runtime_error("FAST fallback threshold " + std::to_string(c.fast_threshold_low) +
                             " is outside 0.." + std::to_string(c.fast_threshold) +
                             " (it may not exceed the main threshold)");
  if (c.max_features < 1 || c.max_features > tables::kMaxFeatures)
    throw std::runtime_error("feature count " + std::to_string(c.max_features) + " is outside 1.." +
                             std::to_string(tables::kMaxFeatures) +
                             " (the accelerator's heap size)");
}

// NMS survivors of one level, with their scores.
void level_candidates(const GreyImage& img, int level, int t_lo, int t_hi,
                      std::vector<Candidate>& out) {
  constexpr int border = tables::kFeatureBorder;
  // Corners one pixel outside the feature area still suppress their neighbours.
  if (img.width < 2 * (border - 1) + 1 || img.height < 2 * (border - 1) + 1) return;
  const std::vector<FastCorner> fast = detect_fast9_two(img, t_lo, t_hi, border - 1);
  std::vector<Corner> corners;
  corners.reserve(fast.size());
  for (const FastCorner& p : fast) corners.push_back({p.x, p.y, 0, p.strong});
  harris_scores(img, corners);
  for (const Corner& c : suppress_non_maxima(corners, img.width, img.height, border))
    out.push_back({level, c.x, c.y, c.score, c.strong});
}

// rsbrief: the RS-BRIEF test offsets for smoothed.width.
Feature describe(const GreyImage& smoothed, const TestOffsets& rsbrief, const Candidate& c,
                 DescriptorKind kind) {
  Feature f{c.level, c.x, c.y, c.score, c.strong, 0, {}};
  const Moments m = centroid_moments(smoothed, c.x, c.y);
  if (kind == DescriptorKind::kRsBrief) {
    f.orientation = rsbrief_orientation_bin(m);
    f.descriptor = rotate_descriptor(rsbrief_raw(smoothed, c.x, c.y, rsbrief), f.orientation);
  } else {
    f.orientation = steered_orientation_bin(m);
    f.descriptor = steered_brief(smoothed, c.x, c.y, f.orientation);
  }
  return f;
}

}  // namespace

std::vector<Feature> level_features(const GreyImage& level_image, int level,
                                    const ExtractorConfig& config) {
  check_config(config);
  std::vector<Candidate> candidates;
  level_candidates(level_image, level, config.fast_threshold_low, config.fast_threshold,
                   candidates);
  std::vector<Feature> out;
  if (candidates.empty()) return out;
  const GreyImage smoothed = smooth_image(level_image);
  const TestOffsets rsbrief = test_offsets(tables::kRsBriefTests, smoothed.width);
  for (const Candidate& c : candidates)
    out.push_back(describe(smoothed, rsbrief, c, config.descriptor));
  return out;
}

double level_scale(int level) { return std::pow(1.2, level); }

std::vector<Feature> extract_features(const GreyImage& image, const ExtractorConfig& config) {
  check_image_size(image.width, image.height);
  check_config(config);
  // The pyramid (build_pyramid without the copy of level 0).
  constexpr int kLevels = tables::kPyramidLevels;
  std::vector<GreyImage> upper;
  upper.reserve(kLevels - 1);
  const GreyImage* pyramid[kLevels] = {&image};
  for (int l = 1; l < kLevels; ++l) {
    upper.push_back(downscale_level(*pyramid[l - 1]));
    pyramid[l] = &upper.back();
  }

  // First the main threshold alone. Weak candidates never suppress a strong
  // one and always rank below it (nms.h, top_n.h), so when the strong
  // survivors already fill the N places the fallback threshold cannot change
  // the result and its (much larger) candidate set is not computed.
  const int t_hi = config.fast_threshold, t_lo = config.fast_threshold_low;
  std::vector<Candidate> candidates;
  for (int l = 0; l < kLevels; ++l) level_candidates(*pyramid[l], l, t_hi, t_hi, candidates);
  if (t_lo < t_hi && candidates.size() < static_cast<size_t>(config.max_features)) {
    candidates.clear();
    for (int l = 0; l < kLevels; ++l) level_candidates(*pyramid[l], l, t_lo, t_hi, candidates);
  }
  const std::vector<Candidate> kept = select_top_n(std::move(candidates), config.max_features);

  // Smoothing only around the kept features: the orientation patch and every
  // BRIEF test lie within kOrientRadius of the feature in x and in y.
  std::vector<std::vector<Pixel>> centres(kLevels);
  for (const Candidate& c : kept) centres[c.level].push_back({c.x, c.y});
  std::vector<GreyImage> smoothed(kLevels);
  std::vector<TestOffsets> rsbrief(kLevels);
  for (int l = 0; l < kLevels; ++l) {
    if (centres[l].empty()) continue;
    smoothed[l] = smooth_image_near(*pyramid[l], centres[l], tables::kOrientRadius);
    rsbrief[l] = test_offsets(tables::kRsBriefTests, smoothed[l].width);
  }
  std::vector<Feature> features;
  features.reserve(kept.size());
  for (const Candidate& c : kept)
    features.push_back(describe(smoothed[c.level], rsbrief[c.level], c, config.descriptor));
  return features;
}

}  // namespace eslam
