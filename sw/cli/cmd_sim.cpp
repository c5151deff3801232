// eslam sim: every frame of a TUM sequence through the verilated accelerator
// and the golden model, record by record: the features, and the matches of
// each frame's features against the previous frame's.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/extractor_options.h"
#include "cli/sim_record.h"
#include "common/parse_number.h"
#include "feature/extractor.h"
#include "io/feature_io.h"
#include "io/image_io.h"
#include "io/tum_list.h"
#include "match/brief_matcher.h"
#include "match/guided_map.h"
#include "match/guided_matcher.h"
#include "sim/activity.h"
#include "sim/rtl_accelerator.h"

namespace eslam::cli {
namespace {

constexpr const char* kHelp =
    "usage: eslam sim --dataset DIR [--frames N] [--skip K] [--shard I/N] [--record F]\n"
    "                 [--seed S] [--latency L] [--stall P]\n"
    "                 [--features N] [--threshold T] [--threshold-low T] [--trace F.fst]\n"
    "                 [--activity F.saif [--activity-frame K] [--activity-window A:B]\n"
    "                  [--activity-instance PATH]]\n"
    "       eslam sim --merge F[,F...]\n"
    "\n"
    "Runs each frame of the TUM sequence in DIR (its rgb.txt) through the verilated\n"
    "accelerator (rtl/eslam_top.v behind an AXI memory model, programmed by the\n"
    "register-level driver) and through the golden model, and compares every\n"
    "feature record. Each frame runs start to done: extraction, then the BRIEF\n"
    "Matcher matches its features against the previous frame's (the map; empty\n"
    "for the first frame), and every match record is compared too; then a guided\n"
    "matching run (docs/spec.md 9.1) of its features, from memory, against the\n"
    "previous frame's where they were (windows of 15 pixels, 1.2x a level), and\n"
    "those records are compared as well. Prints one\n"
    "line per frame with its cycles, the first differing record of a failing\n"
    "frame, and last\n"
    "  frames: N, mismatching: M, match-mismatching: K, cycles/frame median: C,\n"
    "  match cycles median: X\n"
    "(M frames with differing feature records, K with differing match records;\n"
    "X: cycles from the extractor's done to the matcher's). Exits 1 when any\n"
    "frame differs.\n"
    "\n"
    "Each frame's AXI stalls are seeded from --seed and the frame's number.\n"
    "Shards: --shard I/N runs the I-th (0..N-1) of N equal consecutive parts of\n"
    "the frames; a part's first frame is matched against the model's features of\n"
    "the frame before it (what the RTL gives when that frame matches). --record F\n"
    "writes every frame's result to F; --merge reads the records of all shards\n"
    "(files, or folders of *.simrec files), checks each frame is there once and\n"
    "prints the summary line of the whole run (docs/testing.md).\n"
    "\n"
    "  --dataset DIR      TUM sequence folder (rgb.txt, rgb/)\n"
    "  --frames N         N frames (default: all after --skip)\n"
    "  --skip K           leave out the first K frames (default 0)\n"
    "  --shard I/N        the I-th of N parts of those frames (default 0/1)\n"
    "  --record FILE      write each frame's result (for --merge)\n"
    "  --merge F[,F...]   merge records: files or folders of *.simrec files\n"
    "  --seed S           seed of the AXI stalls (default 1)\n"
    "  --latency L        AXI read latency in cycles (default 40)\n"
    "  --stall P          stall probability per channel and cycle, 0..0.9 (default 0.1)\n"
    "  --features N, --threshold T, --threshold-low T   as for 'eslam extract'\n"
    "  --trace FILE.fst   waveform of every cycle (large: about 1 GB per frame)\n"
    "  --activity F.saif  switching activity of one frame as SAIF for Vivado's power\n"
    "                     analysis (make power ACTIVITY=F.saif; docs/fpga.md, Energy),\n"
    "                     and F.saif.info: the frame's cycles for the energy\n"
    "  --activity-frame K the frame (1..N as printed; default the first one run)\n"
    "  --activity-window A:B  cycles A to B from the frame's start (default: all of\n"
    "                     it; the start is the driver's first register access)\n"
    "  --activity-instance PATH  eslam_top's cell in the implemented design\n"
    "                     (default eslam_bd_i/eslam/inst, fpga/vivado/block_design.tcl)\n";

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

// The first differing record of two match lists (or their counts), when they differ.
void print_match_difference(const char* what, const std::vector<MatchResult>& want,
                            const std::vector<MatchResult>& got) {
  const size_t k = first_difference(want, got);
  if (want.size() == got.size() && k == want.size()) return;
  if (k < std::min(want.size(), got.size())) {
    const MatchResult& a = got[k];
    const MatchResult& b = want[k];
    std::cout << "  first differing " << what << " record " << k << ": rtl (" << a.best_index
              << ", " << a.best_distance << ", " << a.second_distance << "), model ("
              << b.best_index << ", " << b.best_distance << ", " << b.second_distance << ")\n";
  } else {
    std::cout << "  " << what << " record counts differ: rtl " << got.size() << ", model "
              << want.size() << "\n";
  }
}

// "I/N" with 0 <= I < N.
std::pair<int, int> parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  int i = -1, n = 0;
  if (slash != std::string::npos && slash > 0 && slash + 1 < text.size() &&
      text.find_first_not_of("0123456789/") == std::string::npos &&
      text.find('/', slash + 1) == std::string::npos && slash <= 6 && text.size() - slash <= 7) {
    i = std::stoi(text.substr(0, slash));
    n = std::stoi(text.substr(slash + 1));
  }
  if (n < 1 || i < 0 || i >= n)
    throw UsageError("--shard takes I/N with 0 <= I < N (e.g. 0/4), not '" + text + "'");
  return {i, n};
}

// The record files named by --merge: files, and the *.simrec files of folders.
std::vector<std::string> record_paths(const std::string& list) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    if (fs::is_directory(item)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(item))
        if (e.is_regular_file() && e.path().extension() == ".simrec")
          in_dir.push_back(e.path().string());
      if (in_dir.empty()) throw std::runtime_error(item + " holds no *.simrec record files");
      std::sort(in_dir.begin(), in_dir.end());
      out.insert(out.end(), in_dir.begin(), in_dir.end());
    } else {
      out.push_back(item);
    }
  }
  if (out.empty()) throw UsageError("--merge needs record files or folders");
  return out;
}

int merge(const std::string& list) {
  std::vector<SimRecord> shards;
  for (const std::string& path : record_paths(list)) shards.push_back(read_sim_record(path));
  const SimRecord all = merge_sim_records(shards);
  const std::vector<int> missing = missing_frames(all);
  for (const SimFrameResult& f : all.frames)
    if (!f.features_ok || !f.matches_ok)
      std::cout << "frame " << f.index << " (" << f.timestamp << "): "
                << (f.features_ok ? "" : "feature records differ ")
                << (f.matches_ok ? "" : "match records differ") << "\n";
  if (!missing.empty()) {
    std::cout << "missing: " << missing.size() << " of " << all.total << " frames (first "
              << missing.front() << ")\n";
  }
  std::cout << "merged " << shards.size() << " records of " << all.run << "\n"
            << sim_summary(all.frames) << "\n";
  return all_match(all.frames) && missing.empty() ? 0 : 1;
}

// "A:B" with 0 <= A < B (B may be empty: to the frame's end).
std::pair<uint64_t, uint64_t> parse_window(const std::string& text) {
  const size_t colon = text.find(':');
  const std::string a = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string b = colon == std::string::npos ? "" : text.substr(colon + 1);
  const auto number = [](const std::string& t) {
    return !t.empty() && t.size() <= 12 && t.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!number(a) || !(b.empty() || number(b)) || (!b.empty() && std::stoull(b) <= std::stoull(a)))
    throw UsageError("--activity-window takes A:B cycles with A < B (or A:), not '" + text + "'");
  return {std::stoull(a), b.empty() ? UINT64_MAX : std::stoull(b)};
}

}  // namespace

const char* sim_help() { return kHelp; }

int run_sim(const std::vector<std::string>& words) {
  const Args args("sim", words,
                  {{"dataset", true}, {"frames", true}, {"skip", true}, {"shard", true},
                   {"record", true}, {"merge", true}, {"seed", true}, {"latency", true},
                   {"stall", true}, {"features", true}, {"threshold", true},
                   {"threshold-low", true}, {"trace", true}, {"activity", true},
                   {"activity-frame", true}, {"activity-window", true},
                   {"activity-instance", true}});
  if (const auto list = args.get("merge")) {
    if (args.has("dataset") || args.has("record"))
      throw UsageError("--merge takes no --dataset or --record: it only reads records");
    return merge(*list);
  }
  const std::string dir = args.require("dataset");
  const ExtractorConfig config = extractor_config(args);
  sim::RtlOptions options;
  options.seed = static_cast<uint32_t>(args.get_int("seed", 1, 0, 1 << 30));
  options.read_latency = static_cast<unsigned>(args.get_int("latency", 40, 1, 1000));
  const int stall_pct = [&] {
    const auto v = args.get("stall");
    if (!v) return 10;
    double p = -1;
    if (!parse_finite_double(*v, p) || !(p >= 0 && p <= 0.9))
      throw UsageError("--stall takes a probability from 0 to 0.9, not '" + *v + "'");
    return static_cast<int>(p * 100 + 0.5);
  }();
  options.stall = stall_pct / 100.0;
  options.trace_path = args.get("trace").value_or("");
  const std::string activity_path = args.get("activity").value_or("");
  if (activity_path.empty() && (args.has("activity-frame") || args.has("activity-window") ||
                                args.has("activity-instance")))
    throw UsageError("--activity-frame, --activity-window and --activity-instance need --activity");
  if (!activity_path.empty() && !options.trace_path.empty())
    throw UsageError("--activity and --trace cannot be combined (one trace per model)");
  options.activity = !activity_path.empty();
  const auto activity_window = parse_window(args.get("activity-window").value_or("0:"));
  const auto [shard, shards] = parse_shard(args.get("shard").value_or("0/1"));

  const std::vector<TumEntry> listed = read_tum_list(dir, "rgb.txt");
  if (listed.empty()) throw std::runtime_error(dir + "/rgb.txt lists no frames");
  const int listed_n = static_cast<int>(listed.size());
  const int skip = args.get_int("skip", 0, 0, listed_n - 1);
  // The run: frames [skip, skip + total) of the list; this shard: [begin, end)
  // of the run, numbered 1..total in what it prints and records.
  const int total = args.get_int("frames", listed_n - skip, 1, listed_n - skip);
  const int begin = static_cast<int>(static_cast<int64_t>(total) * shard / shards);
  const int end = static_cast<int>(static_cast<int64_t>(total) * (shard + 1) / shards);

  SimRecord record;
  {
    std::filesystem::path seq = std::filesystem::path(dir).lexically_normal();
    if (seq.filename().empty()) seq = seq.parent_path();  // "DIR/"
    std::ostringstream run;
    run << (seq.filename().empty() ? std::string("sequence") : seq.filename().string()) << " skip="
        << skip << " frames=" << total << " seed=" << options.seed
        << " latency=" << options.read_latency << " stall=" << stall_pct
        << "% features=" << config.max_features << " threshold=" << config.fast_threshold
        << " threshold-low=" << config.fast_threshold_low;
    record.run = run.str();
  }
  record.total = total;

  const int activity_frame =
      activity_path.empty() ? 0 : args.get_int("activity-frame", begin + 1, begin + 1, end);
  const std::string activity_fst = activity_path + ".fst.tmp";
  sim::RtlAccelerator accelerator(options);
  std::vector<Descriptor> want_map, got_map;  // the previous frame's descriptors
  std::vector<Feature> want_prev, got_prev;   // ... and features (the guided map)
  if (begin > 0 && begin < end) {
    // A later shard: the frame before its first is not simulated here; its
    // map is the model's features of that frame (the RTL's, when it matches).
    want_prev = extract_features(
        load_grey_image(listed[static_cast<size_t>(skip + begin - 1)].path), config);
    for (const Feature& f : want_prev) want_map.push_back(f.descriptor);
    got_map = want_map;
    got_prev = want_prev;
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = begin; i < end; ++i) {
    const TumEntry& entry = listed[static_cast<size_t>(skip + i)];
    const GreyImage image = load_grey_image(entry.path);
    const std::vector<Feature> want = extract_features(image, config);
    // Each frame's stalls from the run's seed and the frame's number: the
    // same whichever shard runs it.
    accelerator.memory().reseed(options.seed ^ (static_cast<uint32_t>(i + 1) * 0x9E3779B9u));
    if (i + 1 == activity_frame)
      accelerator.activity_begin(activity_fst, activity_window.first, activity_window.second);
    const auto activity_t0 = std::chrono::steady_clock::now();
    const uint64_t frame_start = accelerator.cycles_simulated();
    const sim::RtlFrameRun frame = accelerator.session().extract_and_match(image, config, got_map);
    if (i + 1 == activity_frame) {
      const uint64_t frame_span = accelerator.cycles_simulated() - frame_start;
      const uint64_t covered = accelerator.activity_end();
      if (covered == 0) {
        std::filesystem::remove(activity_fst);
        throw UsageError("--activity-window starts after the frame's end (" +
                         std::to_string(frame_span) + " cycles)");
      }
      sim::SaifOptions so;
      so.instance = args.get("activity-instance").value_or(so.instance);
      const auto t1 = std::chrono::steady_clock::now();
      const sim::SaifSummary sum = sim::write_saif_from_fst(activity_fst, activity_path, so);
      std::filesystem::remove(activity_fst);
      const auto t2 = std::chrono::steady_clock::now();
      std::ofstream info(activity_path + ".info");
      info << "frame " << i + 1 << "\ntimestamp " << entry.timestamp_text
           << "\nframe_cycles " << frame.matching.cycles << "\nextraction_cycles "
           << frame.extraction.cycles << "\nframe_span " << frame_span << "\nwindow_begin "
           << activity_window.first << "\nwindow_cycles " << sum.cycles << "\nclock_mhz 100"
           << "\nstrip_path " << so.root << "\ninstance " << so.instance << "\nnets " << sum.nets
           << "\n";
      if (!info) throw std::runtime_error("cannot write " + activity_path + ".info");
      std::cout << "activity: frame " << i + 1 << ", cycles " << activity_window.first << ".."
                << activity_window.first + sum.cycles << " of " << frame_span << ", " << sum.nets
                << " nets, " << sum.toggles << " toggles -> " << activity_path << " ("
                << std::filesystem::file_size(activity_path) << " bytes; simulated with dump "
                << std::fixed << std::setprecision(1)
                << std::chrono::duration<double>(t1 - activity_t0).count() << " s, SAIF "
                << std::chrono::duration<double>(t2 - t1).count() << " s)\n";
      std::cout.unsetf(std::ios::fixed);
    }
    const sim::RtlRun& got = frame.extraction;
    std::vector<Descriptor> want_desc, got_desc;
    for (const Feature& f : want) want_desc.push_back(f.descriptor);
    for (const Feature& f : got.features) got_desc.push_back(f.descriptor);
    const std::vector<MatchResult> want_matches = match_descriptors(want_desc, want_map);
    const std::vector<MatchResult>& got_matches = frame.matching.matches;
    const size_t first_match_diff = first_difference(want_matches, got_matches);
    const size_t map_size = got_map.size();
    want_map = want_desc;
    got_map = got_desc;
    // The guided mode too (docs/spec.md 9.1): the frame's features, from
    // memory, against the previous frame's where they were, the tracker's
    // window of 15 pixels.
    GuidedConfig gcfg;
    gcfg.grid = guided_grid(image.width, image.height);
    gcfg.radius = guided_radii(15.0);
    const GuidedMap want_gmap = guided_map(predictions_at(want_prev), gcfg.grid);
    const GuidedMap got_gmap = guided_map(predictions_at(got_prev), gcfg.grid);
    const sim::RtlMatchRun got_guided = accelerator.session().match_guided(got.features, got_gmap.entries, gcfg);
    const std::vector<MatchResult> want_guided =
        match_guided(guided_queries(want), want_gmap.entries, gcfg);
    const size_t first_guided_diff = first_difference(want_guided, got_guided.matches);
    const bool guided_ok = want_guided.size() == got_guided.matches.size() &&
                           first_guided_diff == want_guided.size();
    want_prev = want;
    got_prev = got.features;
    const size_t first_diff = first_difference(want, got.features);

    SimFrameResult result;
    result.index = i + 1;
    result.timestamp = entry.timestamp_text;
    result.features_ok = want.size() == got.features.size() && first_diff == want.size();
    result.matches_ok = want_matches.size() == got_matches.size() &&
                        first_match_diff == want_matches.size() && guided_ok;
    result.cycles = got.cycles;
    result.match_cycles = frame.matching.cycles - got.cycles;
    record.frames.push_back(result);

    const int done = i - begin + 1, left = end - i - 1;
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "[" << i + 1 << "/" << total << "] " << entry.timestamp_text << ": "
              << got.features.size() << " records, " << got.cycles << " cycles, "
              << (result.features_ok ? "match" : "MISMATCH") << "; " << got_matches.size()
              << " x " << map_size << " matches (previous frame), " << result.match_cycles
              << " cycles, " << (result.matches_ok ? "match" : "MISMATCH") << "; guided "
              << got_guided.matches.size() << " x " << got_gmap.entries.size() << ", "
              << got_guided.cycles << " cycles, " << (guided_ok ? "match" : "MISMATCH") << "  ("
              << std::fixed << std::setprecision(0)
              << accelerator.cycles_simulated() / std::max(secs, 1e-9) << " cycles/s, ETA "
              << std::setprecision(0) << secs / done * left << " s)\n";
    std::cout.unsetf(std::ios::fixed);
    if (!result.features_ok) {
      if (first_diff < std::min(want.size(), got.features.size())) {
        std::cout << "  first differing record " << first_diff << ":\n    rtl:   "
                  << describe(got.features[first_diff]) << "\n    model: "
                  << describe(want[first_diff]) << "\n";
      } else {
        std::cout << "  record counts differ: rtl " << got.features.size() << ", model "
                  << want.size() << "\n";
      }
    }
    print_match_difference("match", want_matches, got_matches);
    print_match_difference("guided match", want_guided, got_guided.matches);
    std::cout.flush();
  }
  if (const auto path = args.get("record")) write_sim_record(*path, record);
  if (shards > 1)
    std::cout << "shard " << shard << "/" << shards << ": frames " << begin + 1 << ".." << end
              << " of " << total << "\n";
  std::cout << "extractor: " << sim::RtlAccelerator::kExtractLanes
            << (sim::RtlAccelerator::kExtractLanes == 1 ? " pixel" : " pixels")
            << " a clock (EXTRACT_LANES)\n";
  std::cout << sim_summary(record.frames) << "\n";
  return all_match(record.frames) ? 0 : 1;
}

}  // namespace eslam::cli
