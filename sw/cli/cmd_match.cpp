// eslam match: for each query feature, the nearest map feature by Hamming distance.
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/output.h"
#include "io/feature_io.h"
#include "match/brief_matcher.h"
#include "sim/rtl_accelerator.h"

namespace eslam::cli {
namespace {

constexpr const char* kHelp =
    "usage: eslam match --query FEATS --map FEATS [--backend golden|rtl] [--out FILE]\n"
    "\n"
    "Matches every query descriptor against every map descriptor, as the\n"
    "accelerator's BRIEF Matcher does (FEATS: files written by 'eslam extract').\n"
    "\n"
    "  --query FEATS   the current frame's features\n"
    "  --map FEATS     the map's features (their order gives the indices)\n"
    "  --backend B     golden (the C++ model; the default) or rtl (the verilated\n"
    "                  accelerator's BRIEF Matcher through the driver; its cycles\n"
    "                  go to standard error)\n"
    "  --out FILE      write there instead of standard output\n"
    "\n"
    "Output: a '#' header line, then one line per query,\n"
    "  query best_index best_distance second_distance\n"
    "best_index is the lowest index at the smallest distance; -1 where there is\n"
    "no map entry (best) or no second one (second_distance).\n";

long long shown(uint32_t v, uint32_t none) { return v == none ? -1 : static_cast<long long>(v); }

}  // namespace

const char* match_help() { return kHelp; }

int run_match(const std::vector<std::string>& words) {
  const Args args("match", words,
                  {{"query", true}, {"map", true}, {"backend", true}, {"out", true}});
  const std::string backend = args.get_choice("backend", "golden", {"golden", "rtl"});
  const std::string query_path = args.require("query");
  const std::string map_path = args.require("map");
  Output out(args.get("out"));

  std::vector<Descriptor> queries, map;
  for (const Feature& f : read_features_file(query_path)) queries.push_back(f.descriptor);
  for (const Feature& f : read_features_file(map_path)) map.push_back(f.descriptor);
  std::vector<MatchResult> results;
  if (backend == "rtl") {
    sim::RtlAccelerator accelerator(sim::RtlOptions{});
    const sim::RtlMatchRun run = accelerator.session().match(queries, map);
    results = run.matches;
    std::cerr << "eslam match: rtl: " << queries.size() << " x " << map.size() << " in "
              << run.cycles << " cycles (" << run.cycles / 100.0 / 1000.0 << " ms at 100 MHz)\n";
  } else {
    results = match_descriptors(queries, map);
  }

  std::ostream& os = out.stream();
  os << "# query best_index best_distance second_distance\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const MatchResult& r = results[i];
    os << i << ' ' << shown(r.best_index, kNoIndex) << ' ' << shown(r.best_distance, kNoDistance)
       << ' ' << shown(r.second_distance, kNoDistance) << '\n';
  }
  out.close();
  return 0;
}

}  // namespace eslam::cli
