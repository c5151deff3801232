// Real TUM frames for tests, found through io/data_root.h. Missing data skips
// the test locally and fails it under CI (CI=true), as docs/testing says.
#pragma once

#include <string>
#include <vector>

#include "io/data_root.h"

namespace eslam::test {

// The sequences in ../shared/data/tum.
inline const std::vector<std::string> kSequences = {
    "rgbd_dataset_freiburg1_rpy", "rgbd_dataset_freiburg1_desk", "rgbd_dataset_freiburg1_xyz",
    "rgbd_dataset_freiburg3_long_office_household"};

// Paths of the RGB frames listed in SEQUENCE/rgb.txt, in order; empty when the
// sequence is not there.
std::vector<std::string> rgb_frames(const std::string& sequence);

}  // namespace eslam::test

// Inside a TEST: the frames of a sequence, or skip (fail under CI) when absent.
#define ESLAM_REQUIRE_FRAMES(var, sequence)                                              \
  const std::vector<std::string> var = ::eslam::test::rgb_frames(sequence);              \
  if (var.empty()) {                                                                     \
    if (::eslam::running_under_ci()) FAIL() << "CI: TUM data missing: " << sequence      \
                                            << " under " << ::eslam::data_root();        \
    GTEST_SKIP() << "TUM data not found: " << sequence << " (set ESLAM_DATA)";           \
  }
