// eslam extract: ORB features of one image, as the accelerator computes them.
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/extractor_options.h"
#include "cli/output.h"
#include "feature/extractor.h"
#include "io/feature_io.h"
#include "io/image_io.h"
#include "sim/rtl_accelerator.h"

namespace eslam::cli {
namespace {

constexpr const char* kHelp =
    "usage: eslam extract --image FILE.png [--features N] [--threshold T]\n"
    "                     [--threshold-low T] [--descriptor rsbrief|orb]\n"
    "                     [--backend golden|rtl] [--trace F.fst] [--out FILE]\n"
    "\n"
    "Extracts ORB features from one image (grey, or colour converted to grey as\n"
    "OpenCV's BGR2GRAY does) with the bit-exact golden model of the accelerator:\n"
    "4-level pyramid (scale 1.2), FAST-9, Harris score, 3x3 NMS, the N best by score,\n"
    "intensity-centroid orientation and a 256-bit descriptor (docs/spec.md).\n"
    "\n"
    "  --image FILE       input image, 64x64 to 1280x1024, 8 bits per channel\n"
    "  --features N       features to keep, 1..1024 (default 1024)\n"
    "  --threshold T      main FAST threshold, 0..255 (default 20)\n"
    "  --threshold-low T  fallback FAST threshold, 0..T (default 7): corners found\n"
    "                     only at this threshold rank below every main-threshold\n"
    "                     corner and fill up frames with too few (blur); give the\n"
    "                     main threshold again to switch the fallback off\n"
    "  --descriptor D     rsbrief (the paper's, default) or orb (steered BRIEF)\n"
    "  --backend B        golden (the C++ model; the default) or rtl (the verilated\n"
    "                     accelerator behind an AXI memory model, same output)\n"
    "  --trace FILE.fst   with --backend rtl: a waveform of every cycle\n"
    "  --out FILE         write there instead of standard output\n"
    "\n"
    "Output: a '#' header line, then one feature per line,\n"
    "  level x y score orientation descriptor\n"
    "x, y in that level's pixels, orientation a bin, descriptor 64 hex digits (byte 0\n"
    "first), in rank order: main-threshold corners first, each class by score\n"
    "descending, then level, y, x.\n";

}  // namespace

const char* extract_help() { return kHelp; }

int run_extract(const std::vector<std::string>& words) {
  const Args args("extract", words,
                  {{"image", true}, {"features", true}, {"threshold", true}, {"threshold-low", true},
                   {"descriptor", true}, {"trace", true},
                   {"backend", true}, {"out", true}});
  ExtractorConfig config = extractor_config(args);
  config.descriptor = args.get_choice("descriptor", "rsbrief", {"rsbrief", "orb"}) == "orb"
                          ? DescriptorKind::kSteeredBrief
                          : DescriptorKind::kRsBrief;
  const std::string backend = args.get_choice("backend", "golden", {"golden", "rtl"});
  const std::string image_path = args.require("image");

  Output out(args.get("out"));  // opened first: a bad --out path fails before the work
  const GreyImage image = load_grey_image(image_path);
  if (backend == "rtl") {
    sim::RtlOptions options;
    options.trace_path = args.get("trace").value_or("");
    sim::RtlAccelerator accelerator(options);
    write_features(out.stream(), accelerator.session().extract(image, config).features);
  } else {
    write_features(out.stream(), extract_features(image, config));
  }
  out.close();
  return 0;
}

}  // namespace eslam::cli
