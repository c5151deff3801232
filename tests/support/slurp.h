// The whole text of a file, for the tests that read the repository's own
// sources and scripts: an unreadable file fails the test (and reads "").
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace eslam::test {

// The content of `p`; records a test failure naming it when it cannot be opened.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in) << "cannot read " << p;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace eslam::test
