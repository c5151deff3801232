// The libFuzzer driver of one entry of fuzz/entries.h; ESLAM_FUZZ_ENTRY names
// it (fuzz/CMakeLists.txt builds one binary per entry).
#include <cstddef>
#include <cstdint>

#include "fuzz/entries.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  eslam::fuzz::ESLAM_FUZZ_ENTRY(data, size);
  return 0;
}
