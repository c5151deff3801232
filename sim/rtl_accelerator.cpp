#include "sim/rtl_accelerator.h"

#include <stdexcept>

#include <verilated_fst_c.h>

#include "Veslam_top.h"
#include "common/tables.h"
#include "driver/accelerator.h"
#include "feature/pyramid.h"
#include "io/records.h"
#include "sim/axi_lite_master.h"
#include "sim/axi_mem.h"
#include "sim/sim_ctrl.h"

namespace eslam::sim {
namespace {

constexpr uint32_t kImageBytes = tables::kImageMaxWidth * tables::kImageMaxHeight;
constexpr uint32_t kResultBytes = tables::kMaxFeatures * tables::kFeatureRecordBytes;

uint32_t stride8(int w) { return (static_cast<uint32_t>(w) + 7u) / 8u * 8u; }

AxiMemConfig memory_config(const RtlOptions& o) {
  AxiMemConfig c;
  c.read_latency = o.read_latency;
  c.write_latency = o.read_latency / 2 + 1;
  c.stalls = AxiStalls::all(o.stall);
  c.seed = o.seed;
  return c;
}

}  // namespace

uint32_t scratch_bytes(int width, int height) {
  uint32_t total = 0;
  for (int l = 1; l < tables::kPyramidLevels; ++l) {
    width = next_level_extent(width);
    height = next_level_extent(height);
    total += stride8(width) * static_cast<uint32_t>(height);
  }
  return total;
}

struct RtlAccelerator::Impl {
  explicit Impl(const RtlOptions& o)
      : sim("top", !o.trace_path.empty()), mem(memory_config(o)), bus(sim) {
    if (!o.trace_path.empty()) {
      trace = std::make_unique<VerilatedFstC>();
      sim.top().trace(trace.get(), 99);
      trace->open(o.trace_path.c_str());
      if (!trace->isOpen()) throw std::runtime_error("cannot write the trace " + o.trace_path);
      sim.on_edge([this](uint64_t t) { trace->dump(t); });
    }
    mem.add_region(kImageBase, kImageBytes);
    mem.add_region(kScratchBase, scratch_bytes(tables::kImageMaxWidth, tables::kImageMaxHeight));
    mem.add_region(kResultBase, kResultBytes);
    mem.connect(axi_read_port(sim.top()));
    mem.connect(axi_write_port(sim.top()));
    mem.attach(sim);
    sim.reset();
    driver.check_device();
  }

  ~Impl() {
    if (trace) trace->close();
  }

  SimCtrl<Veslam_top> sim;
  std::unique_ptr<VerilatedFstC> trace;
  AxiMem mem;
  SimBus<Veslam_top> bus;
  driver::Accelerator driver{bus};
};

RtlAccelerator::RtlAccelerator(const RtlOptions& options) : impl_(std::make_unique<Impl>(options)) {}
RtlAccelerator::~RtlAccelerator() = default;

uint64_t RtlAccelerator::cycles_simulated() const { return impl_->sim.cycle(); }

RtlRun RtlAccelerator::extract(const GreyImage& image, const ExtractorConfig& config) {
  if (config.descriptor != DescriptorKind::kRsBrief)
    throw std::runtime_error("the accelerator computes RS-BRIEF only; use --descriptor rsbrief");
  check_image_size(image.width, image.height);
  const uint32_t stride = stride8(image.width);
  for (int y = 0; y < image.height; ++y)
    impl_->mem.write(kImageBase + static_cast<uint32_t>(y) * stride, image.row(y),
                     static_cast<size_t>(image.width));

  driver::ExtractionConfig c;
  c.image_base = kImageBase;
  c.image_stride = stride;
  c.image_width = static_cast<uint32_t>(image.width);
  c.image_height = static_cast<uint32_t>(image.height);
  c.scratch_base = kScratchBase;
  c.scratch_size = scratch_bytes(image.width, image.height);
  c.result_base = kResultBase;
  c.result_size = static_cast<uint32_t>(config.max_features) * tables::kFeatureRecordBytes;
  c.fast_threshold = static_cast<uint32_t>(config.fast_threshold);
  c.fast_threshold_low = static_cast<uint32_t>(config.fast_threshold_low);
  c.max_features = static_cast<uint32_t>(config.max_features);
  driver::WaitBudget budget;
  budget.cycles = 20'000'000;  // 25x a 1280x1024 frame
  const driver::RunResult r = impl_->driver.run(c, budget);

  RtlRun out;
  out.cycles = r.cycles;
  const std::vector<uint8_t> bytes =
      impl_->mem.read(kResultBase, static_cast<size_t>(r.feature_count) * tables::kFeatureRecordBytes);
  for (uint32_t i = 0; i < r.feature_count; ++i) {
    FeatureRecord rec{};
    std::copy(bytes.begin() + tables::kFeatureRecordBytes * i,
              bytes.begin() + tables::kFeatureRecordBytes * (i + 1), rec.begin());
    out.features.push_back(unpack_feature(rec));
  }
  return out;
}

}  // namespace eslam::sim
