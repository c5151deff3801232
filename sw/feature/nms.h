// NMS (paper Fig. 4): 3x3 non-maximum suppression of FAST corners on the key
// (strong, score): strong corners (main threshold) above weak ones (fallback
// threshold), then the Harris score. A corner p survives when, for every
// corner q among its 8 neighbours, key(p) > key(q) if q comes before p in
// raster order (the row above, or the left neighbour), and key(p) >= key(q) if
// q comes after. So of two tied neighbours the first in raster order wins.
// Neighbours that are not corners do not count. A weak corner never
// suppresses a strong one, so the strong survivors are those of the main
// threshold alone.
#pragma once

#include <cstdint>
#include <vector>

namespace eslam {

struct Corner {
  int x, y;
  int32_t score;
  bool strong;
};

// corners: in raster order, all inside the image. Returns the survivors that
// lie at least `margin` pixels from every edge, in raster order.
std::vector<Corner> suppress_non_maxima(const std::vector<Corner>& corners, int width, int height,
                                        int margin);

}  // namespace eslam
