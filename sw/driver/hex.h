// A bus address or register value as the driver's messages print it:
// "0x" and at least eight upper-case hex digits.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace eslam::driver {

inline std::string hex(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%08llX", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace eslam::driver
