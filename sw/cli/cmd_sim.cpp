// eslam sim: every frame of a TUM sequence through the verilated accelerator
// and the golden model, record by record: the features, and the matches of
// each frame's features against the previous frame's.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "common/tables.h"
#include "feature/extractor.h"
#include "io/feature_io.h"
#include "io/image_io.h"
#include "io/tum_list.h"
#include "match/brief_matcher.h"
#include "sim/rtl_accelerator.h"

namespace eslam::cli {
namespace {

constexpr const char* kHelp =
    "usage: eslam sim --dataset DIR [--frames N] [--seed S] [--latency L] [--stall P]\n"
    "                 [--features N] [--threshold T] [--threshold-low T] [--trace F.fst]\n"
    "\n"
    "Runs each frame of the TUM sequence in DIR (its rgb.txt) through the verilated\n"
    "accelerator (rtl/eslam_top.sv behind an AXI memory model, programmed by the\n"
    "register-level driver) and through the golden model, and compares every\n"
    "feature record. Each frame runs start to done: extraction, then the BRIEF\n"
    "Matcher matches its features against the previous frame's (the map; empty\n"
    "for the first frame), and every match record is compared too. Prints one\n"
    "line per frame with its cycles, the first differing record of a failing\n"
    "frame, and last\n"
    "  frames: N, mismatching: M, match-mismatching: K, cycles/frame median: C,\n"
    "  match cycles median: X\n"
    "(M frames with differing feature records, K with differing match records;\n"
    "X: cycles from the extractor's done to the matcher's). Exits 1 when any\n"
    "frame differs.\n"
    "\n"
    "  --dataset DIR      TUM sequence folder (rgb.txt, rgb/)\n"
    "  --frames N         the first N frames (default: all)\n"
    "  --seed S           seed of the AXI stalls (default 1)\n"
    "  --latency L        AXI read latency in cycles (default 40)\n"
    "  --stall P          stall probability per channel and cycle, 0..0.9 (default 0.1)\n"
    "  --features N, --threshold T, --threshold-low T   as for 'eslam extract'\n"
    "  --trace FILE.fst   waveform of every cycle (large: about 1 GB per frame)\n";

std::string describe(const Feature& f) {
  std::ostringstream s;
  s << f.level << ' ' << f.x << ' ' << f.y << ' ' << f.score << ' ' << f.orientation << ' '
    << (f.strong ? "strong" : "weak") << ' ' << descriptor_to_hex(f.descriptor);
  return s.str();
}

// Index of the first element that differs within the common length (that
// length when the shorter list is a prefix of the longer).
template <typename T>
size_t first_difference(const std::vector<T>& a, const std::vector<T>& b) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t k = 0; k < n; ++k)
    if (!(a[k] == b[k])) return k;
  return n;
}

}  // namespace

int run_sim(const std::vector<std::string>& words) {
  const Args args("sim", words,
                  {{"dataset", true}, {"frames", true}, {"seed", true}, {"latency", true},
                   {"stall", true}, {"features", true}, {"threshold", true},
                   {"threshold-low", true}, {"trace", true}, {"help", false}});
  if (args.has("help")) {
    std::cout << kHelp;
    return 0;
  }
  const std::string dir = args.require("dataset");
  ExtractorConfig config;
  config.max_features = args.get_int("features", config.max_features, 1, tables::kMaxFeatures);
  config.fast_threshold = args.get_int("threshold", config.fast_threshold, 0, 255);
  config.fast_threshold_low = args.get_int(
      "threshold-low", std::min(config.fast_threshold_low, config.fast_threshold), 0,
      config.fast_threshold);
  sim::RtlOptions options;
  options.seed = static_cast<uint32_t>(args.get_int("seed", 1, 0, 1 << 30));
  options.read_latency = static_cast<unsigned>(args.get_int("latency", 40, 1, 1000));
  const int stall_pct = [&] {
    const auto v = args.get("stall");
    if (!v) return 10;
    size_t used = 0;
    double p = -1;
    try {
      p = std::stod(*v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != v->size() || p < 0 || p > 0.9)
      throw UsageError("--stall takes a probability from 0 to 0.9, not '" + *v + "'");
    return static_cast<int>(p * 100 + 0.5);
  }();
  options.stall = stall_pct / 100.0;
  options.trace_path = args.get("trace").value_or("");

  std::vector<TumEntry> frames = read_tum_list(dir, "rgb.txt");
  if (frames.empty()) throw std::runtime_error(dir + "/rgb.txt lists no frames");
  const int n = args.get_int("frames", static_cast<int>(frames.size()), 1,
                             static_cast<int>(frames.size()));
  frames.resize(static_cast<size_t>(n));

  sim::RtlAccelerator accelerator(options);
  std::vector<uint32_t> cycles, match_cycles;
  int mismatching = 0, match_mismatching = 0;
  std::vector<Descriptor> want_map, got_map;  // the previous frame's descriptors
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    const GreyImage image = load_grey_image(frames[i].path);
    const std::vector<Feature> want = extract_features(image, config);
    const sim::RtlFrameRun frame = accelerator.extract_and_match(image, config, got_map);
    const sim::RtlRun& got = frame.extraction;
    cycles.push_back(got.cycles);
    match_cycles.push_back(frame.matching.cycles - got.cycles);
    std::vector<Descriptor> want_desc, got_desc;
    for (const Feature& f : want) want_desc.push_back(f.descriptor);
    for (const Feature& f : got.features) got_desc.push_back(f.descriptor);
    const std::vector<MatchResult> want_matches = match_descriptors(want_desc, want_map);
    const std::vector<MatchResult>& got_matches = frame.matching.matches;
    const size_t first_match_diff = first_difference(want_matches, got_matches);
    const bool match_ok =
        want_matches.size() == got_matches.size() && first_match_diff == want_matches.size();
    const size_t map_size = got_map.size();
    want_map = want_desc;
    got_map = got_desc;
    const size_t first_diff = first_difference(want, got.features);
    const bool ok = want.size() == got.features.size() && first_diff == want.size();
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "[" << i + 1 << "/" << n << "] " << frames[i].timestamp_text << ": "
              << got.features.size() << " records, " << got.cycles << " cycles, "
              << (ok ? "match" : "MISMATCH") << "; " << got_matches.size() << " x "
              << map_size << " matches (previous frame), " << match_cycles.back()
              << " cycles, " << (match_ok ? "match" : "MISMATCH") << "  (" << std::fixed
              << std::setprecision(0)
              << accelerator.cycles_simulated() / std::max(secs, 1e-9) << " cycles/s, ETA "
              << std::setprecision(0) << secs / (i + 1) * (n - i - 1) << " s)\n";
    std::cout.unsetf(std::ios::fixed);
    if (!ok) {
      ++mismatching;
      if (first_diff < std::min(want.size(), got.features.size())) {
        std::cout << "  first differing record " << first_diff << ":\n    rtl:   "
                  << describe(got.features[first_diff]) << "\n    model: "
                  << describe(want[first_diff]) << "\n";
      } else {
        std::cout << "  record counts differ: rtl " << got.features.size() << ", model "
                  << want.size() << "\n";
      }
    }
    if (!match_ok) {
      ++match_mismatching;
      if (first_match_diff < std::min(want_matches.size(), got_matches.size())) {
        const MatchResult& a = got_matches[first_match_diff];
        const MatchResult& b = want_matches[first_match_diff];
        std::cout << "  first differing match record " << first_match_diff << ": rtl ("
                  << a.best_index << ", " << a.best_distance << ", " << a.second_distance
                  << "), model (" << b.best_index << ", " << b.best_distance << ", "
                  << b.second_distance << ")\n";
      } else {
        std::cout << "  match record counts differ: rtl " << got_matches.size() << ", model "
                  << want_matches.size() << "\n";
      }
    }
    std::cout.flush();
  }
  std::vector<uint32_t> sorted = cycles;
  std::sort(sorted.begin(), sorted.end());
  std::vector<uint32_t> sorted_match = match_cycles;
  std::sort(sorted_match.begin(), sorted_match.end());
  std::cout << "frames: " << n << ", mismatching: " << mismatching
            << ", match-mismatching: " << match_mismatching
            << ", cycles/frame median: " << sorted[sorted.size() / 2]
            << ", match cycles median: " << sorted_match[sorted_match.size() / 2] << "\n";
  return mismatching == 0 && match_mismatching == 0 ? 0 : 1;
}

}  // namespace eslam::cli
