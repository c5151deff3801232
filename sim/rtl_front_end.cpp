#include "sim/rtl_front_end.h"

namespace eslam::sim {

RtlFrontEnd::RtlFrontEnd(const ExtractorConfig& config, const RtlOptions& options)
    : config_(config), accelerator_(options) {}

std::vector<Feature> RtlFrontEnd::extract(const GreyImage& image) {
  const std::lock_guard<std::mutex> lock(mutex_);
  RtlRun run = accelerator_.extract(image, config_);
  last_cycles_ = run.cycles;
  totals_.fe_cycles += run.cycles;
  ++totals_.fe_calls;
  return std::move(run.features);
}

std::vector<MatchResult> RtlFrontEnd::match(const std::vector<Descriptor>& queries,
                                            const std::vector<Descriptor>& map) {
  const std::lock_guard<std::mutex> lock(mutex_);
  RtlMatchRun run = accelerator_.match(queries, map);
  last_cycles_ = run.cycles;
  totals_.fm_cycles += run.cycles;
  ++totals_.fm_calls;
  return std::move(run.matches);
}

uint64_t RtlFrontEnd::last_cycles() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_cycles_;
}

slam::CycleTotals RtlFrontEnd::cycle_totals() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return totals_;
}

}  // namespace eslam::sim
