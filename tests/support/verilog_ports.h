// The ports of a plain-Verilog module as written (rtl/eslam_top.v, the top
// Vivado packages): ANSI declarations `input wire [7:0] a, b,`, one or more
// names a declaration, // comments dropped.
#pragma once

#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>

namespace eslam::test {

struct VerilogPort {
  std::string direction;  // input, output or inout
  std::string range;      // between the brackets, "" for a single bit
  int count = 0;          // declarations of this name (1 unless written twice)
};

// Text without its // comments.
inline std::string without_line_comments(const std::string& text) {
  std::string code;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) code += line.substr(0, line.find("//")) + "\n";
  return code;
}

inline std::map<std::string, VerilogPort> verilog_ports(const std::string& text) {
  std::map<std::string, VerilogPort> ports;
  const std::string code = without_line_comments(text);
  // A declaration's names run from its range (or type) to the next
  // declaration, or to the end of the port list.
  const std::regex decl(R"(\b(input|output|inout)\s+wire\s*(\[([^\]]*)\])?)");
  const std::regex name(R"(\w+)");
  const auto end = std::sregex_iterator();
  for (auto it = std::sregex_iterator(code.begin(), code.end(), decl); it != end;) {
    const auto next = std::next(it);
    const size_t from = static_cast<size_t>(it->position() + it->length());
    size_t to = next != end ? static_cast<size_t>(next->position()) : code.find(')', from);
    if (to == std::string::npos) to = code.size();
    const std::string names = code.substr(from, to - from);
    for (auto n = std::sregex_iterator(names.begin(), names.end(), name); n != end; ++n) {
      VerilogPort& p = ports[n->str()];
      p.direction = (*it)[1];
      p.range = (*it)[3];
      ++p.count;
    }
    it = next;
  }
  return ports;
}

// The width of a literal range "N:0" as text, "1" without a range, "" when the
// range is not literal.
inline std::string literal_width(const std::string& range) {
  if (range.empty()) return "1";
  std::smatch m;
  return std::regex_match(range, m, std::regex(R"(\s*(\d+)\s*:\s*0\s*)"))
             ? std::to_string(std::stoi(m[1]) + 1)
             : "";
}

}  // namespace eslam::test
