#include "board/fpga_front_end.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "common/tables.h"
#include "driver/buffers.h"
#include "io/records.h"

namespace eslam::board {
namespace t = eslam::tables;

namespace {

constexpr uint32_t kMatchBytes = t::kMaxFeatures * t::kMatchRecordBytes;

}  // namespace

FpgaFrontEnd::FpgaFrontEnd(const ExtractorConfig& config, const BoardOptions& options)
    : config_(config), options_(options) {
  if (config.descriptor != DescriptorKind::kRsBrief)
    throw std::runtime_error("the accelerator computes RS-BRIEF only; use --descriptor rsbrief");
  bus_ = std::make_unique<driver::UioBus>(options.bus);
  // The whole u-dma-buf: the map takes everything behind the fixed parts.
  BoardDma dma = open_board_dma(options.dma_device, options.dma);
  dma_ = std::move(dma.buffer);
  layout_ = dma.layout;
  device_ = std::make_unique<driver::Accelerator>(*bus_);
  device_->check_device();
}

uint64_t FpgaFrontEnd::last_cycles() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return last_cycles_;
}

slam::CycleTotals FpgaFrontEnd::cycle_totals() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return totals_;
}

std::vector<Feature> FpgaFrontEnd::extract(const GreyImage& image) {
  const std::lock_guard<std::mutex> lock(mutex_);
  check_image_size(image.width, image.height);
  const uint32_t stride = driver::padded_stride(image.width);
  for (int y = 0; y < image.height; ++y)
    std::memcpy(dma_->data() + layout_.image + static_cast<size_t>(y) * stride, image.row(y),
                static_cast<size_t>(image.width));
  dma_->sync_for_device(layout_.image, static_cast<size_t>(stride) * image.height);

  driver::ExtractionConfig c;
  const uint32_t base = dma_->bus_addr();
  c.image_base = base + layout_.image;
  c.image_stride = stride;
  c.image_width = static_cast<uint32_t>(image.width);
  c.image_height = static_cast<uint32_t>(image.height);
  c.scratch_base = base + layout_.scratch;
  c.scratch_size = driver::scratch_bytes(image.width, image.height);
  c.result_base = base + layout_.result;
  c.result_size = static_cast<uint32_t>(config_.max_features) * t::kFeatureRecordBytes;
  c.fast_threshold = static_cast<uint32_t>(config_.fast_threshold);
  c.fast_threshold_low = static_cast<uint32_t>(config_.fast_threshold_low);
  c.max_features = static_cast<uint32_t>(config_.max_features);
  driver::WaitBudget budget;
  budget.time = options_.timeout;
  const driver::RunResult r = device_->run(c, budget);
  last_cycles_ = r.cycles;
  totals_.fe_cycles += r.cycles;
  ++totals_.fe_calls;

  const size_t bytes = static_cast<size_t>(r.feature_count) * t::kFeatureRecordBytes;
  dma_->sync_for_cpu(layout_.result, bytes);
  std::vector<Feature> out;
  out.reserve(r.feature_count);
  for (uint32_t i = 0; i < r.feature_count; ++i) {
    FeatureRecord rec{};
    std::memcpy(rec.data(), dma_->data() + layout_.result + size_t{i} * t::kFeatureRecordBytes,
                rec.size());
    out.push_back(unpack_feature(rec));
  }
  return out;
}

std::vector<MatchResult> FpgaFrontEnd::match(const std::vector<Descriptor>& queries,
                                             const std::vector<Descriptor>& map) {
  const std::lock_guard<std::mutex> lock(mutex_);
  layout_.check_map(map.size(), options_.dma_device);
  for (size_t j = 0; j < map.size(); ++j)
    std::memcpy(dma_->data() + layout_.map + j * t::kDescriptorBytes, map[j].data(), map[j].size());
  dma_->sync_for_device(layout_.map, map.size() * t::kDescriptorBytes);

  const uint32_t base = dma_->bus_addr();
  std::vector<MatchResult> out;
  out.reserve(queries.size());
  last_cycles_ = 0;
  size_t first = 0;
  do {
    const size_t n = std::min<size_t>(queries.size() - first, t::kMaxFeatures);
    for (size_t k = 0; k < n; ++k)
      std::memcpy(dma_->data() + layout_.query + k * t::kDescriptorBytes, queries[first + k].data(),
                  t::kDescriptorBytes);
    dma_->sync_for_device(layout_.query, n * t::kDescriptorBytes);
    driver::MatchConfig c;
    c.source = driver::QuerySource::kMemory;
    c.map_base = base + layout_.map;
    c.map_count = static_cast<uint32_t>(map.size());
    c.query_base = base + layout_.query;
    c.query_count = static_cast<uint32_t>(n);
    c.result_base = base + layout_.match;
    c.result_size = kMatchBytes;
    driver::WaitBudget budget;
    budget.time = options_.timeout;
    const driver::MatchRunResult r = device_->run_match(c, budget);
    if (r.match_count != n)
      throw std::runtime_error("the matcher wrote " + std::to_string(r.match_count) +
                               " records for " + std::to_string(n) + " queries");
    last_cycles_ += r.cycles;
    totals_.fm_cycles += r.cycles;
    dma_->sync_for_cpu(layout_.match, n * t::kMatchRecordBytes);
    for (size_t k = 0; k < n; ++k) {
      MatchRecord rec{};
      std::memcpy(rec.data(), dma_->data() + layout_.match + k * t::kMatchRecordBytes, rec.size());
      out.push_back(unpack_match(rec));
    }
    first += n;
  } while (first < queries.size());
  ++totals_.fm_calls;
  return out;
}

}  // namespace eslam::board
