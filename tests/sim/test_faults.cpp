// The verilated accelerator (eslam_top through the driver, sim/rtl_accelerator)
// under abuse: read latencies from 1 to 200 cycles and long READY stalls on
// every channel (results still equal the golden model), SLVERR / DECERR on
// reads and writes of every buffer (the device reports the error and stops,
// no hang, the next frame is correct), a reset in the middle of a frame and of
// a matching run (the next frame is correct), START while busy (ignored and
// flagged), register misuse (a flag, a driver message, no write outside the
// result buffers), and random register values (no write outside the
// programmed result and scratch buffers, every run ends).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/tables.h"
#include "driver/accelerator.h"
#include "driver/buffers.h"
#include "feature/extractor.h"
#include "match/brief_matcher.h"
#include "sim/axi_mem.h"
#include "sim/rtl_accelerator.h"
#include "support/images.h"
#include "support/errors.h"

namespace {

namespace t = eslam::tables;
using eslam::Descriptor;
using eslam::ExtractorConfig;
using eslam::Feature;
using eslam::GreyImage;
using eslam::MatchResult;
using eslam::sim::AxiResp;
using eslam::sim::RtlAccelerator;
using eslam::sim::RtlOptions;

// A small frame with enough corners: noise blocks of 4x4 pixels.
GreyImage test_image(int w, int h, uint64_t seed) {
  const GreyImage noise = eslam::test::noise_image(w / 4 + 1, h / 4 + 1, seed);
  GreyImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y) = noise.at(x / 4, y / 4);
  return img;
}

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

// One frame start to done on `acc` equals the golden model, features and
// matches against `map`.
void expect_frame_correct(RtlAccelerator& acc, const GreyImage& img, const ExtractorConfig& cfg,
                          const std::vector<Descriptor>& map, const std::string& what) {
  SCOPED_TRACE(what);
  const std::vector<Feature> want = eslam::extract_features(img, cfg);
  const eslam::sim::RtlFrameRun got = acc.extract_and_match(img, cfg, map);
  ASSERT_EQ(got.extraction.features.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k)
    ASSERT_TRUE(got.extraction.features[k] == want[k]) << "record " << k;
  EXPECT_EQ(got.matching.matches, eslam::match_descriptors(descriptors(want), map));
}

using eslam::test::error_of;

TEST(Faults, ReadLatenciesFrom1To200AndLongStalls) {
  const GreyImage img = test_image(192, 144, 1);
  const ExtractorConfig cfg = small_config();
  const std::vector<Descriptor> map = descriptors(eslam::extract_features(test_image(192, 144, 2), cfg));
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

// Every buffer answering SLVERR or DECERR: the run ends with the flag, the
// driver names it, and the next frame (errors cleared) is correct.
TEST(Faults, BusErrorsEndTheRunAndTheNextFrameIsCorrect) {
  const GreyImage img = test_image(160, 120, 3);
  const ExtractorConfig cfg = small_config();
  const std::vector<Descriptor> map = descriptors(eslam::extract_features(test_image(160, 120, 4), cfg));
  struct Case {
    const char* what;
    uint64_t base;
    uint64_t size;
    const char* flag;  // in the driver's message
  };
  const Case cases[] = {
      {"image read", RtlAccelerator::kImageBase + 8 * 160, 8, "ERROR_FLAGS.AXI_READ_ERROR"},
      {"scratch write", RtlAccelerator::kScratchBase + 64, 8, "ERROR_FLAGS.AXI_WRITE_ERROR"},
      {"scratch read", RtlAccelerator::kScratchBase + 4096, 4096, "ERROR_FLAGS.AXI_"},
      {"result write", RtlAccelerator::kResultBase + 48 * 5, 8, "ERROR_FLAGS.AXI_WRITE_ERROR"},
      {"map read", RtlAccelerator::kMapBase + 32 * 7, 8, "MATCH_ERROR_FLAGS.AXI_READ_ERROR"},
      {"match write", RtlAccelerator::kMatchResultBase + 8 * 3, 8, "MATCH_ERROR_FLAGS.AXI_WRITE_ERROR"},
  };
  for (AxiResp resp : {AxiResp::kSlvErr, AxiResp::kDecErr}) {
    RtlOptions o;
    o.stall = 0.2;
    RtlAccelerator acc(o);
    for (const Case& c : cases) {
      SCOPED_TRACE(c.what);
      acc.memory().inject_error(c.base, c.size, resp);
      const std::string m = error_of([&] { acc.extract_and_match(img, cfg, map); });
      EXPECT_NE(m.find(c.flag), std::string::npos) << m;
      acc.memory().clear_errors();
      EXPECT_TRUE(acc.memory().idle());
      expect_frame_correct(acc, img, cfg, map, std::string("after ") + c.what);
    }
    // Matching alone: a failing query read.
    acc.memory().inject_error(RtlAccelerator::kQueryBase + 32, 8, resp);
    const std::vector<Descriptor> q = map;
    const std::string m = error_of([&] { acc.match(q, map); });
    EXPECT_NE(m.find("MATCH_ERROR_FLAGS.AXI_READ_ERROR"), std::string::npos) << m;
    acc.memory().clear_errors();
    EXPECT_EQ(acc.match(q, map).matches, eslam::match_descriptors(q, map));
  }
}

// A reset in the middle of a frame (at several points: level 0, a later level,
// the heap flush, matching) leaves a device whose next frame is correct.
TEST(Faults, ResetInTheMiddleOfAFrame) {
  const GreyImage img = test_image(192, 144, 5);
  const ExtractorConfig cfg = small_config();
  const std::vector<Descriptor> map = descriptors(eslam::extract_features(test_image(192, 144, 6), cfg));
  RtlOptions o;
  o.stall = 0.1;
  RtlAccelerator acc(o);
  const uint64_t frame = acc.extract_and_match(img, cfg, map).matching.cycles;
  for (uint64_t at : {uint64_t{50}, uint64_t{5'000}, frame / 2, frame - 20'000, frame - 200}) {
    SCOPED_TRACE("reset after " + std::to_string(at) + " of " + std::to_string(frame) + " cycles");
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
    acc.system_reset();
    EXPECT_TRUE(acc.memory().idle());
    d.check_device();
    expect_frame_correct(acc, img, cfg, map, "the frame after the reset");
  }
}

// START during a run is ignored and flagged (written behind the driver's
// back, which refuses it); the run's records are right, and the next START
// clears the flag.
TEST(Faults, StartWhileBusyIsIgnoredAndFlagged) {
  const GreyImage img = test_image(160, 120, 7);
  const ExtractorConfig cfg = small_config();
  RtlAccelerator acc(RtlOptions{});
  eslam::driver::Accelerator& d = acc.device();
  eslam::driver::Bus& bus = acc.bus();
  const std::vector<Feature> want = eslam::extract_features(img, cfg);
  acc.extract(img, cfg);  // leaves the device configured for this image
  eslam::driver::WaitBudget budget;
  budget.cycles = 5'000'000;

  d.start();
  acc.run_cycles(1000);
  EXPECT_NE(error_of([&] { d.start(); }).find("busy"), std::string::npos);
  bus.write32(t::kRegCtrl, t::kRegCtrlStartMask);
  EXPECT_TRUE(bus.read32(t::kRegErrorFlags) & t::kRegErrorFlagsStartWhileBusyMask);
  d.wait_done(budget);
  const std::string m = error_of([&] { d.result(); });
  EXPECT_NE(m.find("START_WHILE_BUSY"), std::string::npos) << m;
  ASSERT_EQ(bus.read32(t::kRegFeatureCount), want.size());
  EXPECT_EQ(acc.extract(img, cfg).features, want);  // START cleared the flag

  // The matcher: MATCH_CTRL.START during a matching run.
  const std::vector<Descriptor> q = descriptors(want);
  acc.match(q, q);  // configured: queries and map in memory
  d.start_match();
  acc.run_cycles(2000);
  EXPECT_NE(error_of([&] { d.start_match(); }).find("busy"), std::string::npos);
  bus.write32(t::kRegMatchCtrl, t::kRegMatchCtrlStartMask);
  d.wait_match_done(budget);
  const std::string mm = error_of([&] { d.match_result(); });
  EXPECT_NE(mm.find("MATCH_ERROR_FLAGS.START_WHILE_BUSY"), std::string::npos) << mm;
  EXPECT_EQ(acc.match(q, q).matches, eslam::match_descriptors(q, q));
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

void write_raw(eslam::driver::Bus& bus, const RawConfig& c) {
  bus.write32(t::kRegImageBase, c.image_base);
  bus.write32(t::kRegImageStride, c.stride);
  bus.write32(t::kRegImageWidth, c.width);
  bus.write32(t::kRegImageHeight, c.height);
  bus.write32(t::kRegScratchBase, c.scratch_base);
  bus.write32(t::kRegScratchSize, c.scratch_size);
  bus.write32(t::kRegResultBase, c.result_base);
  bus.write32(t::kRegResultSize, c.result_size);
  bus.write32(t::kRegFastThreshold, c.thresholds);
  bus.write32(t::kRegMaxFeatures, c.n);
}

constexpr uint32_t kImageRegion = t::kImageMaxWidth * t::kImageMaxHeight;
const uint32_t kScratchRegion = eslam::driver::scratch_bytes(t::kImageMaxWidth, t::kImageMaxHeight);
constexpr uint32_t kResultRegion = t::kMaxFeatures * t::kFeatureRecordBytes;

// The bytes of every region the extractor may touch.
struct Snapshot {
  std::vector<uint8_t> image, scratch, result;
  explicit Snapshot(eslam::sim::AxiMem& m)
      : image(m.read(RtlAccelerator::kImageBase, kImageRegion)),
        scratch(m.read(RtlAccelerator::kScratchBase, kScratchRegion)),
        result(m.read(RtlAccelerator::kResultBase, kResultRegion)) {}
};

// Offset of the first byte of `after` that differs from `before` outside
// [lo, hi), or -1.
long first_change_outside(const std::vector<uint8_t>& before, const std::vector<uint8_t>& after,
                          uint64_t lo, uint64_t hi) {
  for (size_t i = 0; i < before.size(); ++i)
    if ((i < lo || i >= hi) && before[i] != after[i]) return static_cast<long>(i);
  return -1;
}

// Runs one extraction from raw registers; returns the ERROR_FLAGS (0 when
// fine) and checks that no byte outside the programmed scratch and result
// buffers changed and the driver explains every flag.
uint32_t run_raw(RtlAccelerator& acc, const RawConfig& c, const std::string& what) {
  SCOPED_TRACE(what);
  eslam::driver::Bus& bus = acc.bus();
  eslam::driver::Accelerator& d = acc.device();
  const Snapshot before(acc.memory());
  const uint64_t write_errors = acc.memory().stats().write_errors;
  write_raw(bus, c);
  bus.write32(t::kRegIrqStatus, t::kRegIrqStatusMask);
  bus.write32(t::kRegCtrl, t::kRegCtrlStartMask);
  eslam::driver::WaitBudget budget;
  budget.cycles = 8'000'000;
  d.wait_done(budget);  // throws on a hang
  const uint32_t flags = bus.read32(t::kRegErrorFlags);
  const std::string m = error_of([&] { d.result(); });
  EXPECT_EQ(flags != 0, !m.empty()) << m;
  for (const auto& f : t::kRegisterFields) {
    if (std::string(f.reg) == "ERROR_FLAGS" && (flags & f.mask)) {
      EXPECT_NE(m.find(std::string("ERROR_FLAGS.") + f.name), std::string::npos) << m;
    }
  }
  const Snapshot after(acc.memory());
  EXPECT_EQ(first_change_outside(before.image, after.image, 0, 0), -1) << "the image changed";
  const uint64_t s_lo = c.scratch_base - RtlAccelerator::kScratchBase;
  EXPECT_EQ(first_change_outside(before.scratch, after.scratch, s_lo, s_lo + c.scratch_size), -1)
      << "a write outside the scratch buffer";
  const uint64_t r_lo = c.result_base - RtlAccelerator::kResultBase;
  EXPECT_EQ(first_change_outside(before.result, after.result, r_lo, r_lo + c.result_size), -1)
      << "a write outside the result buffer";
  EXPECT_EQ(acc.memory().stats().write_errors, write_errors) << "a write outside memory";
  return flags;
}

// Fills the regions with known bytes so changes show.
void prime(RtlAccelerator& acc, const GreyImage& img, uint32_t stride) {
  eslam::sim::AxiMem& m = acc.memory();
  m.write(RtlAccelerator::kImageBase, eslam::test::random_bytes(kImageRegion, 11));
  for (int y = 0; y < img.height; ++y)
    m.write(RtlAccelerator::kImageBase + static_cast<uint32_t>(y) * stride, img.row(y),
            static_cast<size_t>(img.width));
  m.fill(RtlAccelerator::kScratchBase, kScratchRegion, 0x5A);
  m.fill(RtlAccelerator::kResultBase, kResultRegion, 0xC3);
}

TEST(Faults, RegisterMisuseRaisesAFlagAndWritesNothingOutside) {
  const GreyImage img = test_image(160, 120, 8);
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

// Random register values, most of them wrong: every run ends, and nothing is
// written outside the scratch and result buffers as programmed. Reads past
// the regions answer DECERR (an AXI read error, not a failed test).
TEST(Faults, RandomRegisterValuesNeverWriteOutsideTheBuffers) {
  RtlAccelerator acc(RtlOptions{});
  eslam::sim::AxiMem& m = acc.memory();
  m.inject_error(0, RtlAccelerator::kImageBase, AxiResp::kDecErr);
  m.inject_error(uint64_t{RtlAccelerator::kImageBase} + kImageRegion,
                 RtlAccelerator::kScratchBase - RtlAccelerator::kImageBase - kImageRegion,
                 AxiResp::kDecErr);
  m.inject_error(uint64_t{RtlAccelerator::kScratchBase} + kScratchRegion,
                 RtlAccelerator::kResultBase - RtlAccelerator::kScratchBase - kScratchRegion,
                 AxiResp::kDecErr);
  m.inject_error(uint64_t{RtlAccelerator::kResultBase} + kResultRegion,
                 RtlAccelerator::kMapBase - RtlAccelerator::kResultBase - kResultRegion,
                 AxiResp::kDecErr);
  const GreyImage img = test_image(400, 300, 9);
  prime(acc, img, 400);
  std::mt19937 rng(2024);
  auto pick = [&](uint32_t lo, uint32_t hi) {
    return std::uniform_int_distribution<uint32_t>(lo, hi)(rng);
  };
  int ran = 0, failed_setup = 0;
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
    c.scratch_size = wild() ? pick(0, kScratchRegion - s_off)
                            : kScratchRegion - s_off - 8 * pick(0, 1024);
    const uint32_t r_off = wild() ? pick(0, kResultRegion) : 8 * pick(0, 512);
    c.result_base = RtlAccelerator::kResultBase + r_off;
    c.result_size = pick(0, kResultRegion - r_off);
    if (!wild()) c.result_size &= ~7u;
    const uint32_t main = pick(0, 255);
    c.thresholds = wild() ? pick(0, 0xFFFF) : ((pick(0, main) << 8) | main);
    c.n = wild() ? pick(0, 4095) : pick(1, 1024);
    const uint32_t flags = run_raw(acc, c, "random case " + std::to_string(i));
    ++ran;
    if (flags & (t::kRegErrorFlagsBadSizeMask | t::kRegErrorFlagsBadAlignMask |
                 t::kRegErrorFlagsBadNMask | t::kRegErrorFlagsBadThresholdMask |
                 t::kRegErrorFlagsScratchTooSmallMask))
      ++failed_setup;
  }
  EXPECT_EQ(ran, 40);
  EXPECT_GT(ran - failed_setup, 5) << "too few random cases got past the setup checks";
}

}  // namespace
