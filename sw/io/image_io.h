// Loading frames from disk (OpenCV at the edge; the model never sees it).
#pragma once

#include <string>

#include "common/image.h"

namespace eslam {

// An 8-bit grey, BGR or BGRA image file, converted to grey as OpenCV's
// cvtColor(BGR2GRAY) does (what TUM tools and ORB-SLAM use). Throws
// std::runtime_error naming the file when it is missing, unreadable, not
// 8 bits per channel, or outside the accelerator's size range.
GreyImage load_grey_image(const std::string& path);

}  // namespace eslam
