// Features with chosen fields for the tests of the formats that carry them:
// the text files (io/feature_io.h) and the result records (io/records.h).
#pragma once

#include <cstdint>

#include "feature/feature.h"

namespace eslam::test {

// A strong feature (strong is not in the text format: reading gives the
// default) whose descriptor bytes count up from first_byte (mod 256).
inline Feature make_feature(int level, int x, int y, int32_t score, int orientation,
                            uint8_t first_byte) {
  Feature f{level, x, y, score, true, orientation, {}};
  for (int i = 0; i < 32; ++i) f.descriptor[i] = static_cast<uint8_t>(first_byte + i);
  return f;
}

}  // namespace eslam::test
