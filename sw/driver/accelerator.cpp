#include "driver/accelerator.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace eslam::driver {
namespace t = eslam::tables;

namespace {

// The flags explain_errors() knows; a new flag in the generator must get its
// message here.
static_assert(t::kRegErrorFlagsMask == 0x1FFu, "ERROR_FLAGS changed: update explain_errors()");

std::string hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

uint32_t field(uint32_t reg, uint32_t mask, int lsb) { return (reg & mask) >> lsb; }

// The value fits a register (field) of `mask` bits at `lsb`.
void check_fits(const char* what, const char* reg, uint32_t value, uint32_t mask, int lsb,
                const std::string& range) {
  const uint32_t max = mask >> lsb;
  if (value > max)
    throw std::runtime_error("ExtractionConfig." + std::string(what) + " = " +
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
  bus_.write32(t::kRegIrqStatus, t::kRegIrqStatusMask);  // W1C: drop events of earlier runs
  bus_.write32(t::kRegCtrl, t::kRegCtrlStartMask);
}

void Accelerator::wait_done(const WaitBudget& budget) {
  uint32_t status = 0;
  const bool finished = bus_.wait_until(
      [&] {
        status = bus_.read32(t::kRegStatus);
        const bool busy = status & t::kRegStatusBusyMask;
        return (status & t::kRegStatusDoneMask) || (!busy && (status & t::kRegStatusErrorMask));
      },
      budget);
  if (!finished)
    throw std::runtime_error(
        "eSLAM did not finish within " + std::to_string(budget.cycles) + " cycles / " +
        std::to_string(budget.time.count()) + " ms (STATUS " + hex(status) + ", " +
        ((status & t::kRegStatusBusyMask) ? "BUSY" : "not BUSY, START lost?") +
        "); raise the budget for large images or check the core's clock and reset");
}

RunResult Accelerator::result() {
  const uint32_t flags = bus_.read32(t::kRegErrorFlags);
  if (flags != 0) throw std::runtime_error("eSLAM run failed: " + explain_errors(flags));
  RunResult r;
  r.feature_count = bus_.read32(t::kRegFeatureCount);
  r.cycles = bus_.read32(t::kRegCycles);
  return r;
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

  std::vector<std::string> out;
  for (const t::RegisterField& f : t::kRegisterFields) {
    if (std::string(f.reg) != "ERROR_FLAGS" || !(flags & f.mask)) continue;
    std::string m = std::string("ERROR_FLAGS.") + f.name + ": ";
    switch (f.mask) {
      case t::kRegErrorFlagsBadSizeMask:
        m += "image " + size + " is outside " + std::to_string(t::kImageMinWidth) + ".." +
             std::to_string(t::kImageMaxWidth) + " x " + std::to_string(t::kImageMinHeight) + ".." +
             std::to_string(t::kImageMaxHeight) + "; scale or crop the frame to fit";
        break;
      case t::kRegErrorFlagsBadAlignMask:
        m += "IMAGE_BASE " + hex(image_base) + ", IMAGE_STRIDE " + std::to_string(stride) +
             ", SCRATCH_BASE " + hex(scratch_base) + " and RESULT_BASE " + hex(result_base) +
             " must be multiples of " + align + "; allocate the buffers " + align +
             "-byte aligned and pad the rows";
        break;
      case t::kRegErrorFlagsBadNMask:
        m += "MAX_FEATURES " + std::to_string(n) + " is outside 1.." +
             std::to_string(t::kMaxFeatures) + "; ask for 1.." + std::to_string(t::kMaxFeatures) +
             " features";
        break;
      case t::kRegErrorFlagsBadThresholdMask:
        m += "fallback FAST threshold " +
             std::to_string(
                 field(thr, t::kRegFastThresholdFallbackMask, t::kRegFastThresholdFallbackLsb)) +
             " is above the main one " +
             std::to_string(field(thr, t::kRegFastThresholdMainMask, t::kRegFastThresholdMainLsb)) +
             "; set fast_threshold_low <= fast_threshold";
        break;
      case t::kRegErrorFlagsAxiReadErrorMask:
        m += "a memory read answered SLVERR/DECERR; the image (" + hex(image_base) + ", " +
             std::to_string(uint64_t{stride} * height) + " bytes) and the scratch buffer (" +
             hex(scratch_base) + ", " + std::to_string(scratch_size) +
             " bytes) must lie in memory the accelerator's AXI port reaches (physical DDR "
             "addresses)";
        break;
      case t::kRegErrorFlagsAxiWriteErrorMask:
        m += "a memory write answered SLVERR/DECERR; the result buffer (" + hex(result_base) +
             ", " + std::to_string(result_size) + " bytes) and the scratch buffer (" +
             hex(scratch_base) + ", " + std::to_string(scratch_size) +
             " bytes) must lie in writable memory the accelerator's AXI port reaches";
        break;
      case t::kRegErrorFlagsResultTruncatedMask:
        m += "RESULT_SIZE " + std::to_string(result_size) + " bytes held only " +
             std::to_string(count) + " records of " + std::to_string(t::kFeatureRecordBytes) +
             " bytes; give at least MAX_FEATURES x " + std::to_string(t::kFeatureRecordBytes) +
             " = " + std::to_string(result_need) + " bytes";
        break;
      case t::kRegErrorFlagsStartWhileBusyMask:
        m += "START was written during a run and ignored; wait for STATUS.DONE (wait_done) "
             "before starting the next run";
        break;
      case t::kRegErrorFlagsScratchTooSmallMask:
        m += "SCRATCH_SIZE " + std::to_string(scratch_size) + " bytes is too small for a " + size +
             " image; enlarge the scratch buffer";
        break;
      default:
        m += std::string(f.doc) + " (no advice in this driver: update explain_errors)";
        break;
    }
    out.push_back(m);
  }
  const uint32_t unknown = flags & ~t::kRegErrorFlagsMask;
  if (unknown != 0)
    out.push_back("unknown ERROR_FLAGS bits " + hex(unknown) +
                  "; the device is newer than this driver: rebuild it from the same tree");
  std::string all;
  for (size_t i = 0; i < out.size(); ++i) all += (i ? "; " : "") + out[i];
  return all;
}

}  // namespace eslam::driver
