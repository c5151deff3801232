#include "fuzz/entries.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "camera/camera.h"
#include "common/tables.h"
#include "dataset/tum_sequence.h"
#include "eval/trajectory.h"
#include "io/feature_io.h"
#include "io/records.h"
#include "io/tum_list.h"

namespace eslam::fuzz {
namespace {

namespace fs = std::filesystem;

// A property every accepted input must have; a violation aborts, which
// libFuzzer and the regression test both see as a crash.
void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

// The parsers under test read files: each target writes its input into its own
// folder of one per-process temporary folder, removed at exit.
class Scratch {
 public:
  Scratch() : root_(fs::temp_directory_path() / ("eslam-fuzz-" + std::to_string(::getpid()))) {}
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  fs::path dir(const char* target) const {
    const fs::path d = root_ / target;
    fs::create_directories(d);
    return d;
  }

 private:
  fs::path root_;
};

fs::path scratch_dir(const char* target) {
  static const Scratch scratch;
  return scratch.dir(target);
}

void write_file(const fs::path& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  require(static_cast<bool>(out), "the scratch file could not be written");
}

bool near(double a, double b) { return std::abs(a - b) <= 1e-8 * std::max(1.0, std::abs(a)); }

}  // namespace

void tum_list(const uint8_t* data, size_t size) {
  const fs::path dir = scratch_dir("tum_list");
  write_file(dir / "rgb.txt", data, size);
  try {
    for (const TumEntry& e : read_tum_list(dir.string(), "rgb.txt"))
      require(std::isfinite(e.timestamp) && !e.timestamp_text.empty(),
              "an accepted entry is valid");
  } catch (const std::runtime_error&) {
  }
}

void trajectory(const uint8_t* data, size_t size) {
  const fs::path dir = scratch_dir("trajectory");
  const std::string path = (dir / "groundtruth.txt").string();
  write_file(path, data, size);
  std::vector<StampedPose> poses;
  try {
    poses = read_trajectory(path);
  } catch (const std::runtime_error&) {
    return;
  }
  const std::string copy = (dir / "written.txt").string();
  write_trajectory(copy, poses);
  std::vector<StampedPose> again;
  try {
    again = read_trajectory(copy);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    require(false, "read_trajectory reads what write_trajectory wrote");
  }
  require(again.size() == poses.size(), "the written trajectory has every pose");
  for (size_t i = 0; i < poses.size(); ++i) {
    const StampedPose &a = poses[i], &b = again[i];
    require(a.timestamp_text == b.timestamp_text && a.timestamp == b.timestamp,
            "the time stamp is written unchanged");
    for (int k = 0; k < 3; ++k) require(near(a.t[k], b.t[k]), "the translation round-trips");
    require(near(a.q.x(), b.q.x()) && near(a.q.y(), b.q.y()) && near(a.q.z(), b.q.z()) &&
                near(a.q.w(), b.q.w()),
            "the quaternion round-trips");
  }
}

void tum_sequence(const uint8_t* data, size_t size) {
  const fs::path dir = scratch_dir("tum_sequence");
  const char* names[3] = {"rgb.txt", "depth.txt", "groundtruth.txt"};
  const uint8_t* end = data + size;
  const uint8_t* part = data;
  for (int i = 0; i < 3; ++i) {
    std::error_code ignored;
    fs::remove(dir / names[i], ignored);
    if (part == nullptr) continue;
    const uint8_t* stop = i < 2 ? std::find(part, end, uint8_t{0}) : end;
    write_file(dir / names[i], part, static_cast<size_t>(stop - part));
    part = stop == end ? nullptr : stop + 1;
  }
  try {
    const TumSequence seq(dir.string());
    require(!seq.frames().empty() && seq.frames().size() <= seq.rgb_count(),
            "an accepted sequence has frames, at most one per RGB image");
    for (const RgbdFrameInfo& f : seq.frames())
      require(std::abs(f.timestamp - f.depth_timestamp) <= 0.02 + 1e-9,
              "associated frames are within 0.02 s");
    seq.camera_name();
  } catch (const std::runtime_error&) {
  }
}

void camera_settings(const uint8_t* data, size_t size) {
  const fs::path path = scratch_dir("camera_settings") / "settings.yaml";
  write_file(path, data, size);
  try {
    const Camera c = load_camera_settings(path.string());
    require(c.fx > 0 && c.fy > 0 && c.width > 0 && c.height > 0 && c.depth_factor > 0,
            "accepted settings pass the documented checks");
  } catch (const std::runtime_error&) {
  }
}

void feature_text(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<Feature> features;
  try {
    features = read_features(in, "fuzz");
  } catch (const std::runtime_error&) {
    return;
  }
  std::stringstream copy;
  write_features(copy, features);
  std::vector<Feature> again;
  try {
    again = read_features(copy, "written");
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    require(false, "read_features reads what write_features wrote");
  }
  require(again == features, "features round-trip through write_features");
}

void records(const uint8_t* data, size_t size) {
  const size_t half = size / 2;
  for (size_t at = 0; at + tables::kFeatureRecordBytes <= half; at += tables::kFeatureRecordBytes) {
    FeatureRecord r;
    std::copy(data + at, data + at + r.size(), r.begin());
    try {
      require(pack_feature(unpack_feature(r)) == r, "an accepted feature record packs back");
    } catch (const std::runtime_error&) {
    }
  }
  for (size_t at = half; at + tables::kMatchRecordBytes <= size; at += tables::kMatchRecordBytes) {
    MatchRecord r;
    std::copy(data + at, data + at + r.size(), r.begin());
    try {
      require(pack_match(unpack_match(r)) == r, "a match record packs back");
    } catch (const std::runtime_error&) {
    }
  }
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"tum_list", tum_list},         {"trajectory", trajectory},
      {"tum_sequence", tum_sequence}, {"camera_settings", camera_settings},
      {"feature_text", feature_text}, {"records", records},
  };
  return all;
}

}  // namespace eslam::fuzz
