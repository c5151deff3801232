#include "slam/golden_front_end.h"

namespace eslam::slam {

std::vector<Feature> GoldenFrontEnd::extract(const GreyImage& image) {
  return extract_features(image, config_);
}

std::vector<MatchResult> GoldenFrontEnd::match(const std::vector<Descriptor>& queries,
                                               const std::vector<Descriptor>& map) {
  return match_descriptors(queries, map);
}

std::string GoldenFrontEnd::name() const {
  return config_.descriptor == DescriptorKind::kRsBrief ? "golden/rsbrief" : "golden/orb";
}

}  // namespace eslam::slam
