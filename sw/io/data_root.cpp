#include "io/data_root.h"

#include <cstdlib>

namespace eslam {

std::string data_root() {
  const char* env = std::getenv("ESLAM_DATA");
  if (env != nullptr && *env != '\0') return env;
  return ESLAM_DEFAULT_DATA;
}

std::string sequence_dir(const std::string& sequence) { return data_root() + "/" + sequence; }

bool running_under_ci() {
  const char* ci = std::getenv("CI");
  if (ci == nullptr) return false;
  const std::string v = ci;
  return v == "true" || v == "1" || v == "TRUE" || v == "True";
}

}  // namespace eslam
