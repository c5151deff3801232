#include "slam/front_end.h"

#include <stdexcept>

#include "feature/pyramid.h"
#include "slam/golden_front_end.h"
#include "slam/opencv_front_end.h"

namespace eslam::slam {

Pixel FrontEnd::to_level0(const Feature& f) const {
  int x = f.x;
  int y = f.y;
  for (int l = f.level; l > 0; --l) {
    x = level_source_index(x);
    y = level_source_index(y);
  }
  return {static_cast<double>(x), static_cast<double>(y)};
}

std::vector<MatchResult> FrontEnd::match_guided(const std::vector<Feature>& features,
                                                const std::vector<GuidedEntry>& map,
                                                const GuidedConfig& config) {
  std::vector<GuidedQuery> queries;
  queries.reserve(features.size());
  for (const Feature& f : features) queries.push_back(guided_query(f));
  return eslam::match_guided(queries, map, config);
}

std::unique_ptr<FrontEnd> make_front_end(const std::string& backend,
                                         const ExtractorConfig& config) {
  if (backend == "golden") return std::make_unique<GoldenFrontEnd>(config);
  if (backend == "opencv") return std::make_unique<OpenCvFrontEnd>(config);
  throw std::runtime_error("unknown front end '" + backend + "': use golden or opencv");
}

}  // namespace eslam::slam
