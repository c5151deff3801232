#include "sim/rtl_accelerator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <verilated_fst_c.h>

#include "Veslam_top.h"
#include "common/tables.h"
#include "driver/accelerator.h"
#include "driver/buffers.h"
#include "driver/frame_session.h"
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

// The CPU's side of the simulated memory: straight into the model, no cache.
class SimMemory : public driver::DeviceMemory {
 public:
  explicit SimMemory(AxiMem& mem) : mem_(mem) {}
  void write(uint32_t addr, const uint8_t* data, size_t n) override { mem_.write(addr, data, n); }
  void read(uint32_t addr, uint8_t* out, size_t n) override {
    const std::vector<uint8_t> bytes = mem_.read(addr, n);
    std::copy(bytes.begin(), bytes.end(), out);
  }

 private:
  AxiMem& mem_;
};

driver::BufferMap buffer_map() {
  driver::BufferMap b;
  b.image = RtlAccelerator::kImageBase;
  b.scratch = RtlAccelerator::kScratchBase;
  b.result = RtlAccelerator::kResultBase;
  b.map = RtlAccelerator::kMapBase;
  b.query = RtlAccelerator::kQueryBase;
  b.match = RtlAccelerator::kMatchResultBase;
  b.check_map = [](size_t n) {
    if (n > RtlAccelerator::kMaxMapDescriptors)
      throw std::runtime_error("a map of " + std::to_string(n) +
                               " descriptors exceeds the simulated map memory of " +
                               std::to_string(RtlAccelerator::kMaxMapDescriptors) + " descriptors");
  };
  return b;
}

// Matching takes about 128 cycles a query for a 1024-entry tile.
driver::WaitBudget match_budget(size_t queries, size_t map_size) {
  driver::WaitBudget b;
  const uint64_t tiles = map_size / tables::kMatchCacheSize + 1;
  b.cycles = 1'000'000 + 4 * uint64_t{queries + 64} * (map_size / tables::kMatchLanes + 16) +
             20'000 * tiles;
  return b;
}

driver::RunBudgets run_budgets() {
  driver::RunBudgets b;
  b.extraction.cycles = 20'000'000;  // 25x a 1280x1024 frame
  b.match = match_budget;
  return b;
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

  SimCtrl<Veslam_top> sim;
  std::unique_ptr<VerilatedFstC> trace;
  std::unique_ptr<VerilatedFstC> activity;  // the switching-activity window
  uint64_t activity_from = 0, activity_to = 0, activity_last = 0;  // cycles; last: half cycles
  bool activity_used = false;
  AxiMem mem;
  SimBus<Veslam_top> bus;
  driver::Accelerator driver{bus};
  SimMemory memory{mem};
  driver::FrameSession session{driver, memory, buffer_map(), run_budgets()};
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
driver::FrameSession& RtlAccelerator::session() { return impl_->session; }
driver::Bus& RtlAccelerator::bus() { return impl_->bus; }

void RtlAccelerator::system_reset() {
  impl_->mem.reset();
  impl_->sim.reset();
}

void RtlAccelerator::run_cycles(uint64_t n) {
  for (uint64_t i = 0; i < n; ++i) impl_->sim.tick();
}

}  // namespace eslam::sim
