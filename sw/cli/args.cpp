#include "cli/args.h"

#include <algorithm>

namespace eslam::cli {

Args::Args(const std::string& command, const std::vector<std::string>& words,
           const std::vector<OptionSpec>& spec)
    : command_(command) {
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i];
    if (w.rfind("--", 0) != 0)
      throw UsageError("unexpected argument '" + w + "' for 'eslam " + command + "'");
    const std::string name = w.substr(2);
    const auto it = std::find_if(spec.begin(), spec.end(),
                                 [&](const OptionSpec& s) { return s.name == name; });
    if (it == spec.end()) throw UsageError("unknown option '" + w + "' for 'eslam " + command + "'");
    if (!it->takes_value) {
      values_[name] = "";
      continue;
    }
    if (i + 1 >= words.size()) throw UsageError("option '" + w + "' needs a value");
    values_[name] = words[++i];
  }
}

std::optional<std::string> Args::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::require(const std::string& name) const {
  const auto v = get(name);
  if (!v) throw UsageError("'eslam " + command_ + "' needs --" + name);
  return *v;
}

int Args::get_int(const std::string& name, int fallback, int lo, int hi) const {
  const auto v = get(name);
  if (!v) return fallback;
  size_t used = 0;
  long long n = 0;
  try {
    n = std::stoll(*v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v->size() || v->empty())
    throw UsageError("--" + name + " takes a whole number, not '" + *v + "'");
  if (n < lo || n > hi)
    throw UsageError("--" + name + " " + *v + " is outside " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  return static_cast<int>(n);
}

std::string Args::get_choice(const std::string& name, const std::string& fallback,
                             const std::vector<std::string>& choices) const {
  const auto v = get(name);
  if (!v) return fallback;
  if (std::find(choices.begin(), choices.end(), *v) != choices.end()) return *v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
  throw UsageError("--" + name + " takes " + list + ", not '" + *v + "'");
}

}  // namespace eslam::cli
