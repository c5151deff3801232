#include "synth/writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <vector>

#include "synth/renderer.h"
#include "synth/scene.h"
#include "synth/trajectory.h"

namespace eslam::synth {
namespace {

constexpr double kDepthFactor = 5000;

std::ofstream open_text(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path + ": check the folder is writable");
  return out;
}

void close_text(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw std::runtime_error("write failed: " + path + " (disk full?)");
}

void write_png(const std::string& path, const cv::Mat& image) {
  // Level 1: fast and deterministic (zlib output depends only on input and level).
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 1};
  bool ok = false;
  try {
    ok = cv::imwrite(path, image, params);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + path + ": check the folder is writable");
}

void make_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot create folder " + dir + ": " + ec.message());
}

std::string format(const char* fmt, double a, double b, double c, double d, double e, double f,
                   double g) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d, e, f, g);
  return buf;
}

void write_settings(const std::string& path, const Intrinsics& cam) {
  std::ofstream out = open_text(path);
  char buf[128];
  out << "%YAML:1.0\n"
         "# The camera of the synthetic sequence written by 'eslam synth': TUM\n"
         "# freiburg1's pinhole intrinsics, no distortion (the images are rendered\n"
         "# through an ideal pinhole). ORB-SLAM-style keys, read by\n"
         "# eslam::load_camera_settings (sw/camera/camera.h).\n"
         "\n"
         "Camera.name: \"synthetic\"\n\n";
  std::snprintf(buf, sizeof buf, "Camera.fx: %.6f\nCamera.fy: %.6f\n", cam.fx, cam.fy);
  out << buf;
  std::snprintf(buf, sizeof buf, "Camera.cx: %.6f\nCamera.cy: %.6f\n\n", cam.cx, cam.cy);
  out << buf;
  out << "Camera.k1: 0.0\nCamera.k2: 0.0\nCamera.p1: 0.0\nCamera.p2: 0.0\nCamera.k3: 0.0\n\n"
      << "Camera.width: " << cam.width << "\nCamera.height: " << cam.height << "\n\n"
      << "# Depth PNG value per metre.\nDepthMapFactor: 5000.0\n";
  close_text(out, path);
}

}  // namespace

std::string frame_stamp(int k, double fps) {
  const auto micros = static_cast<long long>(std::llround(k * 1e6 / fps));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%lld.%06lld", 1000000000LL + micros / 1000000, micros % 1000000);
  return buf;
}

SequenceSummary write_sequence(const std::string& dir, const SequenceOptions& options) {
  if (options.frames < 1 || !(options.fps > 0))
    throw std::runtime_error("synth: frames must be >= 1 and fps > 0");
  make_dir(dir + "/rgb");
  make_dir(dir + "/depth");
  const Scene scene = make_room_scene(options.seed);
  TrajectoryOptions traj;
  traj.frames = options.frames;
  traj.fps = options.fps;
  const std::vector<Eigen::Isometry3d> poses = hand_held_trajectory(scene, options.seed, traj);
  const Intrinsics camera = freiburg1_intrinsics();
  const std::string source = "# file: 'eslam synth --seed " + std::to_string(options.seed) +
                             " --frames " + std::to_string(options.frames) + "'\n";

  std::ofstream rgb_list = open_text(dir + "/rgb.txt");
  std::ofstream depth_list = open_text(dir + "/depth.txt");
  std::ofstream gt = open_text(dir + "/groundtruth.txt");
  std::ofstream assoc = open_text(dir + "/associations.txt");
  rgb_list << "# color images\n" << source << "# timestamp filename\n";
  depth_list << "# depth maps\n" << source << "# timestamp filename\n";
  gt << "# ground truth trajectory\n" << source << "# timestamp tx ty tz qx qy qz qw\n";

  SequenceSummary summary;
  summary.frames = options.frames;
  summary.boxes = static_cast<int>(scene.boxes.size());
  std::vector<uint32_t> depth_histogram(65536, 0);  // of the PNG values
  cv::Mat rgb(camera.height, camera.width, CV_8UC3), depth(camera.height, camera.width, CV_16UC1);
  for (int k = 0; k < options.frames; ++k) {
    const std::string stamp = frame_stamp(k, options.fps);
    const Eigen::Isometry3d& T_w_c = poses[static_cast<size_t>(k)];
    const View view = render_view(scene, camera, T_w_c);
    for (int y = 0; y < camera.height; ++y) {
      for (int x = 0; x < camera.width; ++x) {
        const uint8_t g = view.grey.at(x, y);
        rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(g, g, g);
        const double value = std::round(view.depth_at(x, y) * kDepthFactor);
        const auto d = static_cast<uint16_t>(std::clamp(value, 0.0, 65535.0));
        depth.at<uint16_t>(y, x) = d;
        if (d != 0) ++depth_histogram[d];
      }
    }
    const std::string rgb_name = "rgb/" + stamp + ".png", depth_name = "depth/" + stamp + ".png";
    write_png(dir + "/" + rgb_name, rgb);
    write_png(dir + "/" + depth_name, depth);
    rgb_list << stamp << ' ' << rgb_name << '\n';
    depth_list << stamp << ' ' << depth_name << '\n';
    assoc << stamp << ' ' << rgb_name << ' ' << stamp << ' ' << depth_name << '\n';
    Eigen::Quaterniond q(T_w_c.linear());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign per rotation: stable output
    const Eigen::Vector3d& t = T_w_c.translation();
    gt << stamp
       << format(" %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", t.x(), t.y(), t.z(), q.x(), q.y(), q.z(),
                 q.w());
    if (k > 0)
      summary.path_length_m += (t - poses[static_cast<size_t>(k - 1)].translation()).norm();
  }
  close_text(rgb_list, dir + "/rgb.txt");
  close_text(depth_list, dir + "/depth.txt");
  close_text(gt, dir + "/groundtruth.txt");
  close_text(assoc, dir + "/associations.txt");
  write_settings(dir + "/settings.yaml", camera);

  uint64_t total = 0;
  for (const uint32_t n : depth_histogram) total += n;
  uint64_t seen = 0;
  for (size_t d = 1; d < depth_histogram.size(); ++d) {
    if (depth_histogram[d] == 0) continue;
    if (summary.min_depth_m == 0) summary.min_depth_m = d / kDepthFactor;
    if (seen < total / 2 && seen + depth_histogram[d] >= total / 2)
      summary.median_depth_m = d / kDepthFactor;
    seen += depth_histogram[d];
    summary.max_depth_m = d / kDepthFactor;
  }
  return summary;
}

}  // namespace eslam::synth
