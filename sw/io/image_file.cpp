#include "io/image_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

namespace eslam {
namespace {

constexpr uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
// The last chunk of every PNG: length 0, type IEND, its CRC.
constexpr uint8_t kPngEnd[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};

bool starts_with(const std::vector<uint8_t>& bytes, const uint8_t* what, size_t n) {
  return bytes.size() >= n && std::equal(what, what + n, bytes.begin());
}

bool ends_with(const std::vector<uint8_t>& bytes, const uint8_t* what, size_t n) {
  return bytes.size() >= n && std::equal(what, what + n, bytes.end() - static_cast<long>(n));
}

}  // namespace

cv::Mat read_image_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open image " + path + ": " + std::strerror(errno));
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read image " + path + ": " + std::strerror(errno));
  if (bytes.empty()) return {};
  if (starts_with(bytes, kPngSignature, sizeof kPngSignature) &&
      !ends_with(bytes, kPngEnd, sizeof kPngEnd))
    return {};
  return cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
}

}  // namespace eslam
