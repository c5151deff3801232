#include "io/tum_list.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace eslam {

std::vector<TumEntry> read_tum_list(const std::string& dir, const std::string& name) {
  const std::string file = dir + "/" + name;
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file + " (is " + dir + " a TUM sequence folder?)");
  std::vector<TumEntry> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    TumEntry e;
    std::string extra;
    if (!(ss >> e.timestamp_text >> e.path) || (ss >> extra))
      throw std::runtime_error(file + ":" + std::to_string(line_no) +
                               ": expected 'timestamp path', got '" + line + "'");
    size_t used = 0;
    try {
      e.timestamp = std::stod(e.timestamp_text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != e.timestamp_text.size() || !std::isfinite(e.timestamp))
      throw std::runtime_error(file + ":" + std::to_string(line_no) + ": bad timestamp '" +
                               e.timestamp_text + "'");
    e.path = dir + "/" + e.path;
    out.push_back(e);
  }
  return out;
}

}  // namespace eslam
