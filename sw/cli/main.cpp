// eslam: the command-line front end. `eslam --help` lists the commands.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"

namespace {

constexpr const char* kUsage =
    "usage: eslam COMMAND [OPTIONS]   (eslam COMMAND --help for its options)\n"
    "\n"
    "eSLAM: the ORB extractor and BRIEF matcher of Liu et al., DAC 2019, as a\n"
    "bit-exact golden model and as RTL (verilated here, on a Zynq board), with\n"
    "the SLAM host code around them. Back ends: golden (the model), rtl (the\n"
    "verilated accelerator), fpga (the board, through UIO), opencv (cv::ORB).\n"
    "\n"
    "commands:\n"
    "  extract   ORB features of one image (level x y score orientation descriptor)\n"
    "  match     nearest map descriptor for each query feature\n"
    "  sim       a TUM sequence through the verilated accelerator and the model\n"
    "  eval      ATE and RPE of an estimated trajectory against TUM ground truth\n"
    "  run       the SLAM on a TUM RGB-D sequence: trajectory and time per stage\n"
    "  synth     write a synthetic RGB-D sequence (exact depth and poses) in TUM layout\n";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string cmd = words[0];
  const std::vector<std::string> rest(words.begin() + 1, words.end());
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (cmd == "--version") {
      std::cout << "eslam " << ESLAM_VERSION << "\n";
      return 0;
    }
    if (cmd == "extract") return eslam::cli::run_extract(rest);
    if (cmd == "match") return eslam::cli::run_match(rest);
    if (cmd == "sim") return eslam::cli::run_sim(rest);
    if (cmd == "eval") return eslam::cli::run_eval(rest);
    if (cmd == "run") return eslam::cli::run_run(rest);
    if (cmd == "synth") return eslam::cli::run_synth(rest);
    throw eslam::cli::UsageError("unknown command '" + cmd + "'");
  } catch (const eslam::cli::UsageError& e) {
    const bool known = cmd == "extract" || cmd == "match" || cmd == "sim" || cmd == "eval" ||
                       cmd == "run" || cmd == "synth";
    std::cerr << "eslam: " << e.what() << "\n(run 'eslam " << (known ? cmd + " " : "")
              << "--help')\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "eslam " << cmd << ": error: " << e.what() << "\n";
    return 1;
  }
}
