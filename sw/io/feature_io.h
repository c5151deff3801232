// Feature files as `eslam extract` writes them: one `#` header line naming the
// columns, then one feature per line
//   level x y score orientation descriptor
// (descriptor: 64 hex digits, byte 0 first, two digits per byte).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "feature/feature.h"

namespace eslam {

inline constexpr const char* kFeatureHeader = "# level x y score orientation descriptor";

std::string descriptor_to_hex(const Descriptor& d);
// Throws std::invalid_argument unless `hex` is exactly 64 hex digits.
Descriptor descriptor_from_hex(const std::string& hex);

void write_features(std::ostream& out, const std::vector<Feature>& features);

// `name` is used in error messages ("FILE:LINE: ..."). Lines that start with
// '#' and blank lines are skipped.
std::vector<Feature> read_features(std::istream& in, const std::string& name);
std::vector<Feature> read_features_file(const std::string& path);

}  // namespace eslam
