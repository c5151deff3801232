#include "camera/camera.h"

#include <filesystem>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <stdexcept>

#include "dataset/tum_sequence.h"

namespace eslam {
namespace {

Camera make_camera(const std::string& name, double fx, double fy, double cx, double cy, double k1,
                   double k2, double p1, double p2, double k3) {
  Camera c;
  c.name = name;
  c.fx = fx;
  c.fy = fy;
  c.cx = cx;
  c.cy = cy;
  c.k1 = k1;
  c.k2 = k2;
  c.p1 = p1;
  c.p2 = p2;
  c.k3 = k3;
  return c;
}

// The top-level entry `key`. cv::FileStorage asserts (cv::Exception) when the
// top level is not a map, e.g. a YAML sequence (found by fuzz/camera_settings).
cv::FileNode lookup(const cv::FileStorage& fs, const std::string& path, const std::string& key) {
  try {
    return fs[key];
  } catch (const cv::Exception& e) {
    throw std::runtime_error(
        "camera settings " + path + ": cannot look up key '" + key +
        "', the top level must be a map of keys (see config/TUM1.yaml): " + e.what());
  }
}

// A numeric entry of the settings file; `fallback` null means required.
double read_number(const cv::FileStorage& fs, const std::string& path, const std::string& key,
                   const double* fallback) {
  const cv::FileNode node = lookup(fs, path, key);
  if (node.empty() || node.isNone()) {
    if (fallback != nullptr) return *fallback;
    throw std::runtime_error("camera settings " + path + ": missing key '" + key +
                             "' (see config/TUM1.yaml for the expected keys)");
  }
  if (!node.isReal() && !node.isInt())
    throw std::runtime_error("camera settings " + path + ": key '" + key + "' is not a number");
  return static_cast<double>(node);
}

}  // namespace

cv::Mat Camera::K() const { return (cv::Mat_<double>(3, 3) << fx, 0, cx, 0, fy, cy, 0, 0, 1); }

cv::Mat Camera::distortion() const { return (cv::Mat_<double>(1, 5) << k1, k2, p1, p2, k3); }

bool Camera::distorted() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0; }

std::vector<cv::Point2f> Camera::undistort(const std::vector<cv::Point2f>& pixels) const {
  if (!distorted() || pixels.empty()) return pixels;
  std::vector<cv::Point2f> out;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-6);
  cv::undistortPoints(pixels, out, K(), distortion(), cv::noArray(), K(), criteria);
  return out;
}

cv::Point2d Camera::distort(double u, double v) const {
  const double x = (u - cx) / fx, y = (v - cy) / fy;
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  return {xd * fx + cx, yd * fy + cy};
}

Camera camera_preset(const std::string& name) {
  // TUM RGB-D's published calibration of each Kinect (Sturm et al., IROS 2012;
  // the dataset's "file formats" page), as in ORB-SLAM's TUM1/TUM2/TUM3.yaml.
  if (name == "freiburg1") {
    Camera c = make_camera(name, 517.306408, 516.469215, 318.643040, 255.313989, 0.262383,
                           -0.953104, -0.005358, 0.002628, 1.163314);
    // Not in TUM's calibration: the rolling shutter's readout, estimated on
    // fr1/rpy (docs/accuracy.md: ATE against readouts of 0 to 25 ms).
    c.readout_s = kFreiburg1ReadoutS;
    return c;
  }
  if (name == "freiburg2")
    return make_camera(name, 520.908620, 521.007327, 325.141442, 249.701764, 0.231222, -0.784899,
                       -0.003257, -0.000105, 0.917205);
  if (name == "freiburg3")  // the fr3 images are already undistorted
    return make_camera(name, 535.4, 539.2, 320.1, 247.6, 0, 0, 0, 0, 0);
  throw std::runtime_error("unknown camera preset '" + name +
                           "'; valid names: freiburg1, freiburg2, freiburg3");
}

Camera load_camera_settings(const std::string& yaml_path) {
  if (!std::filesystem::is_regular_file(yaml_path))
    throw std::runtime_error("cannot open camera settings " + yaml_path + ": no such file");
  cv::FileStorage fs;
  try {
    fs.open(yaml_path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot parse camera settings " + yaml_path + ": " + e.what() +
                             " (the file must start with '%YAML:1.0')");
  }
  if (!fs.isOpened())
    throw std::runtime_error("cannot parse camera settings " + yaml_path +
                             " (the file must start with '%YAML:1.0')");
  const double zero = 0, width = 640, height = 480;
  Camera c;
  c.fx = read_number(fs, yaml_path, "Camera.fx", nullptr);
  c.fy = read_number(fs, yaml_path, "Camera.fy", nullptr);
  c.cx = read_number(fs, yaml_path, "Camera.cx", nullptr);
  c.cy = read_number(fs, yaml_path, "Camera.cy", nullptr);
  c.k1 = read_number(fs, yaml_path, "Camera.k1", nullptr);
  c.k2 = read_number(fs, yaml_path, "Camera.k2", nullptr);
  c.p1 = read_number(fs, yaml_path, "Camera.p1", nullptr);
  c.p2 = read_number(fs, yaml_path, "Camera.p2", nullptr);
  c.k3 = read_number(fs, yaml_path, "Camera.k3", &zero);
  // Range-checked before the conversion: a double outside int's range (1e30)
  // does not convert (undefined behaviour, UBSan; docs/reliability.md).
  const double w = read_number(fs, yaml_path, "Camera.width", &width);
  const double h = read_number(fs, yaml_path, "Camera.height", &height);
  const double max_size = std::numeric_limits<int>::max();
  c.width = w >= 1 && w <= max_size ? static_cast<int>(w) : 0;
  c.height = h >= 1 && h <= max_size ? static_cast<int>(h) : 0;
  c.depth_factor = read_number(fs, yaml_path, "DepthMapFactor", nullptr);
  c.readout_s = read_number(fs, yaml_path, "Camera.readout_s", &zero);
  const cv::FileNode name = lookup(fs, yaml_path, "Camera.name");
  c.name = name.isString() ? static_cast<std::string>(name)
                           : std::filesystem::path(yaml_path).stem().string();
  if (!(c.fx > 0) || !(c.fy > 0))
    throw std::runtime_error("camera settings " + yaml_path +
                             ": Camera.fx and Camera.fy must be > 0");
  if (c.width <= 0 || c.height <= 0)
    throw std::runtime_error("camera settings " + yaml_path +
                             ": Camera.width and Camera.height must be > 0 (and fit an int)");
  if (!(c.readout_s >= 0 && c.readout_s < 1))
    throw std::runtime_error("camera settings " + yaml_path +
                             ": Camera.readout_s must be >= 0 and < 1 s (the rolling shutter's "
                             "time from the first row to the last; 0 for a global shutter)");
  if (!(c.depth_factor > 0))
    throw std::runtime_error("camera settings " + yaml_path +
                             ": DepthMapFactor must be > 0 (TUM: 5000)");
  return c;
}

Camera camera_for_sequence(const TumSequence& seq) {
  const std::string name = seq.camera_name();
  if (name.empty())
    throw std::runtime_error("cannot tell the camera of " + seq.dir() +
                             " from its folder name (not rgbd_dataset_freiburgN_...); pass "
                             "--settings FILE.yaml (e.g. config/TUM1.yaml)");
  return camera_preset(name);
}

}  // namespace eslam
