#include "cli/sim_record.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace eslam::cli {
namespace {

constexpr const char* kMagic = "# eslam sim record 1";

std::runtime_error bad(const std::string& path, int line, const std::string& what) {
  return std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

bool parse_ok(const std::string& word, const std::string& path, int line) {
  if (word == "ok") return true;
  if (word == "MISMATCH") return false;
  throw bad(path, line, "expected ok or MISMATCH, not '" + word + "'");
}

uint32_t median(std::vector<uint32_t> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

void write_sim_record(const std::string& path, const SimRecord& record) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << kMagic << "\nrun: " << record.run << "\ntotal: " << record.total << "\n";
  for (const SimFrameResult& f : record.frames)
    out << f.index << ' ' << f.timestamp << ' ' << (f.features_ok ? "ok" : "MISMATCH") << ' '
        << (f.matches_ok ? "ok" : "MISMATCH") << ' ' << f.cycles << ' ' << f.match_cycles << "\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

SimRecord read_sim_record(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path + " (an 'eslam sim --record' file)");
  SimRecord r;
  std::string line;
  int n = 0;
  if (!std::getline(in, line) || line != kMagic)
    throw bad(path, 1, "not an 'eslam sim --record' file (first line must be '" +
                           std::string(kMagic) + "')");
  ++n;
  if (!std::getline(in, line) || line.rfind("run: ", 0) != 0)
    throw bad(path, 2, "expected 'run: NAME'");
  r.run = line.substr(5);
  ++n;
  if (!std::getline(in, line) || line.rfind("total: ", 0) != 0)
    throw bad(path, 3, "expected 'total: N'");
  ++n;
  {
    std::istringstream ss(line.substr(7));
    if (!(ss >> r.total) || r.total < 1 || !(ss >> std::ws).eof())
      throw bad(path, 3, "expected 'total: N' with N >= 1");
  }
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    std::istringstream ss(line);
    SimFrameResult f;
    std::string features, matches;
    int64_t cycles = -1, match_cycles = -1;
    if (!(ss >> f.index >> f.timestamp >> features >> matches >> cycles >> match_cycles) ||
        !(ss >> std::ws).eof())
      throw bad(path, n, "expected 'INDEX TIMESTAMP ok|MISMATCH ok|MISMATCH CYCLES MATCH_CYCLES'");
    if (f.index < 1 || f.index > r.total)
      throw bad(path, n, "frame index " + std::to_string(f.index) + " outside 1.." +
                             std::to_string(r.total));
    constexpr int64_t kMax = std::numeric_limits<uint32_t>::max();
    if (cycles < 0 || cycles > kMax || match_cycles < 0 || match_cycles > kMax)
      throw bad(path, n, "cycle counts must lie in 0.." + std::to_string(kMax));
    f.features_ok = parse_ok(features, path, n);
    f.matches_ok = parse_ok(matches, path, n);
    f.cycles = static_cast<uint32_t>(cycles);
    f.match_cycles = static_cast<uint32_t>(match_cycles);
    r.frames.push_back(f);
  }
  return r;
}

SimRecord merge_sim_records(const std::vector<SimRecord>& shards) {
  if (shards.empty()) throw std::runtime_error("no records to merge");
  SimRecord out;
  out.run = shards.front().run;
  out.total = shards.front().total;
  for (const SimRecord& s : shards) {
    if (s.run != out.run || s.total != out.total)
      throw std::runtime_error("records of different runs: '" + out.run + "' (" +
                               std::to_string(out.total) + " frames) and '" + s.run + "' (" +
                               std::to_string(s.total) + " frames)");
    out.frames.insert(out.frames.end(), s.frames.begin(), s.frames.end());
  }
  std::sort(out.frames.begin(), out.frames.end(),
            [](const SimFrameResult& a, const SimFrameResult& b) { return a.index < b.index; });
  for (size_t k = 1; k < out.frames.size(); ++k)
    if (out.frames[k].index == out.frames[k - 1].index)
      throw std::runtime_error("frame " + std::to_string(out.frames[k].index) +
                               " is in more than one record (overlapping shards)");
  return out;
}

std::vector<int> missing_frames(const SimRecord& record) {
  std::vector<int> out;
  size_t k = 0;
  for (int i = 1; i <= record.total; ++i) {
    while (k < record.frames.size() && record.frames[k].index < i) ++k;
    if (k == record.frames.size() || record.frames[k].index != i) out.push_back(i);
  }
  return out;
}

std::string sim_summary(const std::vector<SimFrameResult>& frames) {
  int mismatching = 0, match_mismatching = 0;
  std::vector<uint32_t> cycles, match_cycles;
  for (const SimFrameResult& f : frames) {
    mismatching += f.features_ok ? 0 : 1;
    match_mismatching += f.matches_ok ? 0 : 1;
    cycles.push_back(f.cycles);
    match_cycles.push_back(f.match_cycles);
  }
  std::ostringstream s;
  s << "frames: " << frames.size() << ", mismatching: " << mismatching
    << ", match-mismatching: " << match_mismatching << ", cycles/frame median: " << median(cycles)
    << ", match cycles median: " << median(match_cycles);
  return s.str();
}

bool all_match(const std::vector<SimFrameResult>& frames) {
  return std::all_of(frames.begin(), frames.end(),
                     [](const SimFrameResult& f) { return f.features_ok && f.matches_ok; });
}

}  // namespace eslam::cli
