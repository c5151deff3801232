// The fuzzing entry points: one function per file parser, taking the raw bytes
// of one input. libFuzzer calls them (fuzz/fuzz_main.cpp, `make fuzz`) and so
// does the regression test (tests/fuzz/test_fuzz_regressions.cpp) on every
// seed and every saved crash input.
//
// A rejected input is a std::runtime_error, which the entry catches: that is
// the parsers' contract. Anything else escapes (another exception type, a
// sanitizer report, a violated round-trip property, which aborts) and is a
// crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace eslam::fuzz {

using Entry = void (*)(const uint8_t* data, size_t size);

// rgb.txt through read_tum_list (io/tum_list.h).
void tum_list(const uint8_t* data, size_t size);
// groundtruth.txt through read_trajectory (eval/trajectory.h); an accepted
// trajectory must survive write_trajectory and a second read unchanged.
void trajectory(const uint8_t* data, size_t size);
// A sequence folder through TumSequence (dataset/tum_sequence.h): the input
// is rgb.txt, depth.txt and groundtruth.txt separated by NUL bytes.
void tum_sequence(const uint8_t* data, size_t size);
// A YAML settings file through load_camera_settings (camera/camera.h).
void camera_settings(const uint8_t* data, size_t size);
// A feature text file through read_features (io/feature_io.h); accepted
// features must survive write_features and a second read unchanged.
void feature_text(const uint8_t* data, size_t size);
// Consecutive 48-byte feature records then 8-byte match records (the input
// split in two at its middle, each half cut into whole records) through
// unpack_feature / unpack_match (io/records.h); an accepted record must pack
// back to the same bytes.
void records(const uint8_t* data, size_t size);

struct Target {
  const char* name;  // the folder under fuzz/corpus/ and tests/fuzz_regressions/
  Entry run;
};
const std::vector<Target>& targets();

}  // namespace eslam::fuzz
