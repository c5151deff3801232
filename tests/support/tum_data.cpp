#include "support/tum_data.h"

#include <fstream>
#include <sstream>

#include "io/data_root.h"

namespace eslam::test {

std::vector<std::string> rgb_frames(const std::string& sequence) {
  const std::string dir = sequence_dir(sequence);
  std::ifstream list(dir + "/rgb.txt");
  std::vector<std::string> out;
  std::string line;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string ts, file;
    if (ss >> ts >> file) out.push_back(dir + "/" + file);
  }
  return out;
}

}  // namespace eslam::test
