// The eslam subcommands. Each takes the words after its name and returns the
// process exit status; errors are thrown and reported once, in main. Each
// one's help text (`eslam COMMAND --help`, printed by main) comes from
// COMMAND_help().
#pragma once

#include <string>
#include <vector>

namespace eslam::cli {

int run_extract(const std::vector<std::string>& words);
int run_match(const std::vector<std::string>& words);
int run_sim(const std::vector<std::string>& words);
int run_eval(const std::vector<std::string>& words);
int run_run(const std::vector<std::string>& words);
int run_synth(const std::vector<std::string>& words);

const char* extract_help();
const char* match_help();
const char* sim_help();
const char* eval_help();
const char* run_help();
const char* synth_help();

}  // namespace eslam::cli
