// TUM RGB-D file lists (rgb.txt, depth.txt): "timestamp path" per line, '#'
// comments. The paths are relative to the sequence folder.
#pragma once

#include <string>
#include <vector>

namespace eslam {

struct TumEntry {
  double timestamp = 0;
  std::string timestamp_text;  // as written, for output files
  std::string path;            // sequence folder + "/" + relative path
};

// Reads DIR/NAME (e.g. "rgb.txt"), in file order. Throws std::runtime_error
// naming the file and line for a missing file or a malformed line.
std::vector<TumEntry> read_tum_list(const std::string& dir, const std::string& name);

}  // namespace eslam
