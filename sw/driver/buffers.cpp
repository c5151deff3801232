#include "driver/buffers.h"

#include "common/tables.h"
#include "feature/pyramid.h"

namespace eslam::driver {

uint32_t padded_stride(int width) {
  const auto a = static_cast<uint32_t>(tables::kBufferAlignBytes);
  return (static_cast<uint32_t>(width) + a - 1) / a * a;
}

uint32_t scratch_bytes(int width, int height) {
  uint32_t total = 0;
  for (int l = 1; l < tables::kPyramidLevels; ++l) {
    width = next_level_extent(width);
    height = next_level_extent(height);
    total += padded_stride(width) * static_cast<uint32_t>(height);
  }
  return total;
}

}  // namespace eslam::driver
