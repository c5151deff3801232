// DmaLayout: how the board front end (fpga_front_end.h) lays out its one
// u-dma-buf region, and how big that region must be:
//
//   [image 1280 x 1024][scratch][feature records][query descriptors]
//   [match records][map descriptors: all the rest of the buffer]
//
// Every part but the map has a fixed size (the largest image, kMaxFeatures
// records and queries); the map takes whatever the buffer holds beyond them,
// so a larger u-dma-buf (its `size` in fpga/devicetree/eslam-overlay.dtsi, or
// modprobe u-dma-buf udmabuf0=SIZE) holds a larger map. Header-only so the
// tests of the driver (tests/driver) check it against fake devices.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/tables.h"
#include "driver/buffers.h"
#include "driver/dma_buffer.h"

namespace eslam::board {

struct DmaLayout {
  // Byte offsets in the buffer, multiples of kBufferAlignBytes.
  uint32_t image = 0, scratch = 0, result = 0, query = 0, match = 0, map = 0;
  size_t bytes = 0;         // the whole buffer
  size_t map_capacity = 0;  // map descriptors from `map` to the end of the buffer

  // The smallest buffer the front end accepts: the fixed parts and one tile
  // of map descriptors (the matcher's Descriptor Cache, kMatchCacheSize).
  static constexpr size_t kMinMapDescriptors = tables::kMatchCacheSize;

  // The offsets alone (bytes and map_capacity 0).
  static DmaLayout fixed_parts() {
    const auto align = [](uint64_t v) {
      const auto a = static_cast<uint64_t>(tables::kBufferAlignBytes);
      return static_cast<uint32_t>((v + a - 1) / a * a);
    };
    DmaLayout l;
    l.image = 0;
    l.scratch = align(uint64_t{tables::kImageMaxWidth} * tables::kImageMaxHeight);
    l.result = align(uint64_t{l.scratch} +
                     driver::scratch_bytes(tables::kImageMaxWidth, tables::kImageMaxHeight));
    l.query =
        align(uint64_t{l.result} + uint64_t{tables::kMaxFeatures} * tables::kFeatureRecordBytes);
    l.match = align(uint64_t{l.query} + uint64_t{tables::kMaxFeatures} * tables::kDescriptorBytes);
    l.map = align(uint64_t{l.match} + uint64_t{tables::kMaxFeatures} * tables::kMatchRecordBytes);
    return l;
  }

  // Bytes a buffer needs for a map of `descriptors`.
  static size_t bytes_for_map(size_t descriptors) {
    return fixed_parts().map + descriptors * tables::kDescriptorBytes;
  }
  static size_t min_bytes() { return bytes_for_map(kMinMapDescriptors); }

  // The layout of a buffer of `buffer_bytes`; throws, naming the size needed,
  // when it is smaller than min_bytes(). The capacity stops at what MAP_COUNT
  // can count.
  static DmaLayout of(size_t buffer_bytes, const std::string& device) {
    if (buffer_bytes < min_bytes())
      throw std::runtime_error(too_small(device, buffer_bytes, min_bytes(), kMinMapDescriptors));
    DmaLayout l = fixed_parts();
    l.bytes = buffer_bytes;
    l.map_capacity = std::min<size_t>((buffer_bytes - l.map) / tables::kDescriptorBytes,
                                      tables::kRegMapCountMask);
    return l;
  }

  // Throws when a map of `descriptors` does not fit, naming the size needed.
  void check_map(size_t descriptors, const std::string& device) const {
    if (descriptors > tables::kRegMapCountMask)
      throw std::runtime_error("a map of " + std::to_string(descriptors) +
                               " descriptors is more than MAP_COUNT counts (" +
                               std::to_string(tables::kRegMapCountMask) +
                               "); match it in parts");
    if (descriptors > map_capacity)
      throw std::runtime_error(too_small(device, bytes, bytes_for_map(descriptors), descriptors));
  }

 private:
  static std::string too_small(const std::string& device, size_t have, size_t need,
                               size_t descriptors) {
    return "the u-dma-buf buffer /dev/" + device + " holds " + std::to_string(have) +
           " bytes; the fpga front end needs " + std::to_string(need) +
           " bytes for a map of " + std::to_string(descriptors) +
           " descriptors (image, scratch, results, queries and match records take " +
           std::to_string(fixed_parts().map) + ", 32 bytes a map descriptor): give it at least " +
           std::to_string(need) + " bytes (`size` of the udmabuf node in "
           "fpga/devicetree/eslam-overlay.dtsi, or modprobe u-dma-buf " + device + "=" +
           std::to_string(need) + "; the CMA pool must be larger, cma= on the kernel command "
           "line), see docs/fpga.md";
  }
};

// The u-dma-buf device, mapped whole, and its layout.
struct BoardDma {
  std::unique_ptr<driver::DmaBuffer> buffer;
  DmaLayout layout;
};

// Opens /dev/<device> (all of it, DmaBuffer) and lays it out; throws when it
// is absent or smaller than DmaLayout::min_bytes().
inline BoardDma open_board_dma(const std::string& device, const driver::DmaBufferOptions& options) {
  BoardDma d;
  d.buffer = std::make_unique<driver::DmaBuffer>(device, 0, options);
  d.layout = DmaLayout::of(d.buffer->size(), device);
  return d;
}

}  // namespace eslam::board
