#include "slam/accelerator_front_end.h"

#include <utility>

namespace eslam::slam {

std::vector<Feature> AcceleratorFrontEnd::extract(const GreyImage& image) {
  const std::lock_guard<std::mutex> lock(mutex_);
  driver::Extraction run = session().extract(image, config_);
  count(run.cycles, totals_.fe_cycles, totals_.fe_calls);
  return std::move(run.features);
}

std::vector<MatchResult> AcceleratorFrontEnd::match(const std::vector<Descriptor>& queries,
                                                    const std::vector<Descriptor>& map) {
  const std::lock_guard<std::mutex> lock(mutex_);
  driver::Matching run = session().match(queries, map);
  count(run.cycles, totals_.fm_cycles, totals_.fm_calls);
  totals_.fm_call_cycles.push_back(run.cycles);
  return std::move(run.matches);
}

std::vector<MatchResult> AcceleratorFrontEnd::match_guided(const std::vector<Feature>& features,
                                                           const std::vector<GuidedEntry>& map,
                                                           const GuidedConfig& config) {
  const std::lock_guard<std::mutex> lock(mutex_);
  driver::Matching run = session().match_guided(features, map, config);
  count(run.cycles, totals_.fm_cycles, totals_.fm_calls);
  totals_.fm_call_cycles.push_back(run.cycles);
  return std::move(run.matches);
}

void AcceleratorFrontEnd::count(uint32_t cycles, uint64_t& total, uint64_t& calls) {
  last_cycles_ = cycles;
  total += cycles;
  ++calls;
  totals_.register_accesses = session().register_accesses();
  totals_.status_polls = session().status_polls();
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
