#include "driver/frame_session.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/tables.h"
#include "driver/buffers.h"
#include "feature/rank_order.h"
#include "io/records.h"

namespace eslam::driver {
namespace t = eslam::tables;

ExtractionConfig extraction_config(const BufferMap& buffers, const GreyImage& image,
                                   const ExtractorConfig& config) {
  ExtractionConfig c;
  c.image_base = buffers.image;
  c.image_stride = padded_stride(image.width);
  c.image_width = static_cast<uint32_t>(image.width);
  c.image_height = static_cast<uint32_t>(image.height);
  c.scratch_base = buffers.scratch;
  c.scratch_size = scratch_bytes(image.width, image.height);
  c.result_base = buffers.result;
  c.result_size = static_cast<uint32_t>(config.max_features) * t::kFeatureRecordBytes;
  c.fast_threshold = static_cast<uint32_t>(config.fast_threshold);
  c.fast_threshold_low = static_cast<uint32_t>(config.fast_threshold_low);
  c.max_features = static_cast<uint32_t>(config.max_features);
  return c;
}

FrameSession::FrameSession(Accelerator& device, DeviceMemory& memory, BufferMap buffers,
                           RunBudgets budgets)
    : device_(device), memory_(memory), buffers_(std::move(buffers)), budgets_(std::move(budgets)) {}

void FrameSession::write_image(const GreyImage& image, const ExtractorConfig& config) {
  if (config.descriptor != DescriptorKind::kRsBrief)
    throw std::runtime_error("the accelerator computes RS-BRIEF only; use --descriptor rsbrief");
  check_image_size(image.width, image.height);
  const uint32_t stride = padded_stride(image.width);
  for (int y = 0; y < image.height; ++y)
    memory_.write(buffers_.image + static_cast<uint32_t>(y) * stride, image.row(y),
                  static_cast<size_t>(image.width));
  memory_.to_device(buffers_.image, static_cast<size_t>(stride) * image.height);
}

void FrameSession::write_map(const std::vector<Descriptor>& map) {
  buffers_.check_map(map.size());
  for (size_t j = 0; j < map.size(); ++j)
    memory_.write(buffers_.map + static_cast<uint32_t>(j * t::kDescriptorBytes), map[j].data(),
                  map[j].size());
  memory_.to_device(buffers_.map, map.size() * t::kDescriptorBytes);
}

MatchConfig FrameSession::match_config(size_t map_size, QuerySource source, size_t queries) const {
  MatchConfig c;
  c.source = source;
  c.map_base = buffers_.map;
  c.map_stride = t::kDescriptorBytes;
  c.map_count = static_cast<uint32_t>(map_size);
  c.query_base = buffers_.query;
  c.query_stride = t::kDescriptorBytes;
  c.query_count = static_cast<uint32_t>(queries);
  c.result_base = buffers_.match;
  c.result_size = t::kMaxFeatures * t::kMatchRecordBytes;
  return c;
}

namespace {

// The `count` records at `base`, made visible to the CPU and unpacked.
template <typename Record, typename T>
std::vector<T> read_records(DeviceMemory& memory, uint32_t base, uint32_t count,
                            T (*unpack)(const Record&)) {
  memory.to_cpu(base, size_t{count} * sizeof(Record));
  std::vector<T> out;
  out.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    Record rec{};
    memory.read(base + static_cast<uint32_t>(i * sizeof(Record)), rec.data(), rec.size());
    out.push_back(unpack(rec));
  }
  return out;
}

}  // namespace

std::vector<Feature> FrameSession::read_features(uint32_t count) {
  return read_records(memory_, buffers_.result, count, unpack_feature);
}

std::vector<MatchResult> FrameSession::read_matches(uint32_t count) {
  return read_records(memory_, buffers_.match, count, unpack_match);
}

Extraction FrameSession::extract(const GreyImage& image, const ExtractorConfig& config) {
  write_image(image, config);
  const RunResult r = device_.run(extraction_config(buffers_, image, config), budgets_.extraction);
  Extraction out;
  out.cycles = r.cycles;
  // The device writes its heap's slots in order; the spec's is rank order.
  out.features = in_rank_order(read_features(r.feature_count));
  return out;
}

Matching FrameSession::match(const std::vector<Descriptor>& queries,
                             const std::vector<Descriptor>& map) {
  write_map(map);
  Matching out;
  out.matches.reserve(queries.size());
  size_t first = 0;
  do {
    const size_t n = std::min<size_t>(queries.size() - first, t::kMaxFeatures);
    for (size_t k = 0; k < n; ++k)
      memory_.write(buffers_.query + static_cast<uint32_t>(k * t::kDescriptorBytes),
                    queries[first + k].data(), queries[first + k].size());
    memory_.to_device(buffers_.query, n * t::kDescriptorBytes);
    const MatchRunResult r = device_.run_match(match_config(map.size(), QuerySource::kMemory, n),
                                               budgets_.match(n, map.size()));
    if (r.match_count != n)
      throw std::runtime_error("the matcher wrote " + std::to_string(r.match_count) +
                               " records for " + std::to_string(n) + " queries");
    std::vector<MatchResult> part = read_matches(r.match_count);
    out.matches.insert(out.matches.end(), part.begin(), part.end());
    out.cycles += r.cycles;
    first += n;
  } while (first < queries.size());
  return out;
}

FrameRun FrameSession::extract_and_match(const GreyImage& image, const ExtractorConfig& config,
                                         const std::vector<Descriptor>& map) {
  write_image(image, config);
  write_map(map);
  return run_frame(image, config, match_config(map.size(), QuerySource::kExtractor, 0), map.size());
}

namespace {

// The guided registers of a MatchConfig (map entries, feature-record queries).
void set_guided(MatchConfig& m, const GuidedConfig& g) {
  m.guided = true;
  m.map_stride = t::kGuidedEntryBytes;
  m.query_stride = t::kFeatureRecordBytes;
  m.cell_shift = static_cast<uint32_t>(g.grid.cell_shift);
  m.cells_x = static_cast<uint32_t>(g.grid.cells_x);
  m.cells_y = static_cast<uint32_t>(g.grid.cells_y);
  m.radius = g.radius;
}

}  // namespace

void FrameSession::write_guided_map(const std::vector<GuidedEntry>& map) {
  if (map.size() > static_cast<size_t>(t::kMatchCacheSize))
    throw std::runtime_error("a guided map of " + std::to_string(map.size()) +
                             " entries exceeds the matcher's cache of " +
                             std::to_string(t::kMatchCacheSize) + "; keep the nearest points");
  // The map buffer holds check_map's descriptors of 32 bytes: as many bytes.
  buffers_.check_map((map.size() * t::kGuidedEntryBytes + t::kDescriptorBytes - 1) /
                     t::kDescriptorBytes);
  for (size_t j = 0; j < map.size(); ++j) {
    const GuidedEntryRecord rec = pack_guided_entry(map[j]);
    memory_.write(buffers_.map + static_cast<uint32_t>(j * t::kGuidedEntryBytes), rec.data(),
                  rec.size());
  }
  memory_.to_device(buffers_.map, map.size() * t::kGuidedEntryBytes);
}

Matching FrameSession::match_guided(const std::vector<Feature>& queries,
                                    const std::vector<GuidedEntry>& map,
                                    const GuidedConfig& config) {
  if (queries.size() > static_cast<size_t>(t::kMaxFeatures))
    throw std::runtime_error("guided matching takes at most " + std::to_string(t::kMaxFeatures) +
                             " queries a run, not " + std::to_string(queries.size()));
  write_guided_map(map);
  for (size_t k = 0; k < queries.size(); ++k) {
    const FeatureRecord rec = pack_feature(queries[k]);
    memory_.write(buffers_.result + static_cast<uint32_t>(k * t::kFeatureRecordBytes), rec.data(),
                  rec.size());
  }
  memory_.to_device(buffers_.result, queries.size() * t::kFeatureRecordBytes);
  MatchConfig m = match_config(map.size(), QuerySource::kMemory, queries.size());
  set_guided(m, config);
  m.query_base = buffers_.result;
  const MatchRunResult r = device_.run_match(m, budgets_.match(queries.size(), map.size()));
  if (r.match_count != queries.size())
    throw std::runtime_error("the matcher wrote " + std::to_string(r.match_count) +
                             " records for " + std::to_string(queries.size()) + " queries");
  Matching out;
  out.matches = read_matches(r.match_count);
  out.cycles = r.cycles;
  return out;
}

FrameRun FrameSession::extract_and_match_guided(const GreyImage& image,
                                                const ExtractorConfig& config,
                                                const std::vector<GuidedEntry>& map,
                                                const GuidedConfig& config_guided) {
  write_image(image, config);
  write_guided_map(map);
  MatchConfig m = match_config(map.size(), QuerySource::kExtractor, 0);
  set_guided(m, config_guided);
  return run_frame(image, config, m, map.size());
}

FrameRun FrameSession::run_frame(const GreyImage& image, const ExtractorConfig& config,
                                 const MatchConfig& match, size_t map_size) {
  device_.configure(extraction_config(buffers_, image, config));
  device_.configure_match(match);
  device_.start_match();
  // One run: the extraction, then the matching of its features.
  WaitBudget budget = budgets_.match(t::kMaxFeatures, map_size);
  budget.cycles += budgets_.extraction.cycles;
  budget.time += budgets_.extraction.time;
  device_.wait_match_done(budget);
  device_.wait_done(budget);  // done before the matcher: returns at once

  FrameRun out;
  const RunResult e = device_.result();
  out.extraction.cycles = e.cycles;
  const std::vector<Feature> features = read_features(e.feature_count);
  const MatchRunResult m = device_.match_result();
  out.matching.cycles = m.cycles;
  if (m.match_count != features.size())
    throw std::runtime_error("the matcher wrote " + std::to_string(m.match_count) +
                             " records for the extraction's " + std::to_string(features.size()) +
                             " features");
  // The device writes features and their matches in its heap's slot order; the
  // spec's is rank order, for both lists alike.
  const std::vector<uint32_t> order = rank_permutation(features);
  out.extraction.features = permuted(features, order);
  out.matching.matches = permuted(read_matches(m.match_count), order);
  return out;
}

}  // namespace eslam::driver
