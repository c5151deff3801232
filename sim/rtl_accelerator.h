// RtlAccelerator: the verilated eslam_top behind its AXI memory model, driven
// by the same register-level driver (sw/driver/accelerator.h) that programs
// the board, over SimBus (sim/axi_lite_master.h). What `eslam extract
// --backend rtl` and `eslam sim` run.
//
// Memory map of the simulated bus: the image at kImageBase, the scratch buffer
// for pyramid levels 1..3 at kScratchBase, the feature records at kResultBase,
// the map descriptors at kMapBase (a packed list), the query descriptors at
// kQueryBase, the match records at kMatchResultBase.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/image.h"
#include "driver/frame_session.h"
#include "feature/extractor.h"
#include "feature/feature.h"
#include "match/brief_matcher.h"
#include "sim/axi_mem.h"


namespace eslam::sim {

struct RtlOptions {
  unsigned read_latency = 40;  // AXI read latency in cycles (DDR behind the HP port: ~30..60)
  double stall = 0.0;          // probability per cycle that a channel stalls
  uint32_t seed = 1;           // of the stalls
  std::string trace_path;      // non-empty: write an FST waveform of every cycle there
  bool activity = false;       // allow activity_begin() (switching activity; not with trace_path)
};

// The runs' results: the records unpacked and the cycle registers
// (driver/frame_session.h, the path the board front end takes too).
using RtlRun = driver::Extraction;
using RtlMatchRun = driver::Matching;
using RtlFrameRun = driver::FrameRun;

class RtlAccelerator {
 public:
  static constexpr uint32_t kImageBase = 0x10000000;
  static constexpr uint32_t kScratchBase = 0x20000000;
  static constexpr uint32_t kResultBase = 0x30000000;
  static constexpr uint32_t kMapBase = 0x40000000;
  static constexpr uint32_t kQueryBase = 0x50000000;
  static constexpr uint32_t kMatchResultBase = 0x60000000;
  static constexpr uint32_t kMaxMapDescriptors = 1u << 18;  // simulated map memory: 8 MiB
  // The configuration verilated: eslam_top's EXTRACT_LANES (sim/CMakeLists.txt).
  static constexpr int kExtractLanes = ESLAM_EXTRACT_LANES;

  explicit RtlAccelerator(const RtlOptions& options);
  ~RtlAccelerator();
  RtlAccelerator(const RtlAccelerator&) = delete;
  RtlAccelerator& operator=(const RtlAccelerator&) = delete;

  // Fault injection and register-level tests: the simulated memory (regions at
  // the bases above; inject_error), the driver on the simulated bus, a system
  // reset (rst_ni and the bus, as a PL reset on the board), and clock cycles
  // without the driver.
  AxiMem& memory();
  driver::Accelerator& device();
  // The runs: extract, match, extract_and_match and their guided forms
  // (driver/frame_session.h), as the board front end runs them.
  driver::FrameSession& session();
  driver::Bus& bus();
  void system_reset();
  void run_cycles(uint64_t n);

  // Clock cycles simulated so far (for the simulation-speed report).
  uint64_t cycles_simulated() const;

  // Switching activity of a window (RtlOptions::activity): from `from` to `to`
  // cycles after now, every clock edge is dumped to an FST at fst_path (times
  // in half cycles: time 2c is the state after cycle c's falling edge, before
  // the next rising edge). activity_end() closes it early or at the window's
  // end and returns the cycles covered; sim/activity.h turns it into SAIF.
  // One window per accelerator.
  void activity_begin(const std::string& fst_path, uint64_t from, uint64_t to);
  uint64_t activity_end();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eslam::sim
