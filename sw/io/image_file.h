// Reading an image file whole, with no decoder messages on stderr (OpenCV at
// the edge; the callers turn an empty result into their own error).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace eslam {

// The image in `path` as cv::imread(IMREAD_UNCHANGED) gives it; empty when
// the file cannot be decoded. A PNG cut short (no IEND chunk at its end: an
// interrupted copy or download, the usual corrupt frame) is refused before
// decoding, so libpng prints nothing; the process's stderr is never touched
// (frames are decoded on a thread of their own while the run reports on
// stderr). Throws std::runtime_error when the file cannot be opened or read.
cv::Mat read_image_file(const std::string& path);

}  // namespace eslam
