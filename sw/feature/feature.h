// What the ORB extractor produces: one record per kept feature (the layout in
// memory is tables::kFeatureRecord*; see io/records.h for the byte image).
#pragma once

#include <array>
#include <cstdint>

namespace eslam {

// 256 bits; bit i is bit (i % 8) of byte i / 8.
using Descriptor = std::array<uint8_t, 32>;

enum class DescriptorKind {
  kRsBrief,       // the paper's rotationally symmetric BRIEF, 32 bins (the accelerator's)
  kSteeredBrief,  // ORB's steered BRIEF, 30 precomputed rotations (software reference)
};

struct Feature {
  int level = 0;        // pyramid level
  int x = 0;            // column in that level's image
  int y = 0;            // row in that level's image
  int32_t score = 0;    // Harris score (harris.h)
  bool strong = true;   // passed the main FAST threshold (not only the fallback)
  int orientation = 0;  // orientation bin
  Descriptor descriptor{};

  bool operator==(const Feature& o) const {
    return level == o.level && x == o.x && y == o.y && score == o.score && strong == o.strong &&
           orientation == o.orientation && descriptor == o.descriptor;
  }
};

}  // namespace eslam
