// Accelerator: the register-level driver of the eSLAM accelerator (ORB
// Extractor and BRIEF Matcher). It
// programs the device only through a Bus and the generated register map
// (sw/common/tables.h kReg*, the same source as rtl/eslam_pkg.sv), so it runs
// unchanged against the verilated register file (SimBus) and the board.
//
// An extraction: check_device() once, then configure(), start(), wait_done(),
// result(); run() does the four. A matching run: configure_match(),
// start_match(), wait_match_done(), match_result(); run_match() does the four.
// With QuerySource::kExtractor, start_match() runs the configured extraction
// and then matches its features (the paper's FE -> FM without the CPU): wait
// for both (wait_match_done covers the extraction too, as matching starts only
// after it) and read both results. Every failure is a std::runtime_error that
// names the register or flag, the value and the fix.
//
// Interrupts: the driver owns IRQ_ENABLE. Each wait enables only the sources
// that end it, extraction DONE | ERROR for wait_done(), MATCH_DONE |
// MATCH_ERROR for wait_match_done() (following the extractor as well: a
// failed extraction ends the matching run with a MATCH_ERROR); start() and
// start_match() set the same sources before START, and a wait rewrites them
// only when another start changed them. irq_o is a level of
// IRQ_STATUS & IRQ_ENABLE, and an engine's event stays set until its next
// start, so enabling the other engine's sources would keep the interrupt high
// through the wait (on the board a storm of UIO interrupts, uio_bus.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "common/tables.h"
#include "driver/bus.h"
#include "driver/counting_bus.h"

namespace eslam::driver {

struct Engine;  // one engine's registers (accelerator.cpp)

// One extraction (docs/spec.md, section 0). Addresses are bus addresses as the
// accelerator's AXI masters see them.
struct ExtractionConfig {
  uint32_t image_base = 0;    // pixel (0, 0); a multiple of kBufferAlignBytes
  uint32_t image_stride = 0;  // bytes from row to row; a multiple of kBufferAlignBytes
  uint32_t image_width = 0;   // kImageMinWidth..kImageMaxWidth
  uint32_t image_height = 0;  // kImageMinHeight..kImageMaxHeight
  uint32_t scratch_base = 0;
  uint32_t scratch_size = 0;
  uint32_t result_base = 0;  // feature records, kFeatureRecordBytes each
  uint32_t result_size = 0;  // bytes; at least max_features records
  uint32_t fast_threshold = tables::kFastThresholdDefault;         // t_hi, 0..255
  uint32_t fast_threshold_low = tables::kFastThresholdLowDefault;  // t_lo, 0..t_hi
  uint32_t max_features = tables::kMaxFeatures;                    // N, 1..kMaxFeatures
};

// Where a matching run's query descriptors come from.
enum class QuerySource {
  kExtractor,  // the features of an extraction started with the matching run
  kMemory,     // query_count descriptors at query_base
};

// One matching run (docs/spec.md, section 9). A descriptor list in memory is
// `count` descriptors of kDescriptorBytes, descriptor k at base + k * stride:
// stride 32 for a packed list, or base = feature records + 16 and stride 48
// to read the descriptors of the extractor's result buffer.
struct MatchConfig {
  QuerySource source = QuerySource::kMemory;
  uint32_t map_base = 0;
  uint32_t map_stride = tables::kDescriptorBytes;
  uint32_t map_count = 0;  // any size: the device works in tiles of kMatchCacheSize
  uint32_t query_base = 0;
  uint32_t query_stride = tables::kDescriptorBytes;
  uint32_t query_count = 0;  // kMemory: 0..kMaxFeatures
  uint32_t result_base = 0;  // match records, kMatchRecordBytes each, in query order
  uint32_t result_size = 0;  // bytes
  // Guided mode (docs/spec.md 9.1; eslam::match_guided): the map is
  // map_count <= kMatchCacheSize entries of kGuidedEntryBytes in cell order
  // (map_stride >= 40), the queries feature records (kMemory: query_base = the
  // records, query_stride >= kFeatureRecordBytes); each query is compared only
  // with the entries in the window radius[level] of its level-0 position whose
  // level range admits it. The grid: cells of 2^cell_shift pixels (3..7),
  // cells_x by cells_y (1..255 each, at most kMatchMaxCells).
  bool guided = false;
  uint32_t cell_shift = 5;
  uint32_t cells_x = 20, cells_y = 15;
  std::array<uint8_t, 4> radius{};
};

struct MatchRunResult {
  uint32_t match_count = 0;  // records written
  uint32_t cycles = 0;       // MATCH_CTRL.START to done (extraction included when following it)
};

struct RunResult {
  uint32_t feature_count = 0;  // records written to the result buffer
  uint32_t cycles = 0;         // accelerator clock cycles, START to done
};

class Accelerator {
 public:
  explicit Accelerator(Bus& bus) : bus_(bus) {}

  // Reads ID and VERSION. Throws when nothing answers, the ID is not "ESLM",
  // or the register map's MAJOR differs from (or its MINOR is older than) the
  // one this driver was generated with.
  void check_device();

  // Writes every configuration register and reads it back. A value that does
  // not fit its register (it would be silently truncated) throws before any
  // write; range checks (size, alignment, N, thresholds) are the core's, which
  // reports them in ERROR_FLAGS (see result()).
  void configure(const ExtractionConfig& config);

  // Enables the extraction's interrupts (DONE, ERROR), clears IRQ_STATUS and
  // writes START. Throws when a run is in progress.
  void start();

  // Returns when STATUS shows the run finished (DONE, or ERROR with BUSY low);
  // throws when the budget runs out first. IRQ_ENABLE = DONE | ERROR while
  // waiting.
  void wait_done(const WaitBudget& budget);

  // FEATURE_COUNT and CYCLES of the finished run; throws when ERROR_FLAGS is
  // not zero, with one message per flag (explain_errors).
  RunResult result();

  // configure(), start(), wait_done(), result().
  RunResult run(const ExtractionConfig& config, const WaitBudget& budget);

  // Writes the matcher's registers and reads them back; a value that does not
  // fit throws before any write (QUERY_COUNT above kMaxFeatures included).
  void configure_match(const MatchConfig& config);

  // Enables the matcher's interrupts (MATCH_DONE, MATCH_ERROR), clears the
  // matcher's IRQ_STATUS bits (and, following the extractor, the extractor's)
  // and writes MATCH_CTRL.START. Throws when the matcher, or for
  // QuerySource::kExtractor the extractor, is busy.
  void start_match();

  // Returns when MATCH_STATUS shows the run finished; throws on timeout.
  // IRQ_ENABLE = MATCH_DONE | MATCH_ERROR while waiting, whatever the source.
  void wait_match_done(const WaitBudget& budget);

  // MATCH_COUNT and MATCH_CYCLES; throws when MATCH_ERROR_FLAGS is not zero
  // (explain_match_errors; with EXTRACTION_FAILED also explain_errors).
  MatchRunResult match_result();

  // configure_match(), start_match(), wait_match_done(), match_result().
  MatchRunResult run_match(const MatchConfig& config, const WaitBudget& budget);

  // The messages of result() and match_result(): one sentence per set
  // ERROR_FLAGS (MATCH_ERROR_FLAGS) bit: the flag, the values of the registers
  // it concerns, and the fix. Empty when flags is 0.
  std::string explain_errors(uint32_t flags);
  std::string explain_match_errors(uint32_t flags);

  // Register reads and writes so far, the waits' status polls apart.
  uint64_t register_accesses() const { return bus_.reads() + bus_.writes(); }
  uint64_t status_polls() const { return bus_.polls(); }

 private:
  void write_checked(uint32_t offset, const char* name, uint32_t value);
  // The engine's interrupts enabled, then its status polled until it finished.
  void wait_for(const Engine& e, const WaitBudget& budget);
  // The engine's count and cycles registers; throws with `explain`'s sentences
  // when its error flags are not zero.
  std::pair<uint32_t, uint32_t> count_and_cycles(const Engine& e,
                                                 std::string (Accelerator::*explain)(uint32_t));
  // IRQ_ENABLE = sources, written only when it holds something else.
  void enable_interrupts(uint32_t sources);

  CountingBus bus_;
};

}  // namespace eslam::driver
