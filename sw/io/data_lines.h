// The line-oriented text files the project reads (feature files, TUM lists):
// blank lines and lines starting with '#' are comments, and a trailing '\r'
// (a file written on Windows) is not part of the line.
#pragma once

#include <istream>
#include <string>

namespace eslam {

// Reads up to the next data line into `line`, without its '\r', skipping
// comments and blank lines; `line_no` counts every line read (1-based, for
// "FILE:LINE: ..." messages). False at the end of the input.
inline bool next_data_line(std::istream& in, std::string& line, int& line_no) {
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] != '#') return true;
  }
  return false;
}

}  // namespace eslam
