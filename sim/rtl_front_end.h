// RtlFrontEnd: the verilated accelerator as the SLAM's front end (the `rtl`
// back end of `eslam run`): FE is one extraction on eslam_top, FM one
// matching-only run of its BRIEF Matcher, both through the register-level
// driver, so the trajectory equals the golden back end's bit for bit while
// last_cycles() reports what the hardware would take.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "feature/extractor.h"
#include "sim/rtl_accelerator.h"
#include "slam/front_end.h"

namespace eslam::sim {

class RtlFrontEnd : public slam::FrontEnd {
 public:
  RtlFrontEnd(const ExtractorConfig& config, const RtlOptions& options);

  std::vector<Feature> extract(const GreyImage& image) override;
  std::vector<MatchResult> match(const std::vector<Descriptor>& queries,
                                 const std::vector<Descriptor>& map) override;
  std::string name() const override { return "rtl"; }
  uint64_t last_cycles() const override;

  slam::CycleTotals cycle_totals() const override;

 private:
  ExtractorConfig config_;
  mutable std::mutex mutex_;  // one device: the pipeline's threads take turns
  RtlAccelerator accelerator_;
  uint64_t last_cycles_ = 0;
  slam::CycleTotals totals_;
};

}  // namespace eslam::sim
