// An 8-bit grey image, row-major and densely packed (stride == width).
// This is what the accelerator reads over AXI (one byte per pixel) and what
// every stage of the golden model works on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace eslam {

// Size limits of the accelerator's image registers (docs/spec.md, section 1).
inline constexpr int kMinImageWidth = 64;
inline constexpr int kMinImageHeight = 64;
inline constexpr int kMaxImageWidth = 1280;
inline constexpr int kMaxImageHeight = 1024;

struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width * height bytes, row y at y * width

  GreyImage() = default;
  GreyImage(int w, int h, uint8_t fill = 0);

  uint8_t at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
  uint8_t& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  const uint8_t* row(int y) const { return pixels.data() + static_cast<size_t>(y) * width; }
};

// Throws std::runtime_error naming the size when it is outside
// [kMinImageWidth, kMaxImageWidth] x [kMinImageHeight, kMaxImageHeight].
void check_image_size(int width, int height);

}  // namespace eslam
