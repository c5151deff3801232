// The golden model as front end: extract_features (feature/extractor.h) and
// match_descriptors (match/brief_matcher.h), bit for bit what the accelerator
// computes. Stateless, so FE and FM may run on different threads.
#pragma once

#include "slam/front_end.h"

namespace eslam::slam {

class GoldenFrontEnd : public FrontEnd {
 public:
  using FrontEnd::FrontEnd;

  std::vector<Feature> extract(const GreyImage& image) override;
  std::vector<MatchResult> match(const std::vector<Descriptor>& queries,
                                 const std::vector<Descriptor>& map) override;
  std::string name() const override;
};

}  // namespace eslam::slam
