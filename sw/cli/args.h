// Command-line options of one eslam command: `--name VALUE` and `--flag`.
// Parsed once at the edge; commands read typed values and never see argv.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace eslam::cli {

// A mistake in how the command was called: main prints it with a hint to
// --help and exits with status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;  // without the leading "--"
  bool takes_value;
};

class Args {
 public:
  // Throws UsageError for an unknown option, a missing value or a stray word.
  Args(const std::string& command, const std::vector<std::string>& words,
       const std::vector<OptionSpec>& spec);

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::optional<std::string> get(const std::string& name) const;
  std::string require(const std::string& name) const;
  int get_int(const std::string& name, int fallback, int lo, int hi) const;
  // Value of --name, one of `choices`, or the fallback.
  std::string get_choice(const std::string& name, const std::string& fallback,
                         const std::vector<std::string>& choices) const;

 private:
  std::string command_;
  std::map<std::string, std::string> values_;
};

}  // namespace eslam::cli
