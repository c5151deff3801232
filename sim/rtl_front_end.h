// RtlFrontEnd: the verilated accelerator as the SLAM's front end (the `rtl`
// back end of `eslam run`): FE is one extraction on eslam_top, FM one
// matching-only run of its BRIEF Matcher, both through the register-level
// driver and the record path the board takes (slam/accelerator_front_end.h),
// so the trajectory equals the golden back end's bit for bit while
// last_cycles() reports what the hardware would take.
#pragma once

#include <string>

#include "feature/extractor.h"
#include "sim/rtl_accelerator.h"
#include "slam/accelerator_front_end.h"

namespace eslam::sim {

class RtlFrontEnd : public slam::AcceleratorFrontEnd {
 public:
  RtlFrontEnd(const ExtractorConfig& config, const RtlOptions& options)
      : AcceleratorFrontEnd(config), accelerator_(options) {}

  std::string name() const override { return "rtl"; }

 protected:
  driver::FrameSession& session() override { return accelerator_.session(); }

 private:
  RtlAccelerator accelerator_;
};

}  // namespace eslam::sim
