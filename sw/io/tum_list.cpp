#include "io/tum_list.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/parse_number.h"
#include "io/data_lines.h"

namespace eslam {

std::vector<TumEntry> read_tum_list(const std::string& dir, const std::string& name) {
  const std::string file = dir + "/" + name;
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file + " (is " + dir + " a TUM sequence folder?)");
  std::vector<TumEntry> out;
  std::string line;
  int line_no = 0;
  while (next_data_line(in, line, line_no)) {
    std::istringstream ss(line);
    TumEntry e;
    std::string extra;
    if (!(ss >> e.timestamp_text >> e.path) || (ss >> extra))
      throw std::runtime_error(file + ":" + std::to_string(line_no) +
                               ": expected 'timestamp path', got '" + line + "'");
    if (!parse_finite_double(e.timestamp_text, e.timestamp))
      throw std::runtime_error(file + ":" + std::to_string(line_no) + ": bad timestamp '" +
                               e.timestamp_text + "'");
    e.path = dir + "/" + e.path;
    out.push_back(e);
  }
  return out;
}

}  // namespace eslam
