// The per-frame results of `eslam sim` as a file, so that a regression can be
// cut into shards (on the cores of one machine or over many) and merged into
// the one summary a whole run prints (`eslam sim --record F`, `--merge`).
//
// Format (text, one frame a line):
//   # eslam sim record 1
//   run: NAME                 the sequence folder's name and the options that
//                             change the result; shards of one run agree on it
//   total: N                  frames in the whole run
//   INDEX TIMESTAMP FEATURES MATCHES CYCLES MATCH_CYCLES
// INDEX counts from 1 over the whole run; FEATURES and MATCHES are "ok" or
// "MISMATCH".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eslam::cli {

struct SimFrameResult {
  int index = 0;  // 1..total
  std::string timestamp;
  bool features_ok = false;
  bool matches_ok = false;
  uint32_t cycles = 0;        // extraction, start to done
  uint32_t match_cycles = 0;  // from the extractor's done to the matcher's
};

struct SimRecord {
  std::string run;
  int total = 0;
  std::vector<SimFrameResult> frames;
};

void write_sim_record(const std::string& path, const SimRecord& record);
// Throws std::runtime_error naming the file and line of anything malformed.
SimRecord read_sim_record(const std::string& path);

// The frames of several shards of one run, in frame order. Throws when they
// are of different runs or a frame comes twice.
SimRecord merge_sim_records(const std::vector<SimRecord>& shards);
// Frame indices of 1..total that no shard holds.
std::vector<int> missing_frames(const SimRecord& record);

// The last line of `eslam sim`: "frames: N, mismatching: M, match-mismatching:
// K, cycles/frame median: C, match cycles median: X".
std::string sim_summary(const std::vector<SimFrameResult>& frames);
bool all_match(const std::vector<SimFrameResult>& frames);

}  // namespace eslam::cli
