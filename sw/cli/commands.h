// The eslam subcommands. Each takes the words after its name and returns the
// process exit status; errors are thrown and reported once, in main.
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

}  // namespace eslam::cli
