// Text to a real number, all or nothing, for the files and options the
// project reads (time stamps, poses, seconds).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace eslam {

// True when all of `text` is one finite number as std::stod reads it ("1.5",
// "-2e3", "1305031102.175304"); false for an empty text, trailing characters,
// an out-of-range value, inf or nan. The caller reports the error.
inline bool parse_finite_double(const std::string& text, double& value) {
  size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && std::isfinite(value);
}

}  // namespace eslam
