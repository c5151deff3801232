#include "dataset/tum_sequence.h"

#include <filesystem>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "eval/associate.h"
#include "io/image_file.h"
#include "io/image_io.h"
#include "io/tum_list.h"

namespace eslam {

namespace fs = std::filesystem;

TumSequence::TumSequence(const std::string& dir) : dir_(dir) {
  if (!fs::is_directory(dir))
    throw std::runtime_error("TUM sequence folder " + dir +
                             " does not exist (give the folder holding rgb.txt, depth.txt)");
  const std::vector<TumEntry> rgb = read_tum_list(dir, "rgb.txt");
  const std::vector<TumEntry> depth = read_tum_list(dir, "depth.txt");
  rgb_count_ = rgb.size();
  for (const StampPair& m : associate_stamps(stamps_of(rgb), stamps_of(depth))) {
    const TumEntry& c = rgb[m.first];
    const TumEntry& d = depth[m.second];
    frames_.push_back({c.timestamp, c.timestamp_text, c.path, d.path, d.timestamp});
  }
  if (frames_.empty())
    throw std::runtime_error("TUM sequence " + dir + ": none of the " + std::to_string(rgb.size()) +
                             " RGB frames in rgb.txt has a depth frame in depth.txt within " +
                             std::to_string(kTumMaxDifference) + " s");
  const std::string gt = dir + "/groundtruth.txt";
  if (fs::exists(gt)) {
    groundtruth_ = read_trajectory(gt);
    groundtruth_path_ = gt;
  }
}

std::string TumSequence::camera_name() const {
  fs::path p = fs::absolute(dir_).lexically_normal();  // "seq/", "seq/." and "../seq" too
  if (p.filename().empty()) p = p.parent_path();
  const std::string name = p.filename().string();
  const std::string prefix = "rgbd_dataset_freiburg";
  if (name.compare(0, prefix.size(), prefix) != 0 || name.size() <= prefix.size()) return "";
  const char n = name[prefix.size()];
  if (n < '1' || n > '3') return "";
  if (name.size() > prefix.size() + 1 && name[prefix.size() + 1] != '_') return "";
  return "freiburg" + std::string(1, n);
}

RgbdFrame load_rgbd_frame(const RgbdFrameInfo& info, double depth_factor) {
  if (!(depth_factor > 0))
    throw std::runtime_error("depth factor must be > 0 (TUM: 5000 per metre), got " +
                             std::to_string(depth_factor));
  // Everything below is about this frame's two files.
  const auto bad = [&](const std::string& message) {
    return BadFrameError(message, info.timestamp_text);
  };
  RgbdFrame f;
  f.timestamp = info.timestamp;
  f.timestamp_text = info.timestamp_text;
  try {
    f.grey = load_grey_image(info.rgb_path);
  } catch (const std::runtime_error& e) {  // names the file: missing, corrupt, wrong kind
    throw bad(e.what());
  }
  if (!fs::exists(info.depth_path))
    throw bad("cannot open depth image " + info.depth_path + ": no such file");
  cv::Mat raw;
  try {
    raw = read_image_file(info.depth_path);
  } catch (const std::runtime_error& e) {  // there but unreadable
    throw bad(e.what());
  }
  if (raw.empty())
    throw bad("cannot decode depth image " + info.depth_path +
              ": the file is corrupt or not in a format OpenCV reads");
  if (raw.type() != CV_16UC1)
    throw bad("depth image " + info.depth_path + " has " + std::to_string(raw.channels()) +
              " channel(s) of " + std::to_string(8 * raw.elemSize1()) +
              " bits; a TUM depth map is a 16-bit single-channel PNG");
  if (raw.cols != f.grey.width || raw.rows != f.grey.height)
    throw bad("depth image " + info.depth_path + " is " + std::to_string(raw.cols) + "x" +
              std::to_string(raw.rows) + " but its RGB image " + info.rgb_path + " is " +
              std::to_string(f.grey.width) + "x" + std::to_string(f.grey.height) +
              "; they must be the same size");
  raw.convertTo(f.depth_m, CV_32F, 1.0 / depth_factor);
  return f;
}

}  // namespace eslam
