// The register map of the accelerator's AXI4-Lite slave (rtl/eslam_regfile.sv),
// programmed by sw/driver/. Offsets, access types, reset values and implemented
// widths live only here; both the RTL decode and the driver use the generated
// names.
#include <stdexcept>

#include "gen/tables_gen.h"

namespace eslam::gen {
namespace {

constexpr int kAddrBits = 12;  // 4 KiB window

int64_t constant(const Tables& t, const std::string& name) {
  for (const auto& c : t.constants)
    if (c.name == name) return c.value;
  throw std::logic_error("register map: no constant " + name);
}

void check(const std::vector<Register>& regs) {
  for (size_t i = 0; i < regs.size(); ++i) {
    const Register& r = regs[i];
    if (r.offset % 4 != 0 || r.offset >= (1u << kAddrBits))
      throw std::logic_error("register " + r.name +
                             ": offset not word-aligned or out of the window");
    if (i > 0 && r.offset <= regs[i - 1].offset)
      throw std::logic_error("register " + r.name + ": offsets must increase");
    if (r.bits < 1 || r.bits > 32) throw std::logic_error("register " + r.name + ": bad width");
    const uint32_t mask = r.bits == 32 ? 0xFFFFFFFFu : (1u << r.bits) - 1u;
    if ((r.reset & ~mask) != 0)
      throw std::logic_error("register " + r.name + ": reset value wider than the register");
    uint32_t used = 0;
    for (const RegField& f : r.fields) {
      if (f.bits < 1 || f.lsb < 0 || f.lsb + f.bits > r.bits)
        throw std::logic_error("field " + r.name + "." + f.name + ": outside the register");
      const uint32_t fm = (f.bits == 32 ? 0xFFFFFFFFu : (1u << f.bits) - 1u) << f.lsb;
      if ((used & fm) != 0) throw std::logic_error("field " + r.name + "." + f.name + ": overlaps");
      used |= fm;
    }
  }
}

}  // namespace

void add_register_map(Tables& t) {
  using A = Access;
  const auto fast_hi = static_cast<uint32_t>(constant(t, "FAST_THRESHOLD_DEFAULT"));
  const auto fast_lo = static_cast<uint32_t>(constant(t, "FAST_THRESHOLD_LOW_DEFAULT"));
  const auto max_n = static_cast<uint32_t>(constant(t, "MAX_FEATURES"));
  t.reg_addr_bits = kAddrBits;
  t.registers = {
      {"ID", 0x000, A::kReadOnly, 0x45534C4Du, 32, "device identifier, \"ESLM\" in ASCII", {}},
      {"VERSION",
       0x004,
       A::kReadOnly,
       0x00010002u,
       32,
       "register-map version: a driver needs the same MAJOR",
       {{"MINOR", 0, 16, "compatible additions"}, {"MAJOR", 16, 16, "incompatible changes"}}},
      {"CTRL",
       0x008,
       A::kWritePulse,
       0,
       1,
       "control: write 1 to START an extraction (ignored while the extractor is busy)",
       {{"START", 0, 1, "pulse: start an extraction with the current configuration"}}},
      {"STATUS",
       0x00C,
       A::kReadOnly,
       0,
       3,
       "run status",
       {{"BUSY", 0, 1, "a run is in progress"},
        {"DONE", 1, 1, "the last run finished; cleared by START"},
        {"ERROR", 2, 1, "some ERROR_FLAGS bit is set"}}},
      {"IRQ_ENABLE",
       0x010,
       A::kReadWrite,
       0,
       4,
       "interrupt enables: irq = |(IRQ_STATUS & IRQ_ENABLE)",
       {{"DONE", 0, 1, "interrupt when an extraction finishes"},
        {"ERROR", 1, 1, "interrupt on an extraction error"},
        {"MATCH_DONE", 2, 1, "interrupt when a matching run finishes"},
        {"MATCH_ERROR", 3, 1, "interrupt on a matching error"}}},
      {"IRQ_STATUS",
       0x014,
       A::kWriteOneToClear,
       0,
       4,
       "interrupt events, write 1 to clear",
       {{"DONE", 0, 1, "an extraction finished"},
        {"ERROR", 1, 1, "an ERROR_FLAGS bit was raised"},
        {"MATCH_DONE", 2, 1, "a matching run finished"},
        {"MATCH_ERROR", 3, 1, "a MATCH_ERROR_FLAGS bit was raised"}}},
      {"ERROR_FLAGS",
       0x018,
       A::kReadOnly,
       0,
       10,
       "why the last run failed; cleared by START",
       {{"BAD_SIZE", 0, 1, "IMAGE_WIDTH or IMAGE_HEIGHT outside the supported range"},
        {"BAD_ALIGN", 1, 1, "a base address or the stride is not a multiple of BUFFER_ALIGN_BYTES"},
        {"BAD_N", 2, 1, "MAX_FEATURES outside 1..MAX_FEATURES"},
        {"BAD_THRESHOLD", 3, 1, "fallback FAST threshold above the main one"},
        {"AXI_READ_ERROR", 4, 1, "a memory read answered SLVERR or DECERR"},
        {"AXI_WRITE_ERROR", 5, 1, "a memory write answered SLVERR or DECERR"},
        {"RESULT_TRUNCATED", 6, 1,
         "RESULT_SIZE too small for the records; FEATURE_COUNT were written"},
        {"START_WHILE_BUSY", 7, 1, "START written during a run (ignored)"},
        {"SCRATCH_TOO_SMALL", 8, 1, "SCRATCH_SIZE too small for the image"},
        {"BAD_RANGE", 9, 1,
         "SCRATCH_BASE + SCRATCH_SIZE or RESULT_BASE + RESULT_SIZE above 2^32, or image rows "
         "reaching past 2^32 (a buffer past the end of the address space)"}}},
      {"IMAGE_BASE", 0x020, A::kReadWrite, 0, 32, "byte address of pixel (0, 0)", {}},
      {"IMAGE_STRIDE", 0x024, A::kReadWrite, 0, 16, "bytes from one image row to the next", {}},
      {"IMAGE_WIDTH",
       0x028,
       A::kReadWrite,
       0,
       12,
       "image width in pixels (the core checks the range)",
       {}},
      {"IMAGE_HEIGHT",
       0x02C,
       A::kReadWrite,
       0,
       12,
       "image height in pixels (the core checks the range)",
       {}},
      {"SCRATCH_BASE",
       0x030,
       A::kReadWrite,
       0,
       32,
       "byte address of the core's scratch buffer",
       {}},
      {"SCRATCH_SIZE", 0x034, A::kReadWrite, 0, 32, "bytes of scratch buffer", {}},
      {"RESULT_BASE", 0x038, A::kReadWrite, 0, 32, "byte address of the feature records", {}},
      {"RESULT_SIZE", 0x03C, A::kReadWrite, 0, 32, "bytes of result buffer", {}},
      {"FAST_THRESHOLD",
       0x040,
       A::kReadWrite,
       (fast_lo << 8) | fast_hi,
       16,
       "FAST-9 thresholds",
       {{"MAIN", 0, 8, "main threshold t_hi (strong corners)"},
        {"FALLBACK", 8, 8, "fallback threshold t_lo <= t_hi (weak corners)"}}},
      {"MAX_FEATURES", 0x044, A::kReadWrite, max_n, 12, "N: features to keep, 1..MAX_FEATURES", {}},
      {"FEATURE_COUNT", 0x048, A::kReadOnly, 0, 12, "records the last run wrote", {}},
      {"CYCLES", 0x04C, A::kReadOnly, 0, 32, "clock cycles of the last run, START to done", {}},
      // The BRIEF Matcher (rtl/eslam_brief_matcher.sv).
      {"MATCH_CTRL",
       0x080,
       A::kWritePulse,
       0,
       1,
       "matcher control: write 1 to START a matching run (ignored while busy)",
       {{"START", 0, 1,
         "pulse: with QUERY_SOURCE.MEMORY 0 also starts an extraction and matches its "
         "features (start to done without the CPU); with 1 matches the query list"}}},
      {"MATCH_STATUS",
       0x084,
       A::kReadOnly,
       0,
       3,
       "matching run status",
       {{"BUSY", 0, 1, "a matching run is in progress"},
        {"DONE", 1, 1, "the last matching run finished; cleared by MATCH_CTRL.START"},
        {"ERROR", 2, 1, "some MATCH_ERROR_FLAGS bit is set"}}},
      {"MATCH_ERROR_FLAGS",
       0x088,
       A::kReadOnly,
       0,
       11,
       "why the last matching run failed; cleared by MATCH_CTRL.START",
       {{"BAD_ALIGN", 0, 1,
         "a base, stride or RESULT_SIZE is not a multiple of BUFFER_ALIGN_BYTES, or a stride "
         "is below DESCRIPTOR_BYTES"},
        {"BAD_QUERY_COUNT", 1, 1, "QUERY_COUNT above MAX_FEATURES"},
        {"AXI_READ_ERROR", 2, 1, "a descriptor read answered SLVERR or DECERR"},
        {"AXI_WRITE_ERROR", 3, 1, "a match record write answered SLVERR or DECERR"},
        {"RESULT_TRUNCATED", 4, 1,
         "MATCH_RESULT_SIZE too small for the records; MATCH_COUNT were written"},
        {"EXTRACTION_FAILED", 5, 1,
         "the extraction this run matches ended with an error (see ERROR_FLAGS)"},
        {"START_WHILE_BUSY", 6, 1,
         "MATCH_CTRL.START written while the matcher (or, for QUERY_SOURCE 0, the "
         "extractor) was busy (ignored)"},
        {"BAD_RANGE", 7, 1,
         "MATCH_RESULT_BASE + MATCH_RESULT_SIZE above 2^32, or the map or query list reaching "
         "past 2^32 (a buffer past the end of the address space)"},
        {"BAD_GRID", 8, 1,
         "guided mode: MATCH_GUIDE's CELL_SHIFT outside 3..7, CELLS_X or CELLS_Y 0, or "
         "CELLS_X * CELLS_Y above MATCH_MAX_CELLS"},
        {"BAD_MAP", 9, 1,
         "guided mode: MAP_COUNT above MATCH_CACHE_SIZE, or a map entry outside the grid, with "
         "level_lo > level_hi or level_hi > 3, or out of cell order (no records)"},
        {"BAD_QUERY_LEVEL", 10, 1,
         "guided mode: a query record in memory with a level above 3 (no records)"}}},
      {"QUERY_SOURCE",
       0x08C,
       A::kReadWrite,
       0,
       1,
       "where the query descriptors come from",
       {{"MEMORY", 0, 1,
         "0: the extractor's output (MATCH_CTRL.START runs extraction, then matching); "
         "1: QUERY_COUNT descriptors at QUERY_BASE"}}},
      {"MAP_BASE", 0x090, A::kReadWrite, 0, 32, "byte address of map descriptor 0", {}},
      {"MAP_STRIDE",
       0x094,
       A::kReadWrite,
       0,
       16,
       "bytes from one map descriptor to the next (32: a packed list, 48 with MAP_BASE = "
       "records + 16: feature records)",
       {}},
      {"MAP_COUNT", 0x098, A::kReadWrite, 0, 24, "map descriptors (0 gives no-match records)", {}},
      {"QUERY_BASE", 0x0A0, A::kReadWrite, 0, 32, "byte address of query descriptor 0", {}},
      {"QUERY_STRIDE",
       0x0A4,
       A::kReadWrite,
       0,
       16,
       "bytes from one query descriptor to the next",
       {}},
      {"QUERY_COUNT",
       0x0A8,
       A::kReadWrite,
       0,
       12,
       "query descriptors in memory, 0..MAX_FEATURES",
       {}},
      {"MATCH_RESULT_BASE", 0x0B0, A::kReadWrite, 0, 32, "byte address of the match records", {}},
      {"MATCH_RESULT_SIZE", 0x0B4, A::kReadWrite, 0, 32, "bytes of match result buffer", {}},
      {"MATCH_COUNT", 0x0B8, A::kReadOnly, 0, 12, "match records the last run wrote", {}},
      {"MATCH_CYCLES",
       0x0BC,
       A::kReadOnly,
       0,
       32,
       "clock cycles of the last matching run, MATCH_CTRL.START to done",
       {}},
      {"MATCH_GUIDE",
       0x0C0,
       A::kReadWrite,
       0,
       24,
       "guided mode (docs/spec.md 9.1): map entries of GUIDED_ENTRY_BYTES at MAP_BASE, "
       "queries are feature records (MAP_STRIDE, QUERY_STRIDE in bytes as before)",
       {{"GUIDED", 0, 1, "1: the guided mode; 0: every query against the whole map"},
        {"CELL_SHIFT", 4, 3, "cells of 2^CELL_SHIFT level-0 pixels, 3..7"},
        {"CELLS_X", 8, 8, "cells a grid row, 1..255"},
        {"CELLS_Y", 16, 8, "grid rows, 1..255; CELLS_X * CELLS_Y <= MATCH_MAX_CELLS"}}},
      {"MATCH_WINDOW",
       0x0C4,
       A::kReadWrite,
       0,
       32,
       "guided mode: the window radius of a query of each level, level-0 pixels",
       {{"R0", 0, 8, "level 0"},
        {"R1", 8, 8, "level 1"},
        {"R2", 16, 8, "level 2"},
        {"R3", 24, 8, "level 3"}}},
  };
  check(t.registers);
}

}  // namespace eslam::gen
