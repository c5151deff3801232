// Image Resizing (paper section 3): level n + 1 is made from level n by
// nearest-neighbour downsampling with scale factor 1.2 and integer indices.
//   extent:  n' = (5 n + 3) / 6            (n / 1.2 rounded half up)
//   source:  dst i reads src i + i / 5     (floor(6 i / 5))
// so in every run of 6 source columns (rows) the one at offset 5 is dropped,
// which a streaming resizer does with a modulo-6 counter. 640x480 gives
// 533x400, 444x333, 370x278.
#pragma once

#include <vector>

#include "common/image.h"

namespace eslam {

inline int next_level_extent(int n) { return (5 * n + 3) / 6; }
inline int level_source_index(int i) { return i + i / 5; }

// The level-0 column (row) that level `level`'s column (row) i was sampled
// from: level_source_index applied `level` times (docs/spec.md 9.1, X = up^l(x)).
inline int level0_index(int i, int level) {
  for (int l = 0; l < level; ++l) i = level_source_index(i);
  return i;
}

GreyImage downscale_level(const GreyImage& src);

// levels >= 1; element 0 is a copy of the input.
std::vector<GreyImage> build_pyramid(const GreyImage& level0, int levels);

}  // namespace eslam
