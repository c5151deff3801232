#include "io/image_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "io/image_file.h"

namespace eslam {

GreyImage load_grey_image(const std::string& path) {
  const cv::Mat raw = read_image_file(path);
  if (raw.empty())
    throw std::runtime_error("cannot decode image " + path +
                             ": the file is corrupt or not in a format OpenCV reads");
  if (raw.depth() != CV_8U)
    throw std::runtime_error("image " + path +
                             " is not 8 bits per channel (a 16-bit depth map?); give an 8-bit "
                             "grey or colour image");
  cv::Mat grey;
  switch (raw.channels()) {
    case 1: grey = raw; break;
    case 3: cv::cvtColor(raw, grey, cv::COLOR_BGR2GRAY); break;
    case 4: cv::cvtColor(raw, grey, cv::COLOR_BGRA2GRAY); break;
    default:
      throw std::runtime_error("image " + path + " has " + std::to_string(raw.channels()) +
                               " channels; give a grey, colour or colour+alpha image");
  }
  try {
    check_image_size(grey.cols, grey.rows);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("image " + path + ": " + e.what());
  }
  GreyImage out(grey.cols, grey.rows);
  for (int y = 0; y < grey.rows; ++y) std::memcpy(&out.at(0, y), grey.ptr<uint8_t>(y), grey.cols);
  return out;
}

}  // namespace eslam
