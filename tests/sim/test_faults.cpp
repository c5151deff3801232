// The verilated accelerator (eslam_top through the driver, sim/rtl_accelerator)
// under abuse: read latencies from 1 to 200 cycles and long READY stalls on
// every channel (results still equal the golden model); SLVERR / DECERR on
// reads or writes of every buffer (the device reports exactly the flag of the
// failing direction and stops, no hang, the next frame is correct); a reset
// landing on a busy device in the middle of a frame and of a matching run (the
// next frame is correct); START and MATCH_CTRL.START while busy (ignored and
// flagged, the run's records equal the golden model); register misuse (a
// flag, a driver message, no write outside the result buffers); random
// register values for the extractor and for the matcher (every run ends with
// the flags the RTL headers specify, nothing is written outside the
// programmed buffers, and a run without flags, or truncated only, wrote the
// golden model's records). Flags are compared whole: register values, and
// the driver's message names exactly those flags.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/tables.h"
#include "driver/accelerator.h"
#include "driver/buffers.h"
#include "feature/extractor.h"
#include "feature/rank_order.h"
#include "io/records.h"
#include "match/brief_matcher.h"
#include "sim/axi_mem.h"
#include "sim/rtl_accelerator.h"
#include "support/errors.h"
#include "support/images.h"

namespace {

namespace t = eslam::tables;
using eslam::Descriptor;
using eslam::ExtractorConfig;
using eslam::Feature;
using eslam::GreyImage;
using eslam::MatchResult;
using namespace eslam::sim;  // AxiErrorOn, AxiResp, RtlAccelerator, RtlOptions
using eslam::test::block_noise_image;

std::vector<Descriptor> descriptors(const std::vector<Feature>& f) {
  std::vector<Descriptor> d;
  for (const Feature& x : f) d.push_back(x.descriptor);
  return d;
}

ExtractorConfig small_config() {
  ExtractorConfig c;
  c.max_features = 300;
  return c;
}

// The simulated memory regions (sim/rtl_accelerator.cpp).
constexpr uint32_t kImageRegion = t::kImageMaxWidth * t::kImageMaxHeight;
const uint32_t kScratchRegion = eslam::driver::scratch_bytes(t::kImageMaxWidth, t::kImageMaxHeight);
constexpr uint32_t kResultRegion = t::kMaxFeatures * t::kFeatureRecordBytes;
constexpr uint32_t kMapRegion = RtlAccelerator::kMaxMapDescriptors * t::kDescriptorBytes;
constexpr uint32_t kQueryRegion = t::kMaxFeatures * t::kDescriptorBytes;
constexpr uint32_t kMatchResultRegion = t::kMaxFeatures * t::kMatchRecordBytes;

struct Range {
  uint64_t base, size;
};

const std::vector<Range>& memory_regions() {
  static const std::vector<Range> r = {{RtlAccelerator::kImageBase, kImageRegion},
                                       {RtlAccelerator::kScratchBase, kScratchRegion},
                                       {RtlAccelerator::kResultBase, kResultRegion},
                                       {RtlAccelerator::kMapBase, kMapRegion},
                                       {RtlAccelerator::kQueryBase, kQueryRegion},
                                       {RtlAccelerator::kMatchResultBase, kMatchResultRegion}};
  return r;
}

// [addr, addr + n) lies inside one region.
bool in_memory(uint64_t addr, uint64_t n) {
  for (const Range& r : memory_regions())
    if (addr >= r.base && addr + n <= r.base + r.size) return true;
  return false;
}

// Every 32-bit address outside the regions answers DECERR: a stray read is an
// AXI read error the device must report, a stray write shows in write_errors.
void decerr_outside_memory(eslam::sim::AxiMem& m) {
  uint64_t next = 0;
  for (const Range& r : memory_regions()) {
    if (r.base > next) m.inject_error(next, r.base - next, AxiResp::kDecErr);
    next = r.base + r.size;
  }
  m.inject_error(next, (uint64_t{1} << 32) - next, AxiResp::kDecErr);
}

// "REG.FIELD" for every set bit of `value` in `reg` (ERROR_FLAGS or
// MATCH_ERROR_FLAGS), in field order.
std::vector<std::string> flag_names(const std::string& reg, uint32_t value) {
  std::vector<std::string> out;
  for (const auto& f : t::kRegisterFields)
    if (reg == f.reg && (value & f.mask)) out.push_back(reg + "." + f.name);
  return out;
}

// The flags a driver message explains ("ERROR_FLAGS.X: ...", "; MATCH_ERROR_FLAGS.Y:
// ..."), whole names in order: ERROR_FLAGS.X never matches inside
// MATCH_ERROR_FLAGS.X.
std::vector<std::string> flags_explained(const std::string& message) {
  static const std::regex flag("(^|[^A-Z_])((MATCH_)?ERROR_FLAGS\\.[A-Z_]+):");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(message.begin(), message.end(), flag);
       it != std::sregex_iterator(); ++it)
    out.push_back((*it)[2]);
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : " ") + x;
  return s.empty() ? "none" : s;
}

// The sizeof(T) bytes at `addr` as a T (a byte array: a record or a descriptor).
template <typename T>
T bytes_at(const eslam::sim::AxiMem& m, uint64_t addr) {
  const std::vector<uint8_t> b = m.read(addr, sizeof(T));
  T out{};
  std::copy(b.begin(), b.end(), out.begin());
  return out;
}

// The `count` records at `base`, unpacked as the driver reads them.
template <typename Record, typename T>
std::vector<T> records_at(const eslam::sim::AxiMem& m, uint64_t base, uint32_t count,
                          T (*unpack)(const Record&)) {
  std::vector<T> out;
  for (uint32_t i = 0; i < count; ++i)
    out.push_back(unpack(bytes_at<Record>(m, base + uint64_t{i} * sizeof(Record))));
  return out;
}

std::vector<Feature> features_at(const eslam::sim::AxiMem& m, uint64_t base, uint32_t count) {
  return records_at(m, base, count, eslam::unpack_feature);
}

std::vector<MatchResult> matches_at(const eslam::sim::AxiMem& m, uint64_t base, uint32_t count) {
  return records_at(m, base, count, eslam::unpack_match);
}

// The feature records at `base` (the device writes its heap's slots) in rank
// order, the golden model's.
std::vector<Feature> ranked_features_at(const eslam::sim::AxiMem& m, uint64_t base,
                                        uint32_t count) {
  return eslam::in_rank_order(features_at(m, base, count));
}

// The match records of a run that followed an extraction, put in the rank
// order of that extraction's features (both lists are in its heap's slot order).
std::vector<MatchResult> ranked_matches_at(const eslam::sim::AxiMem& m, uint64_t feature_base,
                                           uint32_t feature_count, uint64_t match_base,
                                           uint32_t match_count) {
  return eslam::permuted(matches_at(m, match_base, match_count),
                         eslam::rank_permutation(features_at(m, feature_base, feature_count)));
}

// The descriptors the golden model extracts from block_noise_image(w, h,
// seed) with `cfg`: a map to match frames against.
std::vector<Descriptor> map_of_image(int w, int h, uint64_t seed, const ExtractorConfig& cfg) {
  return descriptors(eslam::extract_features(block_noise_image(w, h, seed), cfg));
}

// One frame start to done on `acc` equals the golden model, features and
// matches against `map`.
void expect_frame_correct(RtlAccelerator& acc, const GreyImage& img, const ExtractorConfig& cfg,
                          const std::vector<Descriptor>& map, const std::string& what) {
  SCOPED_TRACE(what);
  const std::vector<Feature> want = eslam::extract_features(img, cfg);
  const eslam::sim::RtlFrameRun got = acc.session().extract_and_match(img, cfg, map);
  ASSERT_EQ(got.extraction.features.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k)
    ASSERT_TRUE(got.extraction.features[k] == want[k]) << "record " << k;
  EXPECT_EQ(got.matching.matches, eslam::match_descriptors(descriptors(want), map));
}

using eslam::test::error_of;

TEST(Faults, ReadLatenciesFrom1To200AndLongStalls) {
  const GreyImage img = block_noise_image(192, 144, 1);
  const ExtractorConfig cfg = small_config();
  const std::vector<Descriptor> map = map_of_image(192, 144, 2, cfg);
  for (unsigned latency : {1u, 2u, 13u, 64u, 200u}) {
    for (double stall : {0.0, 0.5, 0.85}) {
      RtlOptions o;
      o.read_latency = latency;
      o.stall = stall;
      o.seed = latency * 7 + static_cast<uint32_t>(stall * 100);
      RtlAccelerator acc(o);
      expect_frame_correct(acc, img, cfg, map,
                           "latency " + std::to_string(latency) + ", stall " + std::to_string(stall));
    }
  }
}

// Every buffer answering SLVERR or DECERR on the reads or the writes the case
// names (and only those: a buffer the device writes and reads back, the
// scratch, fails its reads alone): the run ends with exactly that flag (and
// the matcher, fed by the failed extraction, with EXTRACTION_FAILED), the
// driver names exactly those flags, and the next frame (errors cleared) is
// correct.
TEST(Faults, BusErrorsEndTheRunAndTheNextFrameIsCorrect) {
  const GreyImage img = block_noise_image(160, 120, 3);
  const ExtractorConfig cfg = small_config();
  const std::vector<Descriptor> map = map_of_image(160, 120, 4, cfg);
  constexpr uint32_t kRead = t::kRegErrorFlagsAxiReadErrorMask;
  constexpr uint32_t kWrite = t::kRegErrorFlagsAxiWriteErrorMask;
  constexpr uint32_t kExtFailed = t::kRegMatchErrorFlagsExtractionFailedMask;
  struct Case {
    const char* what;
    uint64_t base;
    uint64_t size;
    AxiErrorOn on;
    uint32_t flags;        // ERROR_FLAGS after the run
    uint32_t match_flags;  // MATCH_ERROR_FLAGS after the run
  };
  const Case cases[] = {
      {"image read", RtlAccelerator::kImageBase + 8 * 160, 8, AxiErrorOn::kReadsAndWrites, kRead,
       kExtFailed},
      {"scratch write", RtlAccelerator::kScratchBase + 64, 8, AxiErrorOn::kWrites, kWrite,
       kExtFailed},
      {"scratch read", RtlAccelerator::kScratchBase + 4096, 4096, AxiErrorOn::kReads, kRead,
       kExtFailed},
      {"result write", RtlAccelerator::kResultBase + 48 * 5, 8, AxiErrorOn::kWrites, kWrite,
       kExtFailed},
      {"map read", RtlAccelerator::kMapBase + 32 * 7, 8, AxiErrorOn::kReads, 0,
       t::kRegMatchErrorFlagsAxiReadErrorMask},
      {"match write", RtlAccelerator::kMatchResultBase + 8 * 3, 8, AxiErrorOn::kWrites, 0,
       t::kRegMatchErrorFlagsAxiWriteErrorMask},
  };
  for (AxiResp resp : {AxiResp::kSlvErr, AxiResp::kDecErr}) {
    RtlOptions o;
    o.stall = 0.2;
    RtlAccelerator acc(o);
    eslam::driver::Bus& bus = acc.bus();
    for (const Case& c : cases) {
      SCOPED_TRACE(std::string(c.what) + (resp == AxiResp::kSlvErr ? ", SLVERR" : ", DECERR"));
      acc.memory().inject_error(c.base, c.size, resp, c.on);
      const eslam::sim::AxiMemStats before = acc.memory().stats();
      const std::string m = error_of([&] { acc.session().extract_and_match(img, cfg, map); });
      const eslam::sim::AxiMemStats& after = acc.memory().stats();
      const bool read = c.on == AxiErrorOn::kReads || c.on == AxiErrorOn::kReadsAndWrites;
      // The fault hit the direction it names, and only that one.
      if (read) {
        EXPECT_GT(after.read_errors, before.read_errors);
        EXPECT_EQ(after.write_errors, before.write_errors);
      } else {
        EXPECT_GT(after.write_errors, before.write_errors);
        EXPECT_EQ(after.read_errors, before.read_errors);
      }
      const uint32_t flags = bus.read32(t::kRegErrorFlags);
      const uint32_t match_flags = bus.read32(t::kRegMatchErrorFlags);
      EXPECT_EQ(flags, c.flags) << joined(flag_names("ERROR_FLAGS", flags));
      EXPECT_EQ(match_flags, c.match_flags) << joined(flag_names("MATCH_ERROR_FLAGS", match_flags));
      // extract_and_match reports the extraction's flags first.
      const std::vector<std::string> named = c.flags
                                                 ? flag_names("ERROR_FLAGS", c.flags)
                                                 : flag_names("MATCH_ERROR_FLAGS", c.match_flags);
      EXPECT_EQ(flags_explained(m), named) << m;
      acc.memory().clear_errors();
      EXPECT_TRUE(acc.memory().idle());
      expect_frame_correct(acc, img, cfg, map, std::string("after ") + c.what);
    }
    // Matching alone: a failing query read.
    acc.memory().inject_error(RtlAccelerator::kQueryBase + 32, 8, resp, AxiErrorOn::kReads);
    const std::vector<Descriptor> q = map;
    const std::string m = error_of([&] { acc.session().match(q, map); });
    EXPECT_EQ(bus.read32(t::kRegMatchErrorFlags), t::kRegMatchErrorFlagsAxiReadErrorMask);
    EXPECT_EQ(flags_explained(m), std::vector<std::string>{"MATCH_ERROR_FLAGS.AXI_READ_ERROR"})
        << m;
    acc.memory().clear_errors();
    EXPECT_EQ(acc.session().match(q, map).matches, eslam::match_descriptors(q, map));
  }
}

// A reset in the middle of a frame (at several points: level 0, a later level,
// the heap flush, matching) lands on a busy device (checked: the matcher's
// run, which covers the extraction, and the extractor while it extracts) and
// leaves a device in its reset state whose next frame is correct.
TEST(Faults, ResetInTheMiddleOfAFrame) {
  const GreyImage img = block_noise_image(192, 144, 5);
  const ExtractorConfig cfg = small_config();
  const std::vector<Descriptor> map = map_of_image(192, 144, 6, cfg);
  RtlOptions o;
  o.stall = 0.1;
  RtlAccelerator acc(o);
  const eslam::sim::RtlFrameRun first = acc.session().extract_and_match(img, cfg, map);
  const uint64_t frame = first.matching.cycles;
  const uint64_t extraction = first.extraction.cycles;
  eslam::driver::Bus& bus = acc.bus();
  for (uint64_t at : {uint64_t{50}, uint64_t{5'000}, frame / 2, frame - 20'000, frame - 200}) {
    SCOPED_TRACE("reset after " + std::to_string(at) + " of " + std::to_string(frame) +
                 " cycles (extraction " + std::to_string(extraction) + ")");
    eslam::driver::Accelerator& d = acc.device();
    eslam::driver::ExtractionConfig e;
    e.image_base = RtlAccelerator::kImageBase;
    e.image_stride = eslam::driver::padded_stride(img.width);
    e.image_width = static_cast<uint32_t>(img.width);
    e.image_height = static_cast<uint32_t>(img.height);
    e.scratch_base = RtlAccelerator::kScratchBase;
    e.scratch_size = eslam::driver::scratch_bytes(img.width, img.height);
    e.result_base = RtlAccelerator::kResultBase;
    e.result_size = 1024 * t::kFeatureRecordBytes;
    e.max_features = 300;
    eslam::driver::MatchConfig m;
    m.source = eslam::driver::QuerySource::kExtractor;
    m.map_base = RtlAccelerator::kMapBase;
    m.map_count = static_cast<uint32_t>(map.size());
    m.result_base = RtlAccelerator::kMatchResultBase;
    m.result_size = 1024 * t::kMatchRecordBytes;
    d.configure(e);
    d.configure_match(m);
    d.start_match();
    acc.run_cycles(at);
    // The reset must land on a run in progress, or it tests nothing.
    const uint32_t match_status = bus.read32(t::kRegMatchStatus);
    const uint32_t status = bus.read32(t::kRegStatus);
    ASSERT_TRUE(match_status & t::kRegMatchStatusBusyMask) << "MATCH_STATUS " << match_status;
    if (at < extraction) {
      EXPECT_TRUE(status & t::kRegStatusBusyMask) << "STATUS " << status;
    }
    acc.system_reset();
    EXPECT_TRUE(acc.memory().idle());
    d.check_device();
    EXPECT_EQ(bus.read32(t::kRegStatus), t::kRegStatusReset);
    EXPECT_EQ(bus.read32(t::kRegMatchStatus), t::kRegMatchStatusReset);
    expect_frame_correct(acc, img, cfg, map, "the frame after the reset");
  }
}

// START during a run is ignored and flagged (written behind the driver's
// back, which refuses it): exactly START_WHILE_BUSY, the run's records equal
// the golden model (the stray START neither restarted nor cut the run), and
// the next START clears the flag. Early in level 0, in the middle and near
// the end of the run; the same for MATCH_CTRL.START during a matching run
// from memory and during a run that follows the extractor (while it extracts
// and while it matches).
TEST(Faults, StartWhileBusyIsIgnoredAndFlagged) {
  const GreyImage img = block_noise_image(160, 120, 7);
  const ExtractorConfig cfg = small_config();
  RtlAccelerator acc(RtlOptions{});  // no stalls: every run takes the same cycles
  eslam::driver::Accelerator& d = acc.device();
  eslam::driver::Bus& bus = acc.bus();
  const eslam::sim::AxiMem& mem = acc.memory();
  const std::vector<Feature> want = eslam::extract_features(img, cfg);
  eslam::driver::WaitBudget budget;
  budget.cycles = 5'000'000;

  const uint32_t run = acc.session().extract(img, cfg).cycles;  // leaves the device configured for this image
  for (uint64_t at : {uint64_t{1000}, uint64_t{run / 2}, uint64_t{run - 300}}) {
    SCOPED_TRACE("START after " + std::to_string(at) + " of " + std::to_string(run) + " cycles");
    d.start();
    acc.run_cycles(at);
    ASSERT_TRUE(bus.read32(t::kRegStatus) & t::kRegStatusBusyMask);
    EXPECT_NE(error_of([&] { d.start(); }).find("busy"), std::string::npos);
    bus.write32(t::kRegCtrl, t::kRegCtrlStartMask);
    EXPECT_EQ(bus.read32(t::kRegErrorFlags), t::kRegErrorFlagsStartWhileBusyMask);
    d.wait_done(budget);
    EXPECT_EQ(bus.read32(t::kRegErrorFlags), t::kRegErrorFlagsStartWhileBusyMask);
    const std::string m = error_of([&] { d.result(); });
    EXPECT_EQ(flags_explained(m), std::vector<std::string>{"ERROR_FLAGS.START_WHILE_BUSY"}) << m;
    ASSERT_EQ(bus.read32(t::kRegFeatureCount), want.size());
    EXPECT_TRUE(ranked_features_at(mem, RtlAccelerator::kResultBase,
                                   bus.read32(t::kRegFeatureCount)) == want)
        << "the run's records differ from the golden model's";
    EXPECT_EQ(acc.session().extract(img, cfg).features, want);  // START cleared the flag
  }

  // The matcher: MATCH_CTRL.START during a matching run from memory.
  const std::vector<Descriptor> q = descriptors(want);
  const std::vector<MatchResult> want_matches = eslam::match_descriptors(q, q);
  const uint32_t match_run = acc.session().match(q, q).cycles;  // configured: queries and map in memory
  for (uint64_t at : {uint64_t{2000}, uint64_t{match_run / 2}, uint64_t{match_run - 100}}) {
    SCOPED_TRACE("MATCH_CTRL.START after " + std::to_string(at) + " of " +
                 std::to_string(match_run) + " cycles");
    d.start_match();
    acc.run_cycles(at);
    ASSERT_TRUE(bus.read32(t::kRegMatchStatus) & t::kRegMatchStatusBusyMask);
    EXPECT_NE(error_of([&] { d.start_match(); }).find("busy"), std::string::npos);
    bus.write32(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
    d.wait_match_done(budget);
    EXPECT_EQ(bus.read32(t::kRegMatchErrorFlags), t::kRegMatchErrorFlagsStartWhileBusyMask);
    const std::string mm = error_of([&] { d.match_result(); });
    EXPECT_EQ(flags_explained(mm), std::vector<std::string>{"MATCH_ERROR_FLAGS.START_WHILE_BUSY"})
        << mm;
    ASSERT_EQ(bus.read32(t::kRegMatchCount), want_matches.size());
    EXPECT_TRUE(matches_at(mem, RtlAccelerator::kMatchResultBase, bus.read32(t::kRegMatchCount)) ==
                want_matches)
        << "the run's records differ from the golden model's";
    EXPECT_EQ(acc.session().match(q, q).matches, want_matches);
  }

  // MATCH_CTRL.START while the run follows the extractor: during the
  // extraction and during the matching after it.
  const eslam::sim::RtlFrameRun frame = acc.session().extract_and_match(img, cfg, q);  // QUERY_SOURCE 0
  for (uint64_t at : {uint64_t{3000}, uint64_t{frame.matching.cycles - 2000}}) {
    SCOPED_TRACE("MATCH_CTRL.START after " + std::to_string(at) + " of " +
                 std::to_string(frame.matching.cycles) + " cycles of a frame");
    d.start_match();
    acc.run_cycles(at);
    ASSERT_TRUE(bus.read32(t::kRegMatchStatus) & t::kRegMatchStatusBusyMask);
    bus.write32(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
    d.wait_match_done(budget);
    d.wait_done(budget);
    EXPECT_EQ(bus.read32(t::kRegErrorFlags), 0u);
    EXPECT_EQ(bus.read32(t::kRegMatchErrorFlags), t::kRegMatchErrorFlagsStartWhileBusyMask);
    EXPECT_TRUE(ranked_features_at(mem, RtlAccelerator::kResultBase,
                                   bus.read32(t::kRegFeatureCount)) == want)
        << "the frame's feature records differ from the golden model's";
    EXPECT_TRUE(ranked_matches_at(mem, RtlAccelerator::kResultBase, bus.read32(t::kRegFeatureCount),
                                  RtlAccelerator::kMatchResultBase,
                                  bus.read32(t::kRegMatchCount)) == want_matches)
        << "the frame's match records differ from the golden model's";
    const eslam::sim::RtlFrameRun next = acc.session().extract_and_match(img, cfg, q);  // flag cleared
    EXPECT_EQ(next.extraction.features, want);
    EXPECT_EQ(next.matching.matches, want_matches);
  }
}

// The extraction's configuration a test programs, as raw register writes (the
// driver's range checks are bypassed, so the device sees every value).
struct RawConfig {
  uint32_t image_base = RtlAccelerator::kImageBase;
  uint32_t stride = 160;
  uint32_t width = 160;
  uint32_t height = 120;
  uint32_t scratch_base = RtlAccelerator::kScratchBase;
  uint32_t scratch_size = eslam::driver::scratch_bytes(160, 120);
  uint32_t result_base = RtlAccelerator::kResultBase;
  uint32_t result_size = 1024 * t::kFeatureRecordBytes;
  uint32_t thresholds = (7u << 8) | 20u;
  uint32_t n = 300;
};

// Writes each {register offset, value}, in order, behind the driver's checks.
void write_registers(eslam::driver::Bus& bus,
                     std::initializer_list<std::pair<uint32_t, uint32_t>> registers) {
  for (const auto& [offset, value] : registers) bus.write32(offset, value);
}

void write_raw(eslam::driver::Bus& bus, const RawConfig& c) {
  write_registers(bus, {{t::kRegImageBase, c.image_base}, {t::kRegImageStride, c.stride},
                        {t::kRegImageWidth, c.width}, {t::kRegImageHeight, c.height},
                        {t::kRegScratchBase, c.scratch_base}, {t::kRegScratchSize, c.scratch_size},
                        {t::kRegResultBase, c.result_base}, {t::kRegResultSize, c.result_size},
                        {t::kRegFastThreshold, c.thresholds}, {t::kRegMaxFeatures, c.n}});
}

// What a run ends with: its flags and the records it wrote.
template <typename Record>
struct Outcome {
  uint32_t flags = 0;
  std::vector<Record> records;
  std::vector<Record> kept;  // every record, before truncate_to

  // Cuts the records to the `room` of the result buffer, raising `truncated`
  // (the RESULT_TRUNCATED flag) when some do not fit.
  void truncate_to(size_t room, uint32_t truncated) {
    kept = records;
    if (records.size() <= room) return;
    flags |= truncated;
    records.resize(room);
  }
};

// A buffer [base, base + size) that does not end at or below 2^32 (BAD_RANGE).
bool past_top(uint32_t base, uint32_t size) {
  return uint64_t{base} + size > (uint64_t{1} << 32);
}

// The outcome rtl/eslam_orb_extractor.sv's header specifies for `c` (values
// within the register widths): the setup flags (SCRATCH_TOO_SMALL only for a
// supported size), else an AXI read error when a beat of level 0 lies outside
// memory (the records dropped), else the golden model's records of the image
// as the device sees it, cut to the buffer with RESULT_TRUNCATED.
Outcome<Feature> expected_extraction(const eslam::sim::AxiMem& m, const RawConfig& c) {
  Outcome<Feature> o;
  const bool bad_size =
      c.width < uint32_t{t::kImageMinWidth} || c.width > uint32_t{t::kImageMaxWidth} ||
      c.height < uint32_t{t::kImageMinHeight} || c.height > uint32_t{t::kImageMaxHeight};
  const uint32_t main = c.thresholds & t::kRegFastThresholdMainMask;
  const uint32_t fallback =
      (c.thresholds & t::kRegFastThresholdFallbackMask) >> t::kRegFastThresholdFallbackLsb;
  if (bad_size) o.flags |= t::kRegErrorFlagsBadSizeMask;
  if (c.image_base % 8 || c.stride % 8 || c.stride < c.width || c.scratch_base % 8 ||
      c.result_base % 8 || c.result_size % 8)
    o.flags |= t::kRegErrorFlagsBadAlignMask;
  if (c.n == 0 || c.n > uint32_t{t::kMaxFeatures}) o.flags |= t::kRegErrorFlagsBadNMask;
  if (fallback > main) o.flags |= t::kRegErrorFlagsBadThresholdMask;
  if (past_top(c.scratch_base, c.scratch_size) || past_top(c.result_base, c.result_size))
    o.flags |= t::kRegErrorFlagsBadRangeMask;
  if (!bad_size && eslam::driver::scratch_bytes(static_cast<int>(c.width),
                                                static_cast<int>(c.height)) > c.scratch_size)
    o.flags |= t::kRegErrorFlagsScratchTooSmallMask;
  if (o.flags != 0) return o;
  const uint32_t row_bytes = (c.width + 7) / 8 * 8;  // whole beats
  GreyImage img(static_cast<int>(c.width), static_cast<int>(c.height));
  for (uint32_t y = 0; y < c.height; ++y) {
    const uint64_t row = uint64_t{c.image_base} + uint64_t{y} * c.stride;
    if (!in_memory(row, row_bytes)) {
      o.flags = t::kRegErrorFlagsAxiReadErrorMask;
      return o;
    }
    const std::vector<uint8_t> px = m.read(row, c.width);
    std::copy(px.begin(), px.end(), img.pixels.begin() + static_cast<std::ptrdiff_t>(y) * c.width);
  }
  ExtractorConfig cfg;
  cfg.fast_threshold = static_cast<int>(main);
  cfg.fast_threshold_low = static_cast<int>(fallback);
  cfg.max_features = static_cast<int>(c.n);
  o.records = eslam::extract_features(img, cfg);
  o.truncate_to(c.result_size / t::kFeatureRecordBytes, t::kRegErrorFlagsResultTruncatedMask);
  return o;
}

// The bytes of every region.
struct Snapshot {
  std::vector<std::vector<uint8_t>> bytes;
  explicit Snapshot(const eslam::sim::AxiMem& m) {
    for (const Range& r : memory_regions()) bytes.push_back(m.read(r.base, r.size));
  }
};

std::string hex(uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%llx", static_cast<unsigned long long>(v));
  return s;
}

// The address of the first byte that differs between the snapshots outside
// the allowed ranges, or "".
std::string first_change_outside(const Snapshot& before, const Snapshot& after,
                                 const std::vector<Range>& allowed) {
  const std::vector<Range>& regions = memory_regions();
  for (size_t k = 0; k < regions.size(); ++k) {
    const std::vector<uint8_t>& b = before.bytes[k];
    const std::vector<uint8_t>& a = after.bytes[k];
    for (auto it = std::mismatch(b.begin(), b.end(), a.begin()); it.first != b.end();
         it = std::mismatch(it.first + 1, b.end(), it.second + 1)) {
      const uint64_t addr = regions[k].base + static_cast<uint64_t>(it.first - b.begin());
      bool ok = false;
      for (const Range& r : allowed) ok = ok || (addr >= r.base && addr < r.base + r.size);
      if (!ok) return "byte at " + hex(addr);
    }
  }
  return "";
}

// What a run changes in memory: a snapshot of every region and the count of
// failed writes when it is made; expect_writes_only_in() compares after the run.
class WriteWatch {
 public:
  explicit WriteWatch(const eslam::sim::AxiMem& m)
      : m_(m), before_(m), write_errors_(m.stats().write_errors) {}

  // No byte changed outside `allowed` (`what` names them in a failure) and no
  // write went outside memory.
  void expect_writes_only_in(const std::vector<Range>& allowed, const std::string& what) const {
    EXPECT_EQ(first_change_outside(before_, Snapshot(m_), allowed), "")
        << "a write outside " << what;
    EXPECT_EQ(m_.stats().write_errors, write_errors_) << "a write outside memory";
  }

 private:
  const eslam::sim::AxiMem& m_;
  const Snapshot before_;
  const uint64_t write_errors_;
};

// Clears every interrupt event and writes `start_mask` to `ctrl` (CTRL or
// MATCH_CTRL): a run started on raw register values.
void start_raw(eslam::driver::Bus& bus, uint32_t ctrl, uint32_t start_mask) {
  bus.write32(t::kRegIrqStatus, t::kRegIrqStatusMask);
  bus.write32(ctrl, start_mask);
}

// The wait for a run started raw: enough for any of them, so a hang throws.
eslam::driver::WaitBudget raw_run_budget() {
  eslam::driver::WaitBudget budget;
  budget.cycles = 8'000'000;
  return budget;
}

// Expects the flags of `reg` (ERROR_FLAGS or MATCH_ERROR_FLAGS) a run raised
// to be `want`, and the driver's `message` to name exactly those raised.
void expect_flags(const std::string& reg, uint32_t raised, uint32_t want,
                  const std::string& message) {
  EXPECT_EQ(raised, want) << "raised " << joined(flag_names(reg, raised)) << ", want "
                          << joined(flag_names(reg, want));
  EXPECT_EQ(flags_explained(message), flag_names(reg, raised)) << message;
}

// Runs one extraction from raw registers; returns the ERROR_FLAGS (0 when
// fine) and checks them, FEATURE_COUNT and the records against
// expected_extraction(), that the driver names exactly the flags raised, and
// that no byte outside the programmed scratch and result buffers changed.
uint32_t run_raw(RtlAccelerator& acc, const RawConfig& c, const std::string& what) {
  SCOPED_TRACE(what);
  eslam::driver::Bus& bus = acc.bus();
  eslam::driver::Accelerator& d = acc.device();
  const Outcome<Feature> want = expected_extraction(acc.memory(), c);
  const WriteWatch watch(acc.memory());
  write_raw(bus, c);
  start_raw(bus, t::kRegCtrl, t::kRegCtrlStartMask);
  d.wait_done(raw_run_budget());  // throws on a hang
  const uint32_t flags = bus.read32(t::kRegErrorFlags);
  expect_flags("ERROR_FLAGS", flags, want.flags, error_of([&] { d.result(); }));
  const uint32_t count = bus.read32(t::kRegFeatureCount);
  EXPECT_EQ(count, want.records.size());
  if (count == want.records.size()) {
    const std::vector<Feature> got = ranked_features_at(acc.memory(), c.result_base, count);
    if (want.flags & t::kRegErrorFlagsResultTruncatedMask) {
      // The buffer's room of the kept records (slots 0..room - 1),
      // each once.
      for (size_t i = 0; i < got.size(); ++i) {
        EXPECT_NE(std::find(want.kept.begin(), want.kept.end(), got[i]), want.kept.end())
            << "record " << i << " is not one the golden model keeps";
        if (i > 0) {
      EXPECT_FALSE(got[i] == got[i - 1]) << "record " << i << " twice";
    }
      }
    } else {
      EXPECT_TRUE(got == want.records) << "the records differ from the golden model's";
    }
  }
  watch.expect_writes_only_in({{c.scratch_base, c.scratch_size}, {c.result_base, c.result_size}},
                              "the scratch and result buffers");
  return flags;
}

// Fills the regions with known bytes so changes show, and puts `img` at the
// image base with `stride`.
void prime(RtlAccelerator& acc, const GreyImage& img, uint32_t stride) {
  eslam::sim::AxiMem& m = acc.memory();
  m.write(RtlAccelerator::kImageBase, eslam::test::random_bytes(kImageRegion, 11));
  for (int y = 0; y < img.height; ++y)
    m.write(RtlAccelerator::kImageBase + static_cast<uint32_t>(y) * stride, img.row(y),
            static_cast<size_t>(img.width));
  m.fill(RtlAccelerator::kScratchBase, kScratchRegion, 0x5A);
  m.fill(RtlAccelerator::kResultBase, kResultRegion, 0xC3);
  m.write(RtlAccelerator::kMapBase, eslam::test::random_bytes(kMapRegion, 12));
  m.write(RtlAccelerator::kQueryBase, eslam::test::random_bytes(kQueryRegion, 13));
  m.fill(RtlAccelerator::kMatchResultBase, kMatchResultRegion, 0x3C);
}

TEST(Faults, RegisterMisuseRaisesAFlagAndWritesNothingOutside) {
  const GreyImage img = block_noise_image(160, 120, 8);
  RtlAccelerator acc(RtlOptions{});
  prime(acc, img, 160);
  struct Case {
    const char* what;
    uint32_t flag;
    std::function<void(RawConfig&)> set;
  };
  const std::vector<Case> cases = {
      {"width 0", t::kRegErrorFlagsBadSizeMask, [](RawConfig& c) { c.width = 0; }},
      {"width 4095", t::kRegErrorFlagsBadSizeMask, [](RawConfig& c) { c.width = 4095; c.stride = 4096; }},
      {"height 0", t::kRegErrorFlagsBadSizeMask, [](RawConfig& c) { c.height = 0; }},
      {"height 2000", t::kRegErrorFlagsBadSizeMask, [](RawConfig& c) { c.height = 2000; }},
      {"width 63", t::kRegErrorFlagsBadSizeMask, [](RawConfig& c) { c.width = 63; }},
      {"stride 161", t::kRegErrorFlagsBadAlignMask, [](RawConfig& c) { c.stride = 161; }},
      {"stride below width", t::kRegErrorFlagsBadAlignMask, [](RawConfig& c) { c.stride = 152; }},
      {"image base +4", t::kRegErrorFlagsBadAlignMask, [](RawConfig& c) { c.image_base += 4; }},
      {"result base +2", t::kRegErrorFlagsBadAlignMask, [](RawConfig& c) { c.result_base += 2; }},
      {"result size 100", t::kRegErrorFlagsBadAlignMask, [](RawConfig& c) { c.result_size = 100; }},
      {"N 0", t::kRegErrorFlagsBadNMask, [](RawConfig& c) { c.n = 0; }},
      {"N 1025", t::kRegErrorFlagsBadNMask, [](RawConfig& c) { c.n = 1025; }},
      {"fallback above main", t::kRegErrorFlagsBadThresholdMask,
       [](RawConfig& c) { c.thresholds = (30u << 8) | 20u; }},
      {"scratch too small", t::kRegErrorFlagsScratchTooSmallMask,
       [](RawConfig& c) { c.scratch_size = 1000; }},
      {"result buffer of 10 records", t::kRegErrorFlagsResultTruncatedMask,
       [](RawConfig& c) { c.result_size = 10 * t::kFeatureRecordBytes; c.result_base += 480; }},
      {"result buffer of 0 bytes", t::kRegErrorFlagsResultTruncatedMask,
       [](RawConfig& c) { c.result_size = 0; }},
      {"result buffer past 2^32", t::kRegErrorFlagsBadRangeMask,
       [](RawConfig& c) { c.result_base = 0xFFFF'FF00u; c.result_size = 0x108; }},
      {"scratch buffer past 2^32", t::kRegErrorFlagsBadRangeMask,
       [](RawConfig& c) { c.scratch_base = 0xFFFF'F000u; }},
  };
  for (const Case& k : cases) {
    RawConfig c;
    k.set(c);
    EXPECT_EQ(run_raw(acc, c, k.what), k.flag) << k.what;
  }
  EXPECT_EQ(acc.bus().read32(t::kRegFeatureCount), 0u);  // the 0-byte buffer
  // And a correct frame after all of them.
  RawConfig good;
  EXPECT_EQ(run_raw(acc, good, "good"), 0u);
  EXPECT_EQ(acc.bus().read32(t::kRegFeatureCount), 300u);
}

// Random register values, most of them wrong: every run ends with the flags
// the extractor's header specifies (expected_extraction), nothing is written
// outside the scratch and result buffers as programmed, and a run without
// flags wrote the golden model's records of the image as programmed (base,
// stride, size, thresholds, N). Reads past the regions answer DECERR (an AXI
// read error, not a failed test).
TEST(Faults, RandomRegisterValuesNeverWriteOutsideTheBuffers) {
  RtlAccelerator acc(RtlOptions{});
  decerr_outside_memory(acc.memory());
  const GreyImage img = block_noise_image(400, 300, 9);
  prime(acc, img, 400);
  std::mt19937 rng(2024);
  auto pick = [&](uint32_t lo, uint32_t hi) {
    return std::uniform_int_distribution<uint32_t>(lo, hi)(rng);
  };
  int clean = 0;
  // Each field is wild with probability 1/6, else plausible.
  auto wild = [&] { return pick(0, 5) == 0; };
  for (int i = 0; i < 40; ++i) {
    RawConfig c;
    c.width = wild() ? (pick(0, 1) ? pick(0, 63) : pick(1281, 4095)) : pick(64, 320);
    c.height = wild() ? pick(0, 4095) : pick(64, 240);
    c.stride = wild() ? pick(0, 2047) : (c.width + 7) / 8 * 8 + 8 * pick(0, 16);
    c.image_base = RtlAccelerator::kImageBase + (wild() ? pick(0, 4095) : 8 * pick(0, 4096));
    const uint32_t s_off = wild() ? pick(0, kScratchRegion) : 8 * pick(0, 1024);
    c.scratch_base = RtlAccelerator::kScratchBase + s_off;
    const uint32_t s_room = kScratchRegion - s_off;  // the buffer stays in memory
    c.scratch_size = wild() ? pick(0, s_room) : s_room - std::min(s_room, 8 * pick(0, 1024));
    const uint32_t r_off = wild() ? pick(0, kResultRegion) : 8 * pick(0, 512);
    c.result_base = RtlAccelerator::kResultBase + r_off;
    c.result_size = pick(0, kResultRegion - r_off);
    if (!wild()) c.result_size &= ~7u;
    const uint32_t main = pick(0, 255);
    c.thresholds = wild() ? pick(0, 0xFFFF) : ((pick(0, main) << 8) | main);
    c.n = wild() ? pick(0, 4095) : pick(1, 1024);
    if (run_raw(acc, c, "random case " + std::to_string(i)) == 0) ++clean;
  }
  EXPECT_GT(clean, 5) << "too few random cases ran without a flag";
}

// The matcher's configuration, as raw register writes.
struct RawMatchConfig {
  bool follow = false;  // QUERY_SOURCE 0: the extractor's features (its registers: a RawConfig{})
  uint32_t map_base = RtlAccelerator::kMapBase;
  uint32_t map_stride = t::kDescriptorBytes;
  uint32_t map_count = 0;
  uint32_t query_base = RtlAccelerator::kQueryBase;
  uint32_t query_stride = t::kDescriptorBytes;
  uint32_t query_count = 0;
  uint32_t result_base = RtlAccelerator::kMatchResultBase;
  uint32_t result_size = kMatchResultRegion;
};

void write_raw_match(eslam::driver::Bus& bus, const RawMatchConfig& c) {
  write_registers(bus, {{t::kRegQuerySource, c.follow ? 0u : t::kRegQuerySourceMemoryMask},
                        {t::kRegMapBase, c.map_base}, {t::kRegMapStride, c.map_stride},
                        {t::kRegMapCount, c.map_count}, {t::kRegQueryBase, c.query_base},
                        {t::kRegQueryStride, c.query_stride}, {t::kRegQueryCount, c.query_count},
                        {t::kRegMatchResultBase, c.result_base},
                        {t::kRegMatchResultSize, c.result_size}});
}

// The outcome rtl/eslam_brief_matcher.sv's header specifies for `c` (values
// within the register widths; `extracted`: the extractor's descriptors when
// following it): the setup flags; else, from memory, no queries end the run
// at once; a query, then a map descriptor outside memory ends it with an AXI
// read error and no records (following the extractor with no features only
// tile 0 is read); else the golden matcher's records, cut to the buffer with
// RESULT_TRUNCATED.
Outcome<MatchResult> expected_match(const eslam::sim::AxiMem& m, const RawMatchConfig& c,
                                    const std::vector<Descriptor>& extracted) {
  Outcome<MatchResult> o;
  const uint32_t desc = t::kDescriptorBytes;
  bool bad_align = c.result_base % 8 || c.result_size % 8;
  if (c.map_count != 0 && (c.map_base % 8 || c.map_stride % 8 || c.map_stride < desc))
    bad_align = true;
  if (!c.follow && c.query_count != 0 &&
      (c.query_base % 8 || c.query_stride % 8 || c.query_stride < desc))
    bad_align = true;
  if (bad_align) o.flags |= t::kRegMatchErrorFlagsBadAlignMask;
  if (!c.follow && c.query_count > uint32_t{t::kMaxFeatures})
    o.flags |= t::kRegMatchErrorFlagsBadQueryCountMask;
  if (past_top(c.result_base, c.result_size)) o.flags |= t::kRegMatchErrorFlagsBadRangeMask;
  if (o.flags != 0) return o;
  std::vector<Descriptor> queries = extracted;
  if (!c.follow) {
    if (c.query_count == 0) return o;
    for (uint32_t k = 0; k < c.query_count; ++k) {
      const uint64_t a = uint64_t{c.query_base} + uint64_t{k} * c.query_stride;
      if (!in_memory(a, desc)) {
        o.flags = t::kRegMatchErrorFlagsAxiReadErrorMask;
        return o;
      }
      queries.push_back(bytes_at<Descriptor>(m, a));
    }
  }
  const uint32_t read =
      queries.empty() ? std::min<uint32_t>(c.map_count, t::kMatchCacheSize) : c.map_count;
  std::vector<Descriptor> map;
  for (uint32_t j = 0; j < read; ++j) {
    const uint64_t a = uint64_t{c.map_base} + uint64_t{j} * c.map_stride;
    if (!in_memory(a, desc)) {
      o.flags = t::kRegMatchErrorFlagsAxiReadErrorMask;
      return o;
    }
    map.push_back(bytes_at<Descriptor>(m, a));
  }
  o.records = eslam::match_descriptors(queries, map);
  o.truncate_to(c.result_size / t::kMatchRecordBytes, t::kRegMatchErrorFlagsResultTruncatedMask);
  return o;
}

// Clock cycles a matching run of `c` takes at most, about: every query
// against every map word read before the first descriptor outside memory
// (the rest of its tile included).
uint64_t match_cost(const RawMatchConfig& c, size_t extracted) {
  uint64_t queries = c.follow ? extracted : c.query_count;
  if (!c.follow && c.query_count > uint32_t{t::kMaxFeatures}) queries = 0;  // BAD_QUERY_COUNT
  uint64_t read = c.map_count;
  for (uint64_t j = 0; j < c.map_count; ++j) {
    if (j > 64 * uint64_t{t::kMatchCacheSize}) return ~uint64_t{0};
    if (!in_memory(uint64_t{c.map_base} + j * c.map_stride, t::kDescriptorBytes)) {
      read = std::min<uint64_t>(c.map_count, (j / t::kMatchCacheSize + 1) * t::kMatchCacheSize);
      break;
    }
  }
  return queries * (read / t::kMatchLanes + 1) + 4 * (read + queries);
}

// Random matcher register values (map, queries from memory or the extractor,
// result buffer), many of them wrong: every run ends with the flags the
// matcher's header specifies (expected_match), nothing is written outside the
// programmed match result buffer (and, following the extractor, its scratch
// and result buffers), and a run without flags, or truncated only, wrote the
// golden matcher's records of the queries and map as programmed, for maps of
// up to several tiles.
TEST(Faults, RandomMatcherRegisterValuesNeverWriteOutsideTheResultBuffer) {
  RtlAccelerator acc(RtlOptions{});
  eslam::sim::AxiMem& mem = acc.memory();
  eslam::driver::Bus& bus = acc.bus();
  eslam::driver::Accelerator& d = acc.device();
  decerr_outside_memory(mem);
  const GreyImage img = block_noise_image(160, 120, 10);
  prime(acc, img, 160);
  const RawConfig extraction;  // for the runs that follow the extractor
  // Their queries come in the extractor's slot order (the same for every run
  // of one image): the golden model's features as the device writes them.
  ASSERT_EQ(run_raw(acc, extraction, "the extraction the matcher follows"), 0u);
  const std::vector<Feature> extracted =
      features_at(mem, extraction.result_base, bus.read32(t::kRegFeatureCount));
  ASSERT_TRUE(eslam::in_rank_order(extracted) == eslam::extract_features(img, small_config()));
  std::mt19937 rng(77);
  auto pick = [&](uint32_t lo, uint32_t hi) {
    return std::uniform_int_distribution<uint32_t>(lo, hi)(rng);
  };
  // Each field is wild with probability 1/8, else plausible.
  auto wild = [&] { return pick(0, 7) == 0; };
  auto stride = [&] {
    return wild() ? pick(0, 0xFFFF) : t::kDescriptorBytes + 8 * (pick(0, 1) ? 0 : pick(1, 4));
  };
  int compared = 0, compared_truncated = 0, compared_tiled = 0;
  for (int i = 0; i < 40; ++i) {
    RawMatchConfig c;
    do {
      c.follow = pick(0, 4) == 0;
      c.map_stride = stride();
      c.map_count = wild() ? pick(0, 0xFFFFFF) : pick(0, 3 * t::kMatchCacheSize);
      switch (pick(0, 3)) {
        case 0:  // anywhere about the map memory
          c.map_base = RtlAccelerator::kMapBase - 4096 + 8 * pick(0, (kMapRegion + 8192) / 8);
          break;
        case 1:  // near its end: the map runs off it within a few tiles
          c.map_base = RtlAccelerator::kMapBase + kMapRegion - 8 * pick(0, 12 * t::kMatchCacheSize);
          break;
        default:
          c.map_base = RtlAccelerator::kMapBase + 8 * pick(0, 4096);
      }
      if (wild()) c.map_base += pick(1, 7);
      c.query_count = wild() ? pick(0, 4095) : pick(0, 200);
      c.query_stride = stride();
      c.query_base =
          RtlAccelerator::kQueryBase + (wild() ? pick(0, kQueryRegion + 4096) : 8 * pick(0, 64));
      const uint32_t r_off = wild() ? pick(0, kMatchResultRegion) : 8 * pick(0, 128);
      c.result_base = RtlAccelerator::kMatchResultBase + r_off;
      const uint32_t room = kMatchResultRegion - r_off;  // the buffer stays in memory
      const uint32_t queries = c.follow ? static_cast<uint32_t>(extracted.size()) : c.query_count;
      if (wild()) {
        c.result_size = pick(0, room);
      } else {  // room for every record, or (1 in 4) for fewer
        const uint32_t records = pick(0, 3) ? queries + pick(0, 64) : pick(0, queries);
        c.result_size = std::min(room, t::kMatchRecordBytes * records) & ~7u;
      }
    } while (match_cost(c, extracted.size()) > 300'000);  // the run's time, not its outcome
    SCOPED_TRACE("random matcher case " + std::to_string(i) + (c.follow ? ", following" : "") +
                 ": map " + std::to_string(c.map_count) + " at +" +
                 std::to_string(int64_t{c.map_base} - RtlAccelerator::kMapBase) + " stride " +
                 std::to_string(c.map_stride) + ", queries " + std::to_string(c.query_count) +
                 " stride " + std::to_string(c.query_stride) + ", result size " +
                 std::to_string(c.result_size));
    const Outcome<MatchResult> want =
        expected_match(mem, c, c.follow ? descriptors(extracted) : std::vector<Descriptor>{});
    const WriteWatch watch(mem);
    if (c.follow) write_raw(bus, extraction);
    write_raw_match(bus, c);
    start_raw(bus, t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
    d.wait_match_done(raw_run_budget());  // throws on a hang
    if (c.follow) d.wait_done(raw_run_budget());
    const uint32_t flags = bus.read32(t::kRegMatchErrorFlags);
    expect_flags("MATCH_ERROR_FLAGS", flags, want.flags, error_of([&] { d.match_result(); }));
    if (c.follow) {
      EXPECT_EQ(bus.read32(t::kRegErrorFlags), 0u);
    }
    const uint32_t count = bus.read32(t::kRegMatchCount);
    EXPECT_EQ(count, want.records.size());
    if (count == want.records.size()) {
      const std::vector<MatchResult> got = matches_at(mem, c.result_base, count);
      for (size_t k = 0; k < got.size(); ++k)
        ASSERT_TRUE(got[k] == want.records[k]) << "match record " << k << " differs";
    }
    if ((want.flags & ~t::kRegMatchErrorFlagsResultTruncatedMask) == 0 && !want.records.empty()) {
      ++compared;
      if (want.flags != 0) ++compared_truncated;
      if (c.map_count > uint32_t{t::kMatchCacheSize}) ++compared_tiled;
    }
    std::vector<Range> allowed = {{c.result_base, c.result_size}};
    if (c.follow) {
      allowed.push_back({extraction.scratch_base, extraction.scratch_size});
      allowed.push_back({extraction.result_base, extraction.result_size});
    }
    watch.expect_writes_only_in(allowed, "the match result buffer");
  }
  EXPECT_GT(compared, 10) << "too few random cases wrote records to compare";
  EXPECT_GT(compared_truncated, 0) << "no random case compared the records of a truncated run";
  EXPECT_GT(compared_tiled, 0) << "no random case compared a map of more than one tile";
}

// Image rows that reach past 2^32 end the run with BAD_RANGE when the read
// master gets there (no read wraps to address 0, nothing is written outside
// the buffers); an image whose last row ends exactly at 2^32 is extracted as
// the same rows anywhere else.
TEST(Faults, ImageRowsPastTheAddressSpaceAreRefused) {
  constexpr uint64_t kTop = uint64_t{1} << 32;
  const GreyImage img = block_noise_image(160, 120, 8);
  RtlAccelerator acc(RtlOptions{});
  eslam::sim::AxiMem& m = acc.memory();
  prime(acc, img, 160);
  m.add_region(kTop - 0x8000, 0x8000);
  const uint32_t top_base = static_cast<uint32_t>(kTop - 100 * 160);
  for (int y = 0; y < 100; ++y)
    m.write(top_base + static_cast<uint32_t>(y) * 160, img.row(y), 160);
  RawConfig low;  // the first 100 rows at the usual base: the golden records
  low.height = 100;
  ASSERT_EQ(run_raw(acc, low, "the first 100 rows"), 0u);
  const uint32_t n = acc.bus().read32(t::kRegFeatureCount);
  const std::vector<Feature> want = features_at(m, low.result_base, n);
  for (const uint32_t height : {100u, 120u}) {
    RawConfig c;
    c.image_base = top_base;
    c.height = height;
    SCOPED_TRACE(std::to_string(height) + " rows from 0xFFFFC180");
    const WriteWatch watch(m);
    write_raw(acc.bus(), c);
    start_raw(acc.bus(), t::kRegCtrl, t::kRegCtrlStartMask);
    acc.device().wait_done(raw_run_budget());
    const uint32_t flags = acc.bus().read32(t::kRegErrorFlags);
    if (height == 100) {
      EXPECT_EQ(flags, 0u);
      EXPECT_EQ(acc.bus().read32(t::kRegFeatureCount), n);
      EXPECT_TRUE(features_at(m, c.result_base, n) == want);
    } else {
      EXPECT_EQ(flags, t::kRegErrorFlagsBadRangeMask);
      EXPECT_EQ(acc.bus().read32(t::kRegFeatureCount), 0u);
    }
    watch.expect_writes_only_in({{c.scratch_base, c.scratch_size}, {c.result_base, c.result_size}},
                                "the scratch and result buffers");
  }
}

// MATCH_RESULT_BASE + MATCH_RESULT_SIZE above 2^32 is refused at setup
// (BAD_RANGE, nothing written anywhere); a buffer that ends exactly at 2^32 is
// not, and its writes, outside this memory, answer DECERR (AXI_WRITE_ERROR).
TEST(Faults, MatcherResultBufferPastTheAddressSpaceIsRefused) {
  RtlAccelerator acc(RtlOptions{});
  eslam::sim::AxiMem& mem = acc.memory();
  eslam::driver::Bus& bus = acc.bus();
  decerr_outside_memory(mem);
  prime(acc, block_noise_image(160, 120, 10), 160);
  struct Case {
    uint32_t size;
    uint32_t flags;
  };
  for (const Case& k : {Case{0x108, t::kRegMatchErrorFlagsBadRangeMask},
                        Case{0x100, t::kRegMatchErrorFlagsAxiWriteErrorMask}}) {
    RawMatchConfig c;
    c.map_count = 100;
    c.query_count = 10;
    c.result_base = 0xFFFF'FF00u;
    c.result_size = k.size;
    SCOPED_TRACE("result buffer of " + std::to_string(k.size) + " bytes at 0xFFFFFF00");
    const WriteWatch watch(mem);
    const uint64_t write_errors = mem.stats().write_errors;
    write_raw_match(bus, c);
    start_raw(bus, t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
    acc.device().wait_match_done(raw_run_budget());
    EXPECT_EQ(bus.read32(t::kRegMatchErrorFlags), k.flags);
    EXPECT_EQ(bus.read32(t::kRegMatchCount), 0u);
    if (k.flags == t::kRegMatchErrorFlagsBadRangeMask)
      watch.expect_writes_only_in({}, "anywhere");
    else
      EXPECT_GT(mem.stats().write_errors, write_errors) << "the records were not written";
  }
}

// A map list whose descriptors 50..99 lie past 2^32: the read stops at the
// top with BAD_RANGE, no records, and no read wraps to address 0 (the memory
// model fails the run on a read outside its regions).
TEST(Faults, MatcherMapPastTheAddressSpaceStopsAtTheTop) {
  RtlAccelerator acc(RtlOptions{});
  eslam::sim::AxiMem& mem = acc.memory();
  eslam::driver::Bus& bus = acc.bus();
  prime(acc, block_noise_image(160, 120, 10), 160);
  constexpr uint64_t kTop = uint64_t{1} << 32;
  mem.add_region(kTop - 0x1000, 0x1000);
  mem.write(kTop - 0x1000, eslam::test::random_bytes(0x1000, 14));
  RawMatchConfig c;
  c.map_base = static_cast<uint32_t>(kTop - 50 * t::kDescriptorBytes);
  c.map_count = 100;
  c.query_count = 10;
  const WriteWatch watch(mem);
  write_raw_match(bus, c);
  start_raw(bus, t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
  acc.device().wait_match_done(raw_run_budget());
  EXPECT_EQ(bus.read32(t::kRegMatchErrorFlags), t::kRegMatchErrorFlagsBadRangeMask);
  EXPECT_EQ(bus.read32(t::kRegMatchCount), 0u);
  watch.expect_writes_only_in({}, "anywhere");
}

}  // namespace
