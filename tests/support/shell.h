// Runs a shell command for the tests of the scripts: its exit status and
// everything it printed (standard output and error together).
#pragma once

#include <string>

namespace eslam::test {

struct ScriptRun {
  int status = -1;  // exit status; -1 when it could not start or was killed
  std::string out;
};

ScriptRun run_shell(const std::string& command);

}  // namespace eslam::test
