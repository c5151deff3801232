// Where the TUM RGB-D data lives: $ESLAM_DATA, else ../shared/data/tum beside
// the source tree. The data is never copied into the repository.
#pragma once

#include <string>

namespace eslam {

std::string data_root();
// data_root() + "/" + sequence, e.g. "rgbd_dataset_freiburg1_rpy".
std::string sequence_dir(const std::string& sequence);
// True when $CI is set to anything but "", "false", "0", "no" or "off" (any
// case): missing data is then an error, not a skip.
bool running_under_ci();

}  // namespace eslam
