// The pinhole camera of a sequence with OpenCV's radial-tangential
// distortion (k1 k2 p1 p2 k3), and the depth scale of its depth maps. Built
// from a preset (the published TUM calibrations) or an ORB-SLAM-style YAML
// settings file, at the edge; algorithms take a Camera.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace eslam {

class TumSequence;

struct Camera {
  std::string name;
  int width = 640, height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  double depth_factor = 5000;  // depth PNG value per metre
  // Rolling shutter: seconds from the exposure of the first row to that of the
  // last (0: a global shutter; slam/rolling_shutter.h).
  double readout_s = 0;

  cv::Mat K() const;           // CV_64F 3x3
  cv::Mat distortion() const;  // CV_64F 1x5: k1 k2 p1 p2 k3
  bool distorted() const;      // any coefficient non-zero
  // Distorted (raw image) pixels to undistorted pixel coordinates with the same
  // K (cv::undistortPoints with P = K, iterated to 1e-6 px). Returns the input
  // unchanged when the camera is not distorted.
  std::vector<cv::Point2f> undistort(const std::vector<cv::Point2f>& pixels) const;
  // The inverse: an undistorted pixel (a projection through K) to where the
  // raw image shows it (the Brown model of distortion()).
  cv::Point2d distort(double u, double v) const;
};

// The rolling-shutter readout of the freiburg1 preset (seconds).
inline constexpr double kFreiburg1ReadoutS = 0.017;

// "freiburg1" | "freiburg2" | "freiburg3" (TUM's published calibration, depth
// factor 5000; freiburg1 with kFreiburg1ReadoutS, the others a global shutter,
// as nothing was measured on them). Throws std::runtime_error listing the
// valid names.
Camera camera_preset(const std::string& name);

// An ORB-SLAM-style settings file read with cv::FileStorage (needs the
// "%YAML:1.0" first line): Camera.fx, Camera.fy, Camera.cx, Camera.cy,
// Camera.k1, Camera.k2, Camera.p1, Camera.p2, DepthMapFactor are required;
// Camera.k3 (0), Camera.width (640), Camera.height (480), Camera.readout_s (0)
// and Camera.name (the file name without extension) are optional. Throws
// std::runtime_error naming the file and the key for a missing file, a
// missing or non-numeric key, a non-positive focal length, size or depth
// factor, or a readout outside [0, 1) s.
Camera load_camera_settings(const std::string& yaml_path);

// The preset of seq.camera_name(). Throws std::runtime_error when the folder
// name does not tell the camera, telling the user to pass --settings.
Camera camera_for_sequence(const TumSequence& seq);

}  // namespace eslam
