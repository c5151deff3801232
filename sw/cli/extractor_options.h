// The extractor options that 'eslam extract' and 'eslam sim' share:
// --features N, --threshold T and --threshold-low T, with the same ranges
// and defaults (the accelerator's reset values).
#pragma once

#include <algorithm>

#include "cli/args.h"
#include "common/tables.h"
#include "feature/extractor.h"

namespace eslam::cli {

// The configuration these options give (the descriptor stays RS-BRIEF);
// throws UsageError for a value out of range. --threshold-low defaults to the
// fallback threshold, capped by --threshold, and may not exceed --threshold.
inline ExtractorConfig extractor_config(const Args& args) {
  ExtractorConfig config;
  config.max_features = args.get_int("features", config.max_features, 1, tables::kMaxFeatures);
  config.fast_threshold = args.get_int("threshold", config.fast_threshold, 0, 255);
  config.fast_threshold_low = args.get_int(
      "threshold-low", std::min(config.fast_threshold_low, config.fast_threshold), 0,
      config.fast_threshold);
  return config;
}

}  // namespace eslam::cli
