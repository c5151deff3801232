// The real TUM sequence for the SLAM tests, and its ground truth.
#pragma once

#include <fstream>
#include <memory>
#include <string>

#include "camera/camera.h"
#include "dataset/tum_sequence.h"
#include "io/data_root.h"

namespace eslam::slam::test {

inline const char* const kRpy = "rgbd_dataset_freiburg1_rpy";

// The sequence, or nullptr when its folder is missing.
inline std::unique_ptr<TumSequence> open_sequence(const std::string& name) {
  const std::string dir = sequence_dir(name);
  std::ifstream probe(dir + "/rgb.txt");
  if (!probe) return nullptr;
  return std::make_unique<TumSequence>(dir);
}

}  // namespace eslam::slam::test

// Inside a TEST: the sequence, or skip (fail under CI) when absent.
#define ESLAM_REQUIRE_SEQUENCE(var, name)                                                     \
  const std::unique_ptr<::eslam::TumSequence> var = ::eslam::slam::test::open_sequence(name); \
  if (!var) {                                                                                 \
    if (::eslam::running_under_ci())                                                          \
      FAIL() << "CI: TUM data missing: " << name << " under " << ::eslam::data_root();        \
    GTEST_SKIP() << "TUM data not found: " << name << " (set ESLAM_DATA)";                    \
  }
