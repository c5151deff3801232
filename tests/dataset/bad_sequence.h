// A TUM sequence with bad frames for the tests of skipping them (slam/runner.h,
// `eslam run`): the first frames of a real sequence, in a folder of the test's
// own, the good frames' PNGs as symbolic links to the real ones (nothing is
// copied), each bad frame's file written bad from its real one with OpenCV.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "dataset/tum_sequence.h"

namespace eslam::test {

enum class BadKind {
  kMissingRgb,     // listed in rgb.txt, no file
  kMissingDepth,   // listed in depth.txt, no file
  kGarbageRgb,     // not a PNG at all
  kTruncatedRgb,   // the real PNG's first half
  kGarbageDepth,   // not a PNG at all
  kTruncatedDepth, // the real PNG's first half
  kRgbSize,        // RGB and depth both 320x240 (the camera: 640x480)
  kRgbSizeOnly,    // RGB 320x240, its depth 640x480
  kDepthSize,      // depth 320x240, its RGB 640x480
  kDepth8Bit,      // depth as an 8-bit PNG
};

// Every kind, for tests that try them all.
inline const std::vector<BadKind> kAllBadKinds = {
    BadKind::kMissingRgb,    BadKind::kMissingDepth,    BadKind::kGarbageRgb,
    BadKind::kTruncatedRgb,  BadKind::kGarbageDepth,    BadKind::kTruncatedDepth,
    BadKind::kRgbSize,       BadKind::kRgbSizeOnly,     BadKind::kDepthSize,
    BadKind::kDepth8Bit};

struct BadSequence {
  std::string dir;
  std::vector<std::string> stamps;  // per frame written: its RGB time stamp text
  // Per frame written: the file a bad frame's message must name ("" for good ones).
  std::vector<std::string> bad_file;
};

namespace bad_sequence_detail {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("bad_sequence: cannot read " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void put(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) throw std::runtime_error("bad_sequence: cannot write " + path);
}

inline void write_png(const std::string& path, const cv::Mat& m) {
  if (!cv::imwrite(path, m)) throw std::runtime_error("bad_sequence: cannot write " + path);
}

inline cv::Mat read(const std::string& path) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty()) throw std::runtime_error("bad_sequence: cannot decode " + path);
  return m;
}

inline cv::Mat half(const cv::Mat& m) {
  cv::Mat out;
  cv::resize(m, out, cv::Size(m.cols / 2, m.rows / 2), 0, 0, cv::INTER_NEAREST);
  return out;
}

// A file's bytes cut in the middle: a PNG without its end.
inline std::string first_half(const std::string& bytes) { return bytes.substr(0, bytes.size() / 2); }

// How one of a frame's two files is written.
enum class FileIs {
  kLink,       // a symbolic link to the real file: good
  kMissing,    // not written
  kGarbage,    // `garbage`, not a PNG at all
  kTruncated,  // the real PNG's first half
  kHalfSize,   // the real image at half the width and height
  kEightBit,   // the real image as an 8-bit PNG
};

// A frame's RGB and depth file: good, or as a bad kind has them.
struct BadFiles {
  FileIs rgb = FileIs::kLink, depth = FileIs::kLink;
};

inline BadFiles bad_files(BadKind kind) {
  switch (kind) {
    case BadKind::kMissingRgb: return {FileIs::kMissing, FileIs::kLink};
    case BadKind::kMissingDepth: return {FileIs::kLink, FileIs::kMissing};
    case BadKind::kGarbageRgb: return {FileIs::kGarbage, FileIs::kLink};
    case BadKind::kTruncatedRgb: return {FileIs::kTruncated, FileIs::kLink};
    case BadKind::kGarbageDepth: return {FileIs::kLink, FileIs::kGarbage};
    case BadKind::kTruncatedDepth: return {FileIs::kLink, FileIs::kTruncated};
    case BadKind::kRgbSize: return {FileIs::kHalfSize, FileIs::kHalfSize};
    case BadKind::kRgbSizeOnly: return {FileIs::kHalfSize, FileIs::kLink};
    case BadKind::kDepthSize: return {FileIs::kLink, FileIs::kHalfSize};
    case BadKind::kDepth8Bit: return {FileIs::kLink, FileIs::kEightBit};
  }
  throw std::runtime_error("bad_sequence: unknown BadKind");
}

// `path` written as `is` says from the real file at `real`.
inline void write_file(FileIs is, const std::string& path, const std::string& real,
                       const std::string& garbage) {
  switch (is) {
    case FileIs::kLink:
      std::filesystem::create_symlink(std::filesystem::absolute(real), path);
      break;
    case FileIs::kMissing: break;
    case FileIs::kGarbage: put(path, garbage); break;
    case FileIs::kTruncated: put(path, first_half(slurp(real))); break;
    case FileIs::kHalfSize: write_png(path, half(read(real))); break;
    case FileIs::kEightBit: {
      cv::Mat eight;
      read(real).convertTo(eight, CV_8U, 1.0 / 256);
      write_png(path, eight);
      break;
    }
  }
}

}  // namespace bad_sequence_detail

// Frames 0 .. n - 1 of `real` written to `dir` (created; named like the real
// folder by the caller so that the camera preset is found) with rgb.txt and
// depth.txt listing exactly those pairs, frame k made bad as `bad` says, and
// the frames in `omit` left out of the lists altogether.
inline BadSequence write_bad_sequence(const TumSequence& real, const std::string& dir, size_t n,
                                      const std::map<size_t, BadKind>& bad,
                                      const std::set<size_t>& omit = {}) {
  namespace fs = std::filesystem;
  namespace d = bad_sequence_detail;
  if (n > real.frames().size()) throw std::runtime_error("bad_sequence: too few frames");
  fs::create_directories(fs::path(dir) / "rgb");
  fs::create_directories(fs::path(dir) / "depth");
  std::ofstream rgb_list(dir + "/rgb.txt"), depth_list(dir + "/depth.txt");
  rgb_list << "# color images\n# file: 'bad_sequence'\n# timestamp filename\n";
  depth_list << "# depth maps\n# file: 'bad_sequence'\n# timestamp filename\n";
  BadSequence out;
  out.dir = dir;
  for (size_t k = 0; k < n; ++k) {
    if (omit.count(k)) continue;
    const RgbdFrameInfo& f = real.frames()[k];
    char depth_stamp[64];
    std::snprintf(depth_stamp, sizeof depth_stamp, "%.6f", f.depth_timestamp);
    const std::string rgb_name = "rgb/" + f.timestamp_text + ".png";
    const std::string depth_name = "depth/" + std::string(depth_stamp) + ".png";
    const std::string rgb = dir + "/" + rgb_name, depth = dir + "/" + depth_name;
    rgb_list << f.timestamp_text << ' ' << rgb_name << '\n';
    depth_list << depth_stamp << ' ' << depth_name << '\n';
    out.stamps.push_back(f.timestamp_text);
    const auto it = bad.find(k);
    const d::BadFiles how = it != bad.end() ? d::bad_files(it->second) : d::BadFiles{};
    d::write_file(how.rgb, rgb, f.rgb_path, "this is not a PNG file\n");
    d::write_file(how.depth, depth, f.depth_path, std::string(1000, '\x42'));
    // The message names the RGB file when it is bad (with its depth too), else the depth.
    out.bad_file.push_back(how.rgb != d::FileIs::kLink     ? rgb
                           : how.depth != d::FileIs::kLink ? depth
                                                           : "");
  }
  if (!rgb_list || !depth_list) throw std::runtime_error("bad_sequence: cannot write the lists");
  return out;
}

}  // namespace eslam::test
