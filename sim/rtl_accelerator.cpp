#include "sim/rtl_accelerator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <verilated_fst_c.h>

#include "Veslam_top.h"
#include "common/tables.h"
#include "driver/accelerator.h"
#include "driver/buffers.h"
#include "io/records.h"
#include "sim/axi_lite_master.h"
#include "sim/axi_mem.h"
#include "sim/sim_ctrl.h"

namespace eslam::sim {
namespace {

constexpr uint32_t kImageBytes = tables::kImageMaxWidth * tables::kImageMaxHeight;
constexpr uint32_t kResultBytes = tables::kMaxFeatures * tables::kFeatureRecordBytes;
constexpr uint32_t kQueryBytes = tables::kMaxFeatures * tables::kDescriptorBytes;
constexpr uint32_t kMatchResultBytes = tables::kMaxFeatures * tables::kMatchRecordBytes;


AxiMemConfig memory_config(const RtlOptions& o) {
  AxiMemConfig c;
  c.read_latency = o.read_latency;
  c.write_latency = o.read_latency / 2 + 1;
  c.stalls = AxiStalls::all(o.stall);
  c.seed = o.seed;
  return c;
}

}  // namespace


struct RtlAccelerator::Impl {
  explicit Impl(const RtlOptions& o)
      : sim("top", !o.trace_path.empty() || o.activity), mem(memory_config(o)), bus(sim) {
    if (o.activity) {
      activity = std::make_unique<VerilatedFstC>();
      sim.top().trace(activity.get(), 99);
      sim.on_edge([this](uint64_t t) {
        if (activity->isOpen() && t >= 2 * activity_from && t <= 2 * activity_to) {
          activity->dump(t);
          activity_last = t;
        }
      });
    }
    if (!o.trace_path.empty()) {
      trace = std::make_unique<VerilatedFstC>();
      sim.top().trace(trace.get(), 99);
      trace->open(o.trace_path.c_str());
      if (!trace->isOpen()) throw std::runtime_error("cannot write the trace " + o.trace_path);
      sim.on_edge([this](uint64_t t) { trace->dump(t); });
    }
    mem.add_region(kImageBase, kImageBytes);
    mem.add_region(kScratchBase, driver::scratch_bytes(tables::kImageMaxWidth, tables::kImageMaxHeight));
    mem.add_region(kResultBase, kResultBytes);
    mem.add_region(kMapBase, uint64_t{kMaxMapDescriptors} * tables::kDescriptorBytes);
    mem.add_region(kQueryBase, kQueryBytes);
    mem.add_region(kMatchResultBase, kMatchResultBytes);
    mem.connect(axi_read_port(sim.top()));
    mem.connect(axi_write_port(sim.top()));
    mem.attach(sim);
    sim.reset();
    driver.check_device();
  }

  ~Impl() {
    if (trace) trace->close();
    if (activity && activity->isOpen()) activity->close();
  }

  std::vector<Feature> read_features(uint32_t count) {
    const std::vector<uint8_t> bytes =
        mem.read(kResultBase, static_cast<size_t>(count) * tables::kFeatureRecordBytes);
    std::vector<Feature> out;
    for (uint32_t i = 0; i < count; ++i) {
      FeatureRecord rec{};
      std::copy(bytes.begin() + tables::kFeatureRecordBytes * i,
                bytes.begin() + tables::kFeatureRecordBytes * (i + 1), rec.begin());
      out.push_back(unpack_feature(rec));
    }
    return out;
  }

  // Checks the request and writes the image at kImageBase, rows padded.
  void write_image(const GreyImage& image, const ExtractorConfig& config) {
    if (config.descriptor != DescriptorKind::kRsBrief)
      throw std::runtime_error("the accelerator computes RS-BRIEF only; use --descriptor rsbrief");
    check_image_size(image.width, image.height);
    const uint32_t stride = driver::padded_stride(image.width);
    for (int y = 0; y < image.height; ++y)
      mem.write(kImageBase + static_cast<uint32_t>(y) * stride, image.row(y),
                static_cast<size_t>(image.width));
  }

  // Writes the map as a packed list at kMapBase.
  void write_map(const std::vector<Descriptor>& map) {
    if (map.size() > kMaxMapDescriptors)
      throw std::runtime_error("a map of " + std::to_string(map.size()) +
                               " descriptors exceeds the simulated map memory of " +
                               std::to_string(kMaxMapDescriptors) + " descriptors");
    for (size_t j = 0; j < map.size(); ++j)
      mem.write(kMapBase + static_cast<uint32_t>(j) * tables::kDescriptorBytes, map[j].data(),
                map[j].size());
  }

  driver::MatchConfig match_config(size_t map_size, driver::QuerySource source, size_t queries) {
    driver::MatchConfig c;
    c.source = source;
    c.map_base = kMapBase;
    c.map_stride = tables::kDescriptorBytes;
    c.map_count = static_cast<uint32_t>(map_size);
    c.query_base = kQueryBase;
    c.query_stride = tables::kDescriptorBytes;
    c.query_count = static_cast<uint32_t>(queries);
    c.result_base = kMatchResultBase;
    c.result_size = kMatchResultBytes;
    return c;
  }

  std::vector<MatchResult> read_matches(uint32_t count) {
    const std::vector<uint8_t> bytes =
        mem.read(kMatchResultBase, static_cast<size_t>(count) * tables::kMatchRecordBytes);
    std::vector<MatchResult> out;
    for (uint32_t i = 0; i < count; ++i) {
      MatchRecord rec{};
      std::copy(bytes.begin() + tables::kMatchRecordBytes * i,
                bytes.begin() + tables::kMatchRecordBytes * (i + 1), rec.begin());
      out.push_back(unpack_match(rec));
    }
    return out;
  }

  // Matching takes about 128 cycles a query for a 1024-entry tile.
  static driver::WaitBudget match_budget(size_t queries, size_t map_size) {
    driver::WaitBudget b;
    const uint64_t tiles = map_size / tables::kMatchCacheSize + 1;
    b.cycles = 1'000'000 + 4 * uint64_t{queries + 64} * (map_size / tables::kMatchLanes + 16) +
               20'000 * tiles;
    return b;
  }

  SimCtrl<Veslam_top> sim;
  std::unique_ptr<VerilatedFstC> trace;
  std::unique_ptr<VerilatedFstC> activity;  // the switching-activity window
  uint64_t activity_from = 0, activity_to = 0, activity_last = 0;  // cycles; last: half cycles
  bool activity_used = false;
  AxiMem mem;
  SimBus<Veslam_top> bus;
  driver::Accelerator driver{bus};
};

namespace {
// Checked before the model exists (a throw from Impl's body, with the model
// built, hangs in Verilator's scope teardown).
const RtlOptions& checked(const RtlOptions& o) {
  if (o.activity && !o.trace_path.empty())
    throw std::runtime_error("switching activity and a trace cannot be written in one run");
  return o;
}
}  // namespace

RtlAccelerator::RtlAccelerator(const RtlOptions& options)
    : impl_(std::make_unique<Impl>(checked(options))) {}
RtlAccelerator::~RtlAccelerator() = default;

uint64_t RtlAccelerator::cycles_simulated() const { return impl_->sim.cycle(); }

void RtlAccelerator::activity_begin(const std::string& fst_path, uint64_t from, uint64_t to) {
  Impl& m = *impl_;
  if (!m.activity) throw std::logic_error("activity_begin needs RtlOptions::activity");
  if (m.activity_used) throw std::logic_error("activity_begin: one window per accelerator");
  if (to <= from) throw std::invalid_argument("activity window: the end must follow the start");
  m.activity_used = true;
  const uint64_t now = m.sim.cycle();
  m.activity_from = now + from;
  m.activity_to = to > UINT64_MAX / 4 - now ? UINT64_MAX / 4 : now + to;
  m.activity->open(fst_path.c_str());
  if (!m.activity->isOpen()) throw std::runtime_error("cannot write " + fst_path);
  m.activity_last = 2 * now;
  if (from == 0) m.activity->dump(2 * now);  // the window's initial state
}

uint64_t RtlAccelerator::activity_end() {
  Impl& m = *impl_;
  if (!m.activity || !m.activity->isOpen()) return 0;
  m.activity->close();
  const uint64_t first = 2 * m.activity_from;
  return m.activity_last > first ? (m.activity_last - first) / 2 : 0;
}

AxiMem& RtlAccelerator::memory() { return impl_->mem; }
driver::Accelerator& RtlAccelerator::device() { return impl_->driver; }
driver::Bus& RtlAccelerator::bus() { return impl_->bus; }

void RtlAccelerator::system_reset() {
  impl_->mem.reset();
  impl_->sim.reset();
}

void RtlAccelerator::run_cycles(uint64_t n) {
  for (uint64_t i = 0; i < n; ++i) impl_->sim.tick();
}

namespace {

driver::ExtractionConfig extraction_config(const GreyImage& image, const ExtractorConfig& config) {
  driver::ExtractionConfig c;
  c.image_base = RtlAccelerator::kImageBase;
  c.image_stride = driver::padded_stride(image.width);
  c.image_width = static_cast<uint32_t>(image.width);
  c.image_height = static_cast<uint32_t>(image.height);
  c.scratch_base = RtlAccelerator::kScratchBase;
  c.scratch_size = driver::scratch_bytes(image.width, image.height);
  c.result_base = RtlAccelerator::kResultBase;
  c.result_size = static_cast<uint32_t>(config.max_features) * tables::kFeatureRecordBytes;
  c.fast_threshold = static_cast<uint32_t>(config.fast_threshold);
  c.fast_threshold_low = static_cast<uint32_t>(config.fast_threshold_low);
  c.max_features = static_cast<uint32_t>(config.max_features);
  return c;
}

}  // namespace

RtlMatchRun RtlAccelerator::match(const std::vector<Descriptor>& queries,
                                  const std::vector<Descriptor>& map) {
  impl_->write_map(map);
  RtlMatchRun out;
  size_t first = 0;
  do {
    const size_t n = std::min<size_t>(queries.size() - first, tables::kMaxFeatures);
    for (size_t k = 0; k < n; ++k)
      impl_->mem.write(kQueryBase + static_cast<uint32_t>(k) * tables::kDescriptorBytes,
                       queries[first + k].data(), queries[first + k].size());
    const driver::MatchRunResult r = impl_->driver.run_match(
        impl_->match_config(map.size(), driver::QuerySource::kMemory, n),
        Impl::match_budget(n, map.size()));
    if (r.match_count != n)
      throw std::runtime_error("the matcher wrote " + std::to_string(r.match_count) +
                               " records for " + std::to_string(n) + " queries");
    const std::vector<MatchResult> part = impl_->read_matches(r.match_count);
    out.matches.insert(out.matches.end(), part.begin(), part.end());
    out.cycles += r.cycles;
    first += n;
  } while (first < queries.size());
  return out;
}

RtlFrameRun RtlAccelerator::extract_and_match(const GreyImage& image, const ExtractorConfig& config,
                                              const std::vector<Descriptor>& map) {
  impl_->write_image(image, config);
  impl_->write_map(map);
  driver::Accelerator& d = impl_->driver;
  d.configure(extraction_config(image, config));
  d.configure_match(impl_->match_config(map.size(), driver::QuerySource::kExtractor, 0));
  d.start_match();
  driver::WaitBudget budget = Impl::match_budget(tables::kMaxFeatures, map.size());
  budget.cycles += 20'000'000;
  d.wait_match_done(budget);
  d.wait_done(budget);  // done before the matcher: returns at once

  RtlFrameRun out;
  const driver::RunResult e = d.result();
  out.extraction.cycles = e.cycles;
  out.extraction.features = impl_->read_features(e.feature_count);
  const driver::MatchRunResult m = d.match_result();
  out.matching.cycles = m.cycles;
  out.matching.matches = impl_->read_matches(m.match_count);
  return out;
}

RtlRun RtlAccelerator::extract(const GreyImage& image, const ExtractorConfig& config) {
  impl_->write_image(image, config);

  driver::WaitBudget budget;
  budget.cycles = 20'000'000;  // 25x a 1280x1024 frame
  const driver::RunResult r = impl_->driver.run(extraction_config(image, config), budget);

  RtlRun out;
  out.cycles = r.cycles;
  out.features = impl_->read_features(r.feature_count);
  return out;
}

}  // namespace eslam::sim
