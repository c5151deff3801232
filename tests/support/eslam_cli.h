// The real `eslam` binary of this build, run as a user runs it, for the tests
// of its commands: exit status, standard output and standard error apart.
#pragma once

#include <string>
#include <vector>

#include "support/temp_dir.h"

namespace eslam::test {

struct CliRun {
  int status = -1;  // exit status, or -1 when the process did not exit normally
  std::string out, err;
};

// `eslam ARGS...` (each argument shell-quoted), standard input from
// /dev/null, its output caught in files of `scratch` (removed after).
CliRun run_eslam(const std::vector<std::string>& args, const TempDir& scratch);

// `s` as one shell word.
std::string shell_quote(const std::string& s);

// The lines of `text`, without their newlines.
std::vector<std::string> lines_of(const std::string& text);

}  // namespace eslam::test
