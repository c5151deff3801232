#include "slam/accelerator_front_end.h"

#include <utility>

namespace eslam::slam {

std::vector<Feature> AcceleratorFrontEnd::extract(const GreyImage& image) {
  const std::lock_guard<std::mutex> lock(mutex_);
  driver::Extraction run = session().extract(image, config_);
  last_cycles_ = run.cycles;
  totals_.fe_cycles += run.cycles;
  ++totals_.fe_calls;
  return std::move(run.features);
}

std::vector<MatchResult> AcceleratorFrontEnd::match(const std::vector<Descriptor>& queries,
                                                    const std::vector<Descriptor>& map) {
  const std::lock_guard<std::mutex> lock(mutex_);
  driver::Matching run = session().match(queries, map);
  last_cycles_ = run.cycles;
  totals_.fm_cycles += run.cycles;
  ++totals_.fm_calls;
  return std::move(run.matches);
}

uint64_t AcceleratorFrontEnd::last_cycles() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_cycles_;
}

CycleTotals AcceleratorFrontEnd::cycle_totals() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return totals_;
}

}  // namespace eslam::slam
