// The memory one extraction needs beside the image: the scratch buffer for
// pyramid levels 1..3 (each row padded to kBufferAlignBytes, the layout of
// rtl/eslam_orb_extractor.sv and docs/spec.md) and the padded image stride.
// Shared by the simulated and the board back ends.
#pragma once

#include <cstdint>

namespace eslam::driver {

// Bytes from one row to the next for a width-pixel row: a multiple of 8.
uint32_t padded_stride(int width);

// Scratch bytes for a width x height image: levels 1..3.
uint32_t scratch_bytes(int width, int height);

}  // namespace eslam::driver
