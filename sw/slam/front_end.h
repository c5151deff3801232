// The front end the tracker calls for feature extraction (FE) and feature
// matching (FM), the two stages the paper puts on the FPGA. Three back ends
// plug in behind it: the golden model (golden_front_end.h), OpenCV's ORB
// (opencv_front_end.h) and, later, the simulated accelerator, whose cycle
// counts last_cycles() reports. The tracker never knows which one it has.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/image.h"
#include "feature/extractor.h"
#include "feature/feature.h"
#include "match/brief_matcher.h"
#include "match/guided_matcher.h"

namespace eslam::slam {

// A feature's position in level-0 pixels (still distorted).
struct Pixel {
  double x = 0;
  double y = 0;
};

// Accelerator cycles summed over all calls (the hardware back ends).
struct CycleTotals {
  uint64_t fe_cycles = 0, fm_cycles = 0;
  uint64_t fe_calls = 0, fm_calls = 0;
  uint64_t register_accesses = 0;  // reads and writes of the device's registers
  uint64_t status_polls = 0;       // ... and the waits' polls of its status
  std::vector<uint32_t> fm_call_cycles;  // each FM call's cycles, in order
};

class FrontEnd {
 public:
  explicit FrontEnd(const ExtractorConfig& config) : config_(config) {}
  virtual ~FrontEnd() = default;

  // FE: features of one grey frame, coordinates in their level's image.
  virtual std::vector<Feature> extract(const GreyImage& image) = 0;
  // FM: for each query, the nearest map descriptor (brief_matcher.h semantics:
  // lowest index at the minimum, second distance over every other entry).
  virtual std::vector<MatchResult> match(const std::vector<Descriptor>& queries,
                                         const std::vector<Descriptor>& map) = 0;
  // FM as the tracker's search by projection (docs/spec.md 9.1): each feature
  // only against the map entries predicted in its window (match_guided). The
  // default is the golden model in software; the accelerator back ends make it
  // one device run.
  virtual std::vector<MatchResult> match_guided(const std::vector<Feature>& features,
                                                const std::vector<GuidedEntry>& map,
                                                const GuidedConfig& config);
  // Whether match_guided's level-0 positions (the accelerator's pyramid) are
  // where this front end's features lie; OpenCV's pyramid is another, so its
  // FM stays on tiles (local_map_matcher.h).
  virtual bool guided() const { return true; }
  virtual std::string name() const = 0;
  // Accelerator cycles of the last extract() or match() call; 0 in software.
  virtual uint64_t last_cycles() const { return 0; }
  // Every extract() and match() so far; zero in software.
  virtual CycleTotals cycle_totals() const { return {}; }

  // Where a feature of extract() lies in the level-0 image. The default is the
  // accelerator's pyramid (feature/pyramid.h): level n + 1 pixel i is level n
  // pixel i + i / 5, exactly.
  virtual Pixel to_level0(const Feature& f) const;

 protected:
  const ExtractorConfig config_;  // what extract() extracts with
};

// "golden" or "opencv". Throws std::runtime_error naming the choices otherwise.
std::unique_ptr<FrontEnd> make_front_end(const std::string& backend, const ExtractorConfig& config);

}  // namespace eslam::slam
