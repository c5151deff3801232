#include "driver/accelerator.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "driver/hex.h"

namespace eslam::driver {
namespace t = eslam::tables;

namespace {

// The flags explain_errors() knows; a new flag in the generator must get its
// message here.
static_assert(t::kRegErrorFlagsMask == 0x3FFu, "ERROR_FLAGS changed: update explain_errors()");
static_assert(t::kRegMatchErrorFlagsMask == 0x7FFu,
              "MATCH_ERROR_FLAGS changed: update explain_match_errors()");

uint32_t field(uint32_t reg, uint32_t mask, int lsb) { return (reg & mask) >> lsb; }

// The interrupt sources of each wait (IRQ_ENABLE): only the events that end
// it. irq_o = |(IRQ_STATUS & IRQ_ENABLE) is a level, and an event stays in
// IRQ_STATUS until the next start of its engine clears it, so an enabled
// source of the other engine (the extraction's DONE during a matching-only
// run) would hold the interrupt high through the whole wait: on the board
// every re-enable of the UIO interrupt would fire at once, a busy loop.
constexpr uint32_t kExtractionIrqs = t::kRegIrqEnableDoneMask | t::kRegIrqEnableErrorMask;
// Following the extractor too: an extraction that fails ends the matching
// run with MATCH_ERROR_FLAGS.EXTRACTION_FAILED, a MATCH_ERROR event.
constexpr uint32_t kMatchIrqs = t::kRegIrqEnableMatchDoneMask | t::kRegIrqEnableMatchErrorMask;

}  // namespace

// One engine's registers, as its wait and its result read them and name them
// in messages.
struct Engine {
  uint32_t reg;          // STATUS or MATCH_STATUS
  const char* reg_name;  // as the message names it
  uint32_t busy, done, error;
  const char* engine;    // the subject of "... did not finish"
  const char* large;     // what takes long: "large images", "large maps"
  uint32_t irqs;         // IRQ_ENABLE while waiting
  uint32_t error_flags, count, cycles;  // the finished run's registers
  const char* failed;    // the start of the message of a failed run
};

namespace {

constexpr Engine kExtractor{t::kRegStatus,         "STATUS",
                            t::kRegStatusBusyMask, t::kRegStatusDoneMask,
                            t::kRegStatusErrorMask, "eSLAM",
                            "large images",        kExtractionIrqs,
                            t::kRegErrorFlags,     t::kRegFeatureCount,
                            t::kRegCycles,         "eSLAM run failed: "};
constexpr Engine kMatcher{t::kRegMatchStatus,         "MATCH_STATUS",
                          t::kRegMatchStatusBusyMask, t::kRegMatchStatusDoneMask,
                          t::kRegMatchStatusErrorMask, "the eSLAM matcher",
                          "large maps",               kMatchIrqs,
                          t::kRegMatchErrorFlags,     t::kRegMatchCount,
                          t::kRegMatchCycles,         "eSLAM matching failed: "};

// Polls the engine's status until its run finished (DONE, or ERROR with BUSY
// low); throws when the budget runs out first.
void wait_finished(Bus& bus, const Engine& e, const WaitBudget& budget) {
  uint32_t status = 0;
  const bool finished = bus.wait_until(
      [&] {
        status = bus.read32(e.reg);
        const bool busy = status & e.busy;
        return (status & e.done) || (!busy && (status & e.error));
      },
      budget);
  if (!finished)
    throw std::runtime_error(std::string(e.engine) + " did not finish within " +
                             std::to_string(budget.cycles) + " cycles / " +
                             std::to_string(budget.time.count()) + " ms (" + e.reg_name + " " +
                             hex(status) + ", " +
                             ((status & e.busy) ? "BUSY" : "not BUSY, START lost?") +
                             "); raise the budget for " + e.large +
                             " or check the core's clock and reset");
}

// The sentences of explain_errors() / explain_match_errors(): one per set
// bit of `flags` that register `reg` names, "REG.FIELD: " and advice(field),
// and one for the bits outside `known`, joined with "; ".
template <class Advice>
std::string explain_flags(const char* reg, uint32_t flags, uint32_t known, const Advice& advice) {
  std::vector<std::string> out;
  for (const t::RegisterField& f : t::kRegisterFields)
    if (std::string(f.reg) == reg && (flags & f.mask))
      out.push_back(std::string(reg) + "." + f.name + ": " + advice(f));
  const uint32_t unknown = flags & ~known;
  if (unknown != 0)
    out.push_back(std::string("unknown ") + reg + " bits " + hex(unknown) +
                  "; the device is newer than this driver: rebuild it from the same tree");
  std::string all;
  for (size_t i = 0; i < out.size(); ++i) all += (i ? "; " : "") + out[i];
  return all;
}

// The value fits a register (field) of `mask` bits at `lsb`.
void check_fits(const char* what, const char* reg, uint32_t value, uint32_t mask, int lsb,
                const std::string& range, const char* config = "ExtractionConfig") {
  const uint32_t max = mask >> lsb;
  if (value > max)
    throw std::runtime_error(std::string(config) + "." + what + " = " +
                             std::to_string(value) + " does not fit " + reg + " (at most " +
                             std::to_string(max) + "); use " + range);
}

}  // namespace

void Accelerator::check_device() {
  uint32_t id = 0, version = 0;
  try {
    id = bus_.read32(t::kRegId);
    version = bus_.read32(t::kRegVersion);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("no eSLAM accelerator answers: ") + e.what() +
                             "; check the register base address and that the bitstream is loaded");
  }
  if (id != t::kRegIdReset)
    throw std::runtime_error("no eSLAM accelerator at this address: ID reads " + hex(id) +
                             ", expected " + hex(t::kRegIdReset) +
                             " (\"ESLM\"); check the register base address and the bitstream");
  const uint32_t major = field(version, t::kRegVersionMajorMask, t::kRegVersionMajorLsb);
  const uint32_t minor = field(version, t::kRegVersionMinorMask, t::kRegVersionMinorLsb);
  const uint32_t want_major =
      field(t::kRegVersionReset, t::kRegVersionMajorMask, t::kRegVersionMajorLsb);
  const uint32_t want_minor =
      field(t::kRegVersionReset, t::kRegVersionMinorMask, t::kRegVersionMinorLsb);
  if (major != want_major || minor < want_minor)
    throw std::runtime_error("eSLAM register map version " + std::to_string(major) + "." +
                             std::to_string(minor) + " (VERSION " + hex(version) +
                             ") does not match this driver's " + std::to_string(want_major) + "." +
                             std::to_string(want_minor) +
                             "; build the bitstream and the driver from the same source tree");
}

void Accelerator::write_checked(uint32_t offset, const char* name, uint32_t value) {
  bus_.write32(offset, value);
  const uint32_t back = bus_.read32(offset);
  if (back != value)
    throw std::runtime_error(std::string(name) + " reads back " + hex(back) + " after writing " +
                             hex(value) +
                             "; the register map of the device differs from the driver's");
}

void Accelerator::configure(const ExtractionConfig& c) {
  const std::string sizes =
      std::to_string(t::kImageMinWidth) + ".." + std::to_string(t::kImageMaxWidth) + " x " +
      std::to_string(t::kImageMinHeight) + ".." + std::to_string(t::kImageMaxHeight);
  check_fits("image_stride", "IMAGE_STRIDE", c.image_stride, t::kRegImageStrideMask, 0,
             "a stride below 64 KiB");
  check_fits("image_width", "IMAGE_WIDTH", c.image_width, t::kRegImageWidthMask, 0, sizes);
  check_fits("image_height", "IMAGE_HEIGHT", c.image_height, t::kRegImageHeightMask, 0, sizes);
  check_fits("fast_threshold", "FAST_THRESHOLD.MAIN", c.fast_threshold,
             t::kRegFastThresholdMainMask, t::kRegFastThresholdMainLsb, "0..255");
  check_fits("fast_threshold_low", "FAST_THRESHOLD.FALLBACK", c.fast_threshold_low,
             t::kRegFastThresholdFallbackMask, t::kRegFastThresholdFallbackLsb,
             "0..fast_threshold");
  check_fits("max_features", "MAX_FEATURES", c.max_features, t::kRegMaxFeaturesMask, 0,
             "1.." + std::to_string(t::kMaxFeatures));

  write_checked(t::kRegImageBase, "IMAGE_BASE", c.image_base);
  write_checked(t::kRegImageStride, "IMAGE_STRIDE", c.image_stride);
  write_checked(t::kRegImageWidth, "IMAGE_WIDTH", c.image_width);
  write_checked(t::kRegImageHeight, "IMAGE_HEIGHT", c.image_height);
  write_checked(t::kRegScratchBase, "SCRATCH_BASE", c.scratch_base);
  write_checked(t::kRegScratchSize, "SCRATCH_SIZE", c.scratch_size);
  write_checked(t::kRegResultBase, "RESULT_BASE", c.result_base);
  write_checked(t::kRegResultSize, "RESULT_SIZE", c.result_size);
  write_checked(t::kRegFastThreshold, "FAST_THRESHOLD",
                (c.fast_threshold << t::kRegFastThresholdMainLsb) |
                    (c.fast_threshold_low << t::kRegFastThresholdFallbackLsb));
  write_checked(t::kRegMaxFeatures, "MAX_FEATURES", c.max_features);
}

void Accelerator::start() {
  const uint32_t status = bus_.read32(t::kRegStatus);
  if (status & t::kRegStatusBusyMask)
    throw std::runtime_error(
        "eSLAM is busy (STATUS " + hex(status) +
        "): wait for the running extraction (wait_done) before starting another");
  bus_.write32(t::kRegIrqEnable, kExtractionIrqs);
  bus_.write32(t::kRegIrqStatus, t::kRegIrqStatusMask);  // W1C: drop events of earlier runs
  bus_.write32(t::kRegCtrl, t::kRegCtrlStartMask);
}

void Accelerator::enable_interrupts(uint32_t sources) {
  // start() and start_match() set them already; another start in between
  // (a matching-only run beside an extraction) may have changed them.
  if (bus_.read32(t::kRegIrqEnable) != sources) bus_.write32(t::kRegIrqEnable, sources);
}

void Accelerator::wait_for(const Engine& e, const WaitBudget& budget) {
  enable_interrupts(e.irqs);
  wait_finished(bus_, e, budget);
}

std::pair<uint32_t, uint32_t> Accelerator::count_and_cycles(
    const Engine& e, std::string (Accelerator::*explain)(uint32_t)) {
  const uint32_t flags = bus_.read32(e.error_flags);
  if (flags != 0) throw std::runtime_error(e.failed + (this->*explain)(flags));
  const uint32_t count = bus_.read32(e.count);
  return {count, bus_.read32(e.cycles)};
}

void Accelerator::wait_done(const WaitBudget& budget) { wait_for(kExtractor, budget); }

RunResult Accelerator::result() {
  const auto [count, cycles] = count_and_cycles(kExtractor, &Accelerator::explain_errors);
  return RunResult{count, cycles};
}

RunResult Accelerator::run(const ExtractionConfig& config, const WaitBudget& budget) {
  configure(config);
  start();
  wait_done(budget);
  return result();
}

std::string Accelerator::explain_errors(uint32_t flags) {
  if (flags == 0) return "";
  // The configuration as the device holds it, for the messages.
  const uint32_t width = bus_.read32(t::kRegImageWidth);
  const uint32_t height = bus_.read32(t::kRegImageHeight);
  const uint32_t image_base = bus_.read32(t::kRegImageBase);
  const uint32_t stride = bus_.read32(t::kRegImageStride);
  const uint32_t scratch_base = bus_.read32(t::kRegScratchBase);
  const uint32_t scratch_size = bus_.read32(t::kRegScratchSize);
  const uint32_t result_base = bus_.read32(t::kRegResultBase);
  const uint32_t result_size = bus_.read32(t::kRegResultSize);
  const uint32_t thr = bus_.read32(t::kRegFastThreshold);
  const uint32_t n = bus_.read32(t::kRegMaxFeatures);
  const uint32_t count = bus_.read32(t::kRegFeatureCount);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string align = std::to_string(t::kBufferAlignBytes);
  const uint64_t result_need = uint64_t{n} * t::kFeatureRecordBytes;

  const auto advice = [&](const t::RegisterField& f) -> std::string {
    switch (f.mask) {
      case t::kRegErrorFlagsBadSizeMask:
        return "image " + size + " is outside " + std::to_string(t::kImageMinWidth) + ".." +
               std::to_string(t::kImageMaxWidth) + " x " + std::to_string(t::kImageMinHeight) +
               ".." + std::to_string(t::kImageMaxHeight) + "; scale or crop the frame to fit";
      case t::kRegErrorFlagsBadAlignMask:
        return "IMAGE_BASE " + hex(image_base) + ", IMAGE_STRIDE " + std::to_string(stride) +
               ", SCRATCH_BASE " + hex(scratch_base) + " and RESULT_BASE " + hex(result_base) +
               " must be multiples of " + align + "; allocate the buffers " + align +
               "-byte aligned and pad the rows";
      case t::kRegErrorFlagsBadNMask:
        return "MAX_FEATURES " + std::to_string(n) + " is outside 1.." +
               std::to_string(t::kMaxFeatures) + "; ask for 1.." + std::to_string(t::kMaxFeatures) +
               " features";
      case t::kRegErrorFlagsBadThresholdMask:
        return "fallback FAST threshold " +
               std::to_string(
                   field(thr, t::kRegFastThresholdFallbackMask, t::kRegFastThresholdFallbackLsb)) +
               " is above the main one " +
               std::to_string(
                   field(thr, t::kRegFastThresholdMainMask, t::kRegFastThresholdMainLsb)) +
               "; set fast_threshold_low <= fast_threshold";
      case t::kRegErrorFlagsAxiReadErrorMask:
        return "a memory read answered SLVERR/DECERR; the image (" + hex(image_base) + ", " +
               std::to_string(uint64_t{stride} * height) + " bytes) and the scratch buffer (" +
               hex(scratch_base) + ", " + std::to_string(scratch_size) +
               " bytes) must lie in memory the accelerator's AXI port reaches (physical DDR "
               "addresses)";
      case t::kRegErrorFlagsAxiWriteErrorMask:
        return "a memory write answered SLVERR/DECERR; the result buffer (" + hex(result_base) +
               ", " + std::to_string(result_size) + " bytes) and the scratch buffer (" +
               hex(scratch_base) + ", " + std::to_string(scratch_size) +
               " bytes) must lie in writable memory the accelerator's AXI port reaches";
      case t::kRegErrorFlagsResultTruncatedMask:
        return "RESULT_SIZE " + std::to_string(result_size) + " bytes held only " +
               std::to_string(count) + " records of " + std::to_string(t::kFeatureRecordBytes) +
               " bytes; give at least MAX_FEATURES x " + std::to_string(t::kFeatureRecordBytes) +
               " = " + std::to_string(result_need) + " bytes";
      case t::kRegErrorFlagsStartWhileBusyMask:
        return "START was written during a run and ignored; wait for STATUS.DONE (wait_done) "
               "before starting the next run";
      case t::kRegErrorFlagsScratchTooSmallMask:
        return "SCRATCH_SIZE " + std::to_string(scratch_size) + " bytes is too small for a " +
               size + " image; enlarge the scratch buffer";
      case t::kRegErrorFlagsBadRangeMask:
        return "SCRATCH_BASE " + hex(scratch_base) + " + SCRATCH_SIZE " +
               std::to_string(scratch_size) + " and RESULT_BASE " + hex(result_base) +
               " + RESULT_SIZE " + std::to_string(result_size) +
               " must end at or below 2^32 (0x100000000), and so must the image's " +
               std::to_string(height) + " rows of IMAGE_STRIDE " + std::to_string(stride) +
               " bytes from IMAGE_BASE " + hex(image_base) + "; place the buffers lower in memory";
      default:
        return std::string(f.doc) + " (no advice in this driver: update explain_errors)";
    }
  };
  return explain_flags("ERROR_FLAGS", flags, t::kRegErrorFlagsMask, advice);
}

void Accelerator::configure_match(const MatchConfig& c) {
  const char* cfg = "MatchConfig";
  check_fits("map_stride", "MAP_STRIDE", c.map_stride, t::kRegMapStrideMask, 0,
             "a stride below 64 KiB", cfg);
  check_fits("map_count", "MAP_COUNT", c.map_count, t::kRegMapCountMask, 0,
             "a map of fewer descriptors, matched in parts", cfg);
  check_fits("query_stride", "QUERY_STRIDE", c.query_stride, t::kRegQueryStrideMask, 0,
             "a stride below 64 KiB", cfg);
  if (c.source == QuerySource::kMemory && c.query_count > t::kMaxFeatures)
    throw std::runtime_error("MatchConfig.query_count = " + std::to_string(c.query_count) +
                             " is above the device's query cache of " +
                             std::to_string(t::kMaxFeatures) +
                             " descriptors; match the queries in parts");
  check_fits("cell_shift", "MATCH_GUIDE.CELL_SHIFT", c.cell_shift, t::kRegMatchGuideCellShiftMask,
             t::kRegMatchGuideCellShiftLsb, "3..7", cfg);
  check_fits("cells_x", "MATCH_GUIDE.CELLS_X", c.cells_x, t::kRegMatchGuideCellsXMask,
             t::kRegMatchGuideCellsXLsb, "1..255", cfg);
  check_fits("cells_y", "MATCH_GUIDE.CELLS_Y", c.cells_y, t::kRegMatchGuideCellsYMask,
             t::kRegMatchGuideCellsYLsb, "1..255", cfg);
  const uint32_t source = c.source == QuerySource::kMemory ? t::kRegQuerySourceMemoryMask : 0u;
  write_checked(t::kRegQuerySource, "QUERY_SOURCE", source);
  const uint32_t guide =
      c.guided ? t::kRegMatchGuideGuidedMask | c.cell_shift << t::kRegMatchGuideCellShiftLsb |
                     c.cells_x << t::kRegMatchGuideCellsXLsb | c.cells_y << t::kRegMatchGuideCellsYLsb
               : 0u;
  write_checked(t::kRegMatchGuide, "MATCH_GUIDE", guide);
  uint32_t window = 0;
  for (int l = 0; l < 4; ++l) window |= uint32_t{c.radius[static_cast<size_t>(l)]} << (8 * l);
  write_checked(t::kRegMatchWindow, "MATCH_WINDOW", window);
  write_checked(t::kRegMapBase, "MAP_BASE", c.map_base);
  write_checked(t::kRegMapStride, "MAP_STRIDE", c.map_stride);
  write_checked(t::kRegMapCount, "MAP_COUNT", c.map_count);
  write_checked(t::kRegQueryBase, "QUERY_BASE", c.query_base);
  write_checked(t::kRegQueryStride, "QUERY_STRIDE", c.query_stride);
  write_checked(t::kRegQueryCount, "QUERY_COUNT",
                c.source == QuerySource::kMemory ? c.query_count : 0u);
  write_checked(t::kRegMatchResultBase, "MATCH_RESULT_BASE", c.result_base);
  write_checked(t::kRegMatchResultSize, "MATCH_RESULT_SIZE", c.result_size);
}

void Accelerator::start_match() {
  const uint32_t mstatus = bus_.read32(t::kRegMatchStatus);
  if (mstatus & t::kRegMatchStatusBusyMask)
    throw std::runtime_error("the eSLAM matcher is busy (MATCH_STATUS " + hex(mstatus) +
                             "): wait for the running match (wait_match_done) first");
  const bool follow = !(bus_.read32(t::kRegQuerySource) & t::kRegQuerySourceMemoryMask);
  uint32_t clear = t::kRegIrqStatusMatchDoneMask | t::kRegIrqStatusMatchErrorMask;
  if (follow) {
    const uint32_t status = bus_.read32(t::kRegStatus);
    if (status & t::kRegStatusBusyMask)
      throw std::runtime_error(
          "eSLAM's extractor is busy (STATUS " + hex(status) +
          "): a match of the extractor's output starts an extraction; wait_done() first");
    clear |= t::kRegIrqStatusDoneMask | t::kRegIrqStatusErrorMask;
  }
  bus_.write32(t::kRegIrqEnable, kMatchIrqs);
  bus_.write32(t::kRegIrqStatus, clear);
  bus_.write32(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
}

void Accelerator::wait_match_done(const WaitBudget& budget) { wait_for(kMatcher, budget); }

MatchRunResult Accelerator::match_result() {
  const auto [count, cycles] = count_and_cycles(kMatcher, &Accelerator::explain_match_errors);
  return MatchRunResult{count, cycles};
}

MatchRunResult Accelerator::run_match(const MatchConfig& config, const WaitBudget& budget) {
  configure_match(config);
  start_match();
  wait_match_done(budget);
  return match_result();
}

std::string Accelerator::explain_match_errors(uint32_t flags) {
  if (flags == 0) return "";
  const uint32_t map_base = bus_.read32(t::kRegMapBase);
  const uint32_t map_stride = bus_.read32(t::kRegMapStride);
  const uint32_t query_base = bus_.read32(t::kRegQueryBase);
  const uint32_t query_stride = bus_.read32(t::kRegQueryStride);
  const uint32_t query_count = bus_.read32(t::kRegQueryCount);
  const uint32_t map_count = bus_.read32(t::kRegMapCount);
  const uint32_t result_base = bus_.read32(t::kRegMatchResultBase);
  const uint32_t result_size = bus_.read32(t::kRegMatchResultSize);
  const uint32_t count = bus_.read32(t::kRegMatchCount);
  const uint32_t guide = bus_.read32(t::kRegMatchGuide);
  const std::string align = std::to_string(t::kBufferAlignBytes);

  const auto advice = [&](const t::RegisterField& f) -> std::string {
    switch (f.mask) {
      case t::kRegMatchErrorFlagsBadAlignMask:
        return "MAP_BASE " + hex(map_base) + ", MAP_STRIDE " + std::to_string(map_stride) +
               ", QUERY_BASE " + hex(query_base) + ", QUERY_STRIDE " +
               std::to_string(query_stride) + ", MATCH_RESULT_BASE " + hex(result_base) +
               " and MATCH_RESULT_SIZE " + std::to_string(result_size) + " must be multiples of " +
               align + ", the strides at least " + std::to_string(t::kDescriptorBytes) +
               "; store descriptors " + align + "-byte aligned";
      case t::kRegMatchErrorFlagsBadQueryCountMask:
        return "QUERY_COUNT " + std::to_string(query_count) + " is above " +
               std::to_string(t::kMaxFeatures) + "; match the queries in parts";
      case t::kRegMatchErrorFlagsAxiReadErrorMask:
        return "a descriptor read answered SLVERR/DECERR; the map (" + hex(map_base) + ", " +
               std::to_string(map_count) + " x " + std::to_string(map_stride) +
               " bytes) and the queries (" + hex(query_base) +
               ") must lie in memory the accelerator's AXI port reaches";
      case t::kRegMatchErrorFlagsAxiWriteErrorMask:
        return "a match record write answered SLVERR/DECERR; the result buffer (" +
               hex(result_base) + ", " + std::to_string(result_size) +
               " bytes) must be writable memory the "
               "accelerator's AXI port reaches";
      case t::kRegMatchErrorFlagsResultTruncatedMask:
        return "MATCH_RESULT_SIZE " + std::to_string(result_size) + " bytes held only " +
               std::to_string(count) + " records of " + std::to_string(t::kMatchRecordBytes) +
               " bytes; give " + std::to_string(t::kMatchRecordBytes) + " bytes per query";
      case t::kRegMatchErrorFlagsExtractionFailedMask:
        return "the extraction whose features were to be matched failed (" +
               explain_errors(bus_.read32(t::kRegErrorFlags)) + ")";
      case t::kRegMatchErrorFlagsStartWhileBusyMask:
        return "MATCH_CTRL.START was written while the matcher (or the extractor feeding it) was "
               "busy and ignored; wait for MATCH_STATUS.DONE before starting the next run";
      case t::kRegMatchErrorFlagsBadRangeMask:
        return "MATCH_RESULT_BASE " + hex(result_base) + " + MATCH_RESULT_SIZE " +
               std::to_string(result_size) +
               " must end at or below 2^32 (0x100000000), and so must the lists read (MAP_BASE " +
               hex(map_base) + ", MAP_COUNT " + std::to_string(map_count) + ", MAP_STRIDE " +
               std::to_string(map_stride) + "; QUERY_BASE " + hex(query_base) + ", QUERY_COUNT " +
               std::to_string(query_count) + ", QUERY_STRIDE " + std::to_string(query_stride) +
               "); place the buffers lower in memory";
      case t::kRegMatchErrorFlagsBadGridMask:
        return "MATCH_GUIDE " + hex(guide) + " gives CELL_SHIFT " +
               std::to_string(
                   field(guide, t::kRegMatchGuideCellShiftMask, t::kRegMatchGuideCellShiftLsb)) +
               ", CELLS_X " +
               std::to_string(
                   field(guide, t::kRegMatchGuideCellsXMask, t::kRegMatchGuideCellsXLsb)) +
               ", CELLS_Y " +
               std::to_string(
                   field(guide, t::kRegMatchGuideCellsYMask, t::kRegMatchGuideCellsYLsb)) +
               "; the cells are 2^3..2^7 pixels, 1..255 a side and at most " +
               std::to_string(t::kMatchMaxCells) + " in all: use larger cells";
      case t::kRegMatchErrorFlagsBadMapMask:
        return "the guided map (MAP_COUNT " + std::to_string(map_count) + ", at most " +
               std::to_string(t::kMatchCacheSize) +
               ") was refused: an entry outside the grid, with level_lo > level_hi or "
               "level_hi > 3, "
               "or out of cell order; build it with eslam::sort_guided_map and check it with "
               "guided_map_error";
      case t::kRegMatchErrorFlagsBadQueryLevelMask:
        return "a query record at QUERY_BASE " + hex(query_base) +
               " has a level above 3; the queries must be feature records";
      default:
        return std::string(f.doc) + " (no advice in this driver: update explain_match_errors)";
    }
  };
  return explain_flags("MATCH_ERROR_FLAGS", flags, t::kRegMatchErrorFlagsMask, advice);
}

}  // namespace eslam::driver
