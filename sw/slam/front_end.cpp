#include "slam/front_end.h"

#include <stdexcept>

#include "feature/pyramid.h"
#include "slam/golden_front_end.h"
#include "slam/opencv_front_end.h"

namespace eslam::slam {

Pixel FrontEnd::to_level0(const Feature& f) const {
  return {static_cast<double>(level0_index(f.x, f.level)),
          static_cast<double>(level0_index(f.y, f.level))};
}

std::vector<MatchResult> FrontEnd::match_guided(const std::vector<Feature>& features,
                                                const std::vector<GuidedEntry>& map,
                                                const GuidedConfig& config) {
  return eslam::match_guided(guided_queries(features), map, config);
}

std::unique_ptr<FrontEnd> make_front_end(const std::string& backend,
                                         const ExtractorConfig& config) {
  if (backend == "golden") return std::make_unique<GoldenFrontEnd>(config);
  if (backend == "opencv") return std::make_unique<OpenCvFrontEnd>(config);
  throw std::runtime_error("unknown front end '" + backend + "': use golden or opencv");
}

}  // namespace eslam::slam
