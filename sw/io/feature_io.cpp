#include "io/feature_io.h"

#include <cstdint>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "common/tables.h"
#include "io/data_lines.h"

namespace eslam {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Parses a whole decimal integer in [lo, hi]; false otherwise.
bool parse_int(const std::string& s, long long lo, long long hi, long long& v) {
  if (s.empty() || s.size() > 12) return false;
  size_t i = (s[0] == '-') ? 1 : 0;
  if (i == s.size()) return false;
  long long r = 0;
  for (; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    r = r * 10 + (s[i] - '0');
  }
  v = (s[0] == '-') ? -r : r;
  return v >= lo && v <= hi;
}

}  // namespace

std::string descriptor_to_hex(const Descriptor& d) {
  static const char* kDigits = "0123456789abcdef";
  std::string s;
  s.reserve(64);
  for (uint8_t b : d) {
    s += kDigits[b >> 4];
    s += kDigits[b & 15];
  }
  return s;
}

Descriptor descriptor_from_hex(const std::string& hex) {
  if (hex.size() != 64) throw std::invalid_argument("descriptor must be 64 hex digits");
  Descriptor d{};
  for (int i = 0; i < 32; ++i) {
    const int hi = hex_value(hex[2 * i]), lo = hex_value(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) throw std::invalid_argument("descriptor has a non-hex digit");
    d[i] = static_cast<uint8_t>(hi * 16 + lo);
  }
  return d;
}

void write_features(std::ostream& out, const std::vector<Feature>& features) {
  out << kFeatureHeader << "\n";
  for (const Feature& f : features)
    out << f.level << ' ' << f.x << ' ' << f.y << ' ' << f.score << ' ' << f.orientation << ' '
        << descriptor_to_hex(f.descriptor) << '\n';
}

std::vector<Feature> read_features(std::istream& in, const std::string& name) {
  std::vector<Feature> out;
  std::string line;
  int line_no = 0;
  while (next_data_line(in, line, line_no)) {
    auto fail = [&](const std::string& why) {
      throw std::runtime_error(name + ":" + std::to_string(line_no) + ": " + why +
                               " (expected: level x y score orientation descriptor)");
    };
    std::istringstream ss(line);
    std::string tok[6], extra;
    for (auto& t : tok)
      if (!(ss >> t)) fail("too few fields");
    if (ss >> extra) fail("too many fields");
    long long v[5];
    // The ranges a feature record can hold (docs/spec.md, 10).
    const long long lo[5] = {0, 0, 0, INT32_MIN, 0};
    const long long hi[5] = {tables::kPyramidLevels - 1, 65535, 65535, INT32_MAX,
                             tables::kRsbriefBins - 1};
    const char* what[5] = {"level", "x", "y", "score", "orientation"};
    for (int i = 0; i < 5; ++i)
      if (!parse_int(tok[i], lo[i], hi[i], v[i])) fail(std::string("bad ") + what[i] + " '" + tok[i] + "'");
    Feature f;
    f.level = static_cast<int>(v[0]);
    f.x = static_cast<int>(v[1]);
    f.y = static_cast<int>(v[2]);
    f.score = static_cast<int32_t>(v[3]);
    f.orientation = static_cast<int>(v[4]);
    try {
      f.descriptor = descriptor_from_hex(tok[5]);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    out.push_back(f);
  }
  if (in.bad()) throw std::runtime_error("read error in " + name);
  return out;
}

std::vector<Feature> read_features_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open feature file " + path);
  return read_features(in, path);
}

}  // namespace eslam
