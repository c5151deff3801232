// eslam: the command-line front end. `eslam --help` lists the commands.
#include <algorithm>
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

// The commands: name, entry point and help text (`eslam NAME --help`).
struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>&);
  const char* (*help)();
};

constexpr Command kCommands[] = {
    {"extract", eslam::cli::run_extract, eslam::cli::extract_help},
    {"match", eslam::cli::run_match, eslam::cli::match_help},
    {"sim", eslam::cli::run_sim, eslam::cli::sim_help},
    {"eval", eslam::cli::run_eval, eslam::cli::eval_help},
    {"run", eslam::cli::run_run, eslam::cli::run_help},
    {"synth", eslam::cli::run_synth, eslam::cli::synth_help},
};

const Command* find_command(const std::string& name) {
  for (const Command& c : kCommands)
    if (name == c.name) return &c;
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string cmd = words[0];
  const std::vector<std::string> rest(words.begin() + 1, words.end());
  const Command* command = find_command(cmd);
  try {
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (cmd == "--version") {
      std::cout << "eslam " << ESLAM_VERSION << "\n";
      return 0;
    }
    if (!command) throw eslam::cli::UsageError("unknown command '" + cmd + "'");
    if (std::find(rest.begin(), rest.end(), "--help") != rest.end()) {
      std::cout << command->help();
      return 0;
    }
    return command->run(rest);
  } catch (const eslam::cli::UsageError& e) {
    std::cerr << "eslam: " << e.what() << "\n(run 'eslam " << (command ? cmd + " " : "")
              << "--help')\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "eslam " << cmd << ": error: " << e.what() << "\n";
    return 1;
  }
}
