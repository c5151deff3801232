#include "io/data_root.h"

#include <cctype>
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
  std::string v = ci;
  for (char& c : v) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // CI services set CI=true, some CI=1 or CI=yes; only an explicit "off" is off.
  return !(v.empty() || v == "false" || v == "0" || v == "no" || v == "off");
}

}  // namespace eslam
