#include "support/shell.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace eslam::test {

ScriptRun run_shell(const std::string& command) {
  ScriptRun r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace eslam::test
