// The lane count a lane block's test runs at: the model's -GLanes of the
// variant's "// verilator-params:" line (tests/rtl/CMakeLists.txt passes it as
// ESLAM_PARAM_Lanes), else the model's default: ESLAM_LANES_DEFAULT where the
// test defines it before this header (1 for the blocks that are 1 pixel a clock
// unless told otherwise), or the lane blocks' 4. And the beat of a row as a
// lane block takes it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/image.h"

#ifdef ESLAM_PARAM_Lanes
inline constexpr int kLanes = ESLAM_PARAM_Lanes;
#elif defined(ESLAM_LANES_DEFAULT)
inline constexpr int kLanes = ESLAM_LANES_DEFAULT;
#else
inline constexpr int kLanes = 4;
#endif

namespace eslam::test {

// Beats in a row of `width` pixels: ceil(width / kLanes).
inline size_t row_beats(int width) { return static_cast<size_t>((width + kLanes - 1) / kLanes); }

// Beat `i` of `img` in raster order (lane k of beat b is column b * kLanes + k,
// pixel k at bits [8k +: 8]); the lanes past a row's end carry pad(i, k).
template <typename Pad>
uint32_t image_beat(const GreyImage& img, size_t i, Pad&& pad) {
  const size_t per_row = row_beats(img.width);
  const int y = static_cast<int>(i / per_row);
  const int x0 = static_cast<int>(i % per_row) * kLanes;
  uint32_t data = 0;
  for (int k = 0; k < kLanes; ++k) {
    const uint32_t v = x0 + k < img.width ? img.at(x0 + k, y) : static_cast<uint32_t>(pad(i, k)) & 0xffu;
    data |= v << (8 * k);
  }
  return data;
}

}  // namespace eslam::test
