// FrameSession: what a front end does around the register-level driver, once
// for the simulated and the board back ends: it writes the image (rows padded
// to padded_stride) and the descriptor lists into DeviceMemory, fills the
// ExtractionConfig / MatchConfig from where the buffers lie (BufferMap), runs
// the device through Accelerator, and unpacks the feature and match records
// (io/records.h, the layout of docs/spec.md). The device writes the features
// in the order of its heap's slots (and a following matching run's records in the same
// order); the session returns both in rank order (feature/rank_order.h), the
// golden model's.
//
// Queries beyond kMaxFeatures run as several matching runs against the same
// map. Throws std::runtime_error on a descriptor kind the accelerator lacks, a
// wrong image size, a map larger than the map buffer (BufferMap::check_map's
// message), a record count the device should not have written, or with the
// driver's message on any device error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "common/image.h"
#include "driver/accelerator.h"
#include "driver/device_memory.h"
#include "feature/extractor.h"
#include "feature/feature.h"
#include "match/brief_matcher.h"
#include "match/guided_matcher.h"

namespace eslam::driver {

// Bus addresses of the buffers (multiples of kBufferAlignBytes), each as large
// as the largest request: the image kImageMaxWidth x kImageMaxHeight padded,
// the scratch of that image, kMaxFeatures feature records, query descriptors
// and match records; the map as large as check_map allows.
struct BufferMap {
  uint32_t image = 0, scratch = 0, result = 0, map = 0, query = 0, match = 0;
  // Throws, saying how to make room, when a map of n descriptors does not fit.
  std::function<void(size_t n)> check_map;
};

// How long each kind of run may take (cycles in simulation, time on a board).
struct RunBudgets {
  WaitBudget extraction;
  // A matching run of `queries` against a map of `map_size` descriptors.
  std::function<WaitBudget(size_t queries, size_t map_size)> match;
};

struct Extraction {
  std::vector<Feature> features;  // the result buffer, unpacked
  uint32_t cycles = 0;            // CYCLES register: START to done
};

struct Matching {
  std::vector<MatchResult> matches;  // one per query, in query order
  uint32_t cycles = 0;               // MATCH_CYCLES, summed over the device runs
};

// One frame start to done: the extraction, then matching of its features
// (the extractor's heap feeds the matcher, no CPU in between).
struct FrameRun {
  Extraction extraction;
  Matching matching;  // matching.cycles: MATCH_CTRL.START to done, extraction included
};

// The extraction registers for `image` with its buffers at `buffers`.
ExtractionConfig extraction_config(const BufferMap& buffers, const GreyImage& image,
                                   const ExtractorConfig& config);

class FrameSession {
 public:
  // Keeps references: the three outlive the session.
  FrameSession(Accelerator& device, DeviceMemory& memory, BufferMap buffers, RunBudgets budgets);

  // One extraction (RS-BRIEF only: the accelerator has no steered BRIEF).
  Extraction extract(const GreyImage& image, const ExtractorConfig& config);

  // The nearest map descriptor of every query: the BRIEF Matcher alone,
  // queries from memory, in runs of at most kMaxFeatures queries.
  Matching match(const std::vector<Descriptor>& queries, const std::vector<Descriptor>& map);

  // extract(), then matching of its features against `map`, in one device run
  // (MATCH_CTRL.START with QUERY_SOURCE 0).
  FrameRun extract_and_match(const GreyImage& image, const ExtractorConfig& config,
                             const std::vector<Descriptor>& map);

  // The guided mode (docs/spec.md 9.1; eslam::match_guided): `map` in cell
  // order (sort_guided_map, match/guided_map.h), at most kMatchCacheSize
  // entries. match_guided: the queries from memory, as feature records in the
  // result buffer (at most kMaxFeatures); extract_and_match_guided: the
  // extraction's features, in one device run (QUERY_SOURCE 0), as
  // extract_and_match.
  Matching match_guided(const std::vector<Feature>& queries, const std::vector<GuidedEntry>& map,
                        const GuidedConfig& config);
  FrameRun extract_and_match_guided(const GreyImage& image, const ExtractorConfig& config,
                                    const std::vector<GuidedEntry>& map,
                                    const GuidedConfig& config_guided);

  // The device's register accesses so far (Accelerator::register_accesses).
  uint64_t register_accesses() const { return device_.register_accesses(); }
  uint64_t status_polls() const { return device_.status_polls(); }

 private:
  void write_guided_map(const std::vector<GuidedEntry>& map);
  FrameRun run_frame(const GreyImage& image, const ExtractorConfig& config,
                     const MatchConfig& match, size_t map_size);
  void write_image(const GreyImage& image, const ExtractorConfig& config);
  void write_map(const std::vector<Descriptor>& map);
  MatchConfig match_config(size_t map_size, QuerySource source, size_t queries) const;
  std::vector<Feature> read_features(uint32_t count);
  std::vector<MatchResult> read_matches(uint32_t count);

  Accelerator& device_;
  DeviceMemory& memory_;
  BufferMap buffers_;
  RunBudgets budgets_;
};

}  // namespace eslam::driver
