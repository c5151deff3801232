// The message of the std::runtime_error a call throws, for the tests of error
// messages: "" when it throws none.
#pragma once

#include <stdexcept>
#include <string>

namespace eslam::test {

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace eslam::test
