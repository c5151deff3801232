// AcceleratorFrontEnd: the accelerator as the SLAM's front end, whichever
// back end carries it (the verilated model, sim/rtl_front_end.h; the board,
// sw/board/fpga_front_end.h). FE is one extraction, FM one matching-only run,
// both through the back end's driver::FrameSession (the one record and config
// path); it keeps the cycles of the last call and the totals. One device: the
// pipeline's threads take turns.
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "driver/frame_session.h"
#include "feature/extractor.h"
#include "slam/front_end.h"

namespace eslam::slam {

class AcceleratorFrontEnd : public FrontEnd {
 public:
  using FrontEnd::FrontEnd;

  std::vector<Feature> extract(const GreyImage& image) override;
  std::vector<MatchResult> match(const std::vector<Descriptor>& queries,
                                 const std::vector<Descriptor>& map) override;
  std::vector<MatchResult> match_guided(const std::vector<Feature>& features,
                                        const std::vector<GuidedEntry>& map,
                                        const GuidedConfig& config) override;
  uint64_t last_cycles() const override;
  CycleTotals cycle_totals() const override;

 protected:
  // The back end's session; called with the lock held.
  virtual driver::FrameSession& session() = 0;

 private:
  // One device run of `cycles` into the last call's count and a total, and the
  // register counters as the session has them after it.
  void count(uint32_t cycles, uint64_t& total, uint64_t& calls);

  mutable std::mutex mutex_;
  uint64_t last_cycles_ = 0;
  CycleTotals totals_;
};

}  // namespace eslam::slam
