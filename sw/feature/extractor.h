// The ORB Extractor golden model: what the accelerator writes for one frame,
// bit for bit (docs/spec.md). Stages, per pyramid level:
//   FAST-9 (fast.h) -> Harris score (harris.h) -> 3x3 NMS (nms.h)
// then over the whole pyramid the N best by score (top_n.h), and for those
//   smoothing (smooth.h) -> orientation (orientation.h) -> descriptor (descriptor.h).
// The accelerator computes descriptors for every NMS survivor before the heap
// filters them (the paper's rescheduling); the result is the same, because a
// descriptor never changes which features are kept.
#pragma once

#include <vector>

#include "common/image.h"
#include "feature/feature.h"

namespace eslam {

struct ExtractorConfig {
  int fast_threshold = 20;     // main FAST threshold, 0..255
  int fast_threshold_low = 7;  // fallback threshold, 0..fast_threshold (equal: no fallback)
  int max_features = 1024;  // 1..tables::kMaxFeatures
  DescriptorKind descriptor = DescriptorKind::kRsBrief;
};

// Throws std::runtime_error for an image size outside the accelerator's range
// or a configuration value out of range. Features come in rank order (top_n.h):
// strong before weak, then score descending, then level, y, x.
std::vector<Feature> extract_features(const GreyImage& image, const ExtractorConfig& config);

// What the accelerator's per-level pipeline hands to the heap for one level
// image: every NMS survivor in the feature area, in raster order, with its
// orientation and descriptor (config.fast_threshold_low is always used, as the
// hardware evaluates both thresholds in one pass). The heap's input.
std::vector<Feature> level_features(const GreyImage& level_image, int level,
                                    const ExtractorConfig& config);

// Level scale factor 1.2^level, for mapping coordinates back to level 0.
double level_scale(int level);

}  // namespace eslam
