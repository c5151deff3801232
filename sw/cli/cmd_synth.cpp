// eslam synth: a synthetic RGB-D sequence with exact depth and poses, written
// in the TUM layout so every other command reads it like real data.
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "synth/writer.h"

namespace eslam::cli {
namespace {

constexpr const char* kHelp =
    "usage: eslam synth --out DIR [--frames N] [--seed S] [--force]\n"
    "\n"
    "Renders a textured room (6 x 5 x 3 m, 3-6 textured boxes) by ray casting,\n"
    "with exact depth, along a smooth hand-held-like path at 30 Hz, and writes\n"
    "it as a TUM RGB-D sequence (docs/demo.md):\n"
    "  DIR/rgb/*.png, DIR/depth/*.png (16 bit, metres x 5000), DIR/rgb.txt,\n"
    "  DIR/depth.txt, DIR/associations.txt, DIR/groundtruth.txt (T_w_c) and\n"
    "  DIR/settings.yaml (freiburg1 intrinsics, no distortion).\n"
    "The same N and S always give byte-identical files.\n"
    "\n"
    "  --out DIR     the sequence folder (created; must be empty unless --force)\n"
    "  --frames N    frames to render, 1..100000 (default 120)\n"
    "  --seed S      scene, textures and path, 0..2147483647 (default 1)\n"
    "  --force       write into a non-empty DIR, replacing the files of the same name\n";

bool non_empty_dir(const std::string& dir) {
  std::error_code ec;
  return std::filesystem::is_directory(dir, ec) &&
         std::filesystem::directory_iterator(dir, ec) != std::filesystem::directory_iterator();
}

}  // namespace

const char* synth_help() { return kHelp; }

int run_synth(const std::vector<std::string>& words) {
  const Args args(
      "synth", words,
      {{"out", true}, {"frames", true}, {"seed", true}, {"force", false}});
  const std::string dir = args.require("out");
  synth::SequenceOptions options;
  options.frames = args.get_int("frames", options.frames, 1, 100000);
  options.seed = static_cast<uint64_t>(args.get_int("seed", 1, 0, 2147483647));
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw std::runtime_error(dir + " exists and is not a folder: pass a new folder to --out");
  if (non_empty_dir(dir) && !args.has("force"))
    throw std::runtime_error(dir + " is not empty: pass a new folder, or --force to overwrite");

  const auto start = std::chrono::steady_clock::now();
  const synth::SequenceSummary s = synth::write_sequence(dir, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << std::fixed << std::setprecision(2) << "eslam synth: " << s.frames << " frames, "
            << s.boxes << " boxes, seed " << options.seed << " -> " << dir << " (" << seconds
            << " s, " << 1000 * seconds / s.frames << " ms/frame)\n"
            << "  depth " << s.min_depth_m << " .. " << s.max_depth_m << " m (median "
            << s.median_depth_m << "), path " << s.path_length_m << " m\n"
            << "next: eslam run --dataset " << dir << " --settings " << dir
            << "/settings.yaml --out " << dir << "/trajectory.txt\n"
            << "      eslam eval --gt " << dir << "/groundtruth.txt --est " << dir
            << "/trajectory.txt\n";
  return 0;
}

}  // namespace eslam::cli
