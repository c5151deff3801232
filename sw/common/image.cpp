#include "common/image.h"

#include <stdexcept>
#include <string>

namespace eslam {

GreyImage::GreyImage(int w, int h, uint8_t fill)
    : width(w), height(h), pixels(static_cast<size_t>(w) * static_cast<size_t>(h), fill) {
  if (w < 0 || h < 0) throw std::runtime_error("GreyImage: negative size");
}

void check_image_size(int width, int height) {
  if (width < kMinImageWidth || width > kMaxImageWidth || height < kMinImageHeight ||
      height > kMaxImageHeight) {
    throw std::runtime_error("image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside the supported range " + std::to_string(kMinImageWidth) +
                             "x" + std::to_string(kMinImageHeight) + " to " +
                             std::to_string(kMaxImageWidth) + "x" +
                             std::to_string(kMaxImageHeight) + "; resize or crop the image");
  }
}

}  // namespace eslam
