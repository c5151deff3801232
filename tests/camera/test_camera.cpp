// The camera (camera/camera.h): TUM presets, the YAML settings in config/
// equal to them, clear errors for a missing file or key, and undistortion as
// the exact inverse of OpenCV's distortion model (cv::projectPoints).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "camera/camera.h"
#include "dataset/tum_sequence.h"
#include "support/errors.h"
#include "support/temp_dir.h"

namespace eslam {
namespace {

namespace fs = std::filesystem;

using test::error_of;

std::string config(const std::string& name) {
  return std::string(ESLAM_SOURCE_DIR) + "/config/" + name;
}

void expect_same(const Camera& a, const Camera& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  const std::pair<const char*, double Camera::*> doubles[] = {
      {"fx", &Camera::fx}, {"fy", &Camera::fy}, {"cx", &Camera::cx}, {"cy", &Camera::cy},
      {"k1", &Camera::k1}, {"k2", &Camera::k2}, {"p1", &Camera::p1}, {"p2", &Camera::p2},
      {"k3", &Camera::k3}, {"depth_factor", &Camera::depth_factor},
      {"readout_s", &Camera::readout_s}};
  for (const auto& [name, field] : doubles) EXPECT_DOUBLE_EQ(a.*field, b.*field) << name;
}

// Each test gets a fresh folder of its own (the fixture is made per test).
class CameraFiles : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = dir_.file(name);
    fs::create_directories(fs::path(p).parent_path());
    std::ofstream(p) << text;
    return p;
  }
  test::TempDir dir_{"camera"};
};

TEST(CameraPreset, PublishedTumCalibrations) {
  const Camera fr1 = camera_preset("freiburg1");
  EXPECT_DOUBLE_EQ(fr1.fx, 517.306408);
  EXPECT_DOUBLE_EQ(fr1.cy, 255.313989);
  EXPECT_DOUBLE_EQ(fr1.k3, 1.163314);
  EXPECT_TRUE(fr1.distorted());
  EXPECT_DOUBLE_EQ(fr1.readout_s, kFreiburg1ReadoutS);
  EXPECT_GT(fr1.readout_s, 0);
  const Camera fr2 = camera_preset("freiburg2");
  EXPECT_DOUBLE_EQ(fr2.fy, 521.007327);
  EXPECT_DOUBLE_EQ(fr2.p2, -0.000105);
  const Camera fr3 = camera_preset("freiburg3");
  EXPECT_DOUBLE_EQ(fr3.fx, 535.4);
  EXPECT_DOUBLE_EQ(fr3.cx, 320.1);
  EXPECT_FALSE(fr3.distorted());
  EXPECT_DOUBLE_EQ(fr3.depth_factor, 5000);
  EXPECT_DOUBLE_EQ(fr2.readout_s, 0);
  EXPECT_DOUBLE_EQ(fr3.readout_s, 0);
  EXPECT_EQ(fr3.width, 640);
  EXPECT_EQ(fr3.height, 480);

  const cv::Mat K = fr1.K();
  ASSERT_EQ(K.type(), CV_64F);
  ASSERT_EQ(K.rows, 3);
  EXPECT_DOUBLE_EQ(K.at<double>(0, 0), fr1.fx);
  EXPECT_DOUBLE_EQ(K.at<double>(1, 2), fr1.cy);
  EXPECT_DOUBLE_EQ(K.at<double>(2, 2), 1);
  EXPECT_DOUBLE_EQ(K.at<double>(0, 1), 0);
  const cv::Mat D = fr1.distortion();
  ASSERT_EQ(D.type(), CV_64F);
  ASSERT_EQ(D.cols, 5);
  EXPECT_DOUBLE_EQ(D.at<double>(0, 2), fr1.p1);

  const std::string e = error_of([] { camera_preset("fr1"); });
  EXPECT_NE(e.find("'fr1'"), std::string::npos) << e;
  EXPECT_NE(e.find("freiburg1, freiburg2, freiburg3"), std::string::npos) << e;
}

TEST(CameraSettings, ConfigFilesEqualPresets) {
  expect_same(load_camera_settings(config("TUM1.yaml")), camera_preset("freiburg1"));
  expect_same(load_camera_settings(config("TUM2.yaml")), camera_preset("freiburg2"));
  expect_same(load_camera_settings(config("TUM3.yaml")), camera_preset("freiburg3"));
}

TEST_F(CameraFiles, SettingsOptionalKeysAndErrors) {
  const std::string body =
      "Camera.fx: 500.0\nCamera.fy: 501\nCamera.cx: 320.5\nCamera.cy: 240.5\n"
      "Camera.k1: 0.1\nCamera.k2: -0.2\nCamera.p1: 0.0\nCamera.p2: 0.0\n";
  const std::string ok = write("kinect.yaml", "%YAML:1.0\n" + body + "DepthMapFactor: 1000.0\n");
  const Camera c = load_camera_settings(ok);
  EXPECT_EQ(c.name, "kinect");
  EXPECT_DOUBLE_EQ(c.fy, 501);
  EXPECT_DOUBLE_EQ(c.k2, -0.2);
  EXPECT_DOUBLE_EQ(c.k3, 0);
  EXPECT_EQ(c.width, 640);
  EXPECT_DOUBLE_EQ(c.depth_factor, 1000);
  EXPECT_DOUBLE_EQ(c.readout_s, 0);  // absent: a global shutter

  const std::string rs =
      write("rs.yaml", "%YAML:1.0\n" + body + "DepthMapFactor: 1000.0\nCamera.readout_s: 0.03\n");
  EXPECT_DOUBLE_EQ(load_camera_settings(rs).readout_s, 0.03);
  for (const char* bad : {"-0.01", "1.5", ".nan"}) {
    const std::string pb = write("bad_readout.yaml", "%YAML:1.0\n" + body +
                                 "DepthMapFactor: 1000.0\nCamera.readout_s: " + bad + "\n");
    const std::string eb = error_of([&] { load_camera_settings(pb); });
    EXPECT_NE(eb.find("Camera.readout_s must be >= 0 and < 1 s"), std::string::npos)
        << bad << ": " << eb;
  }

  std::string no_cy = "%YAML:1.0\n" + body + "DepthMapFactor: 1000.0\n";
  no_cy.erase(no_cy.find("Camera.cy"), std::string("Camera.cy: 240.5\n").size());
  const std::string p = write("no_cy.yaml", no_cy);
  std::string e = error_of([&] { load_camera_settings(p); });
  EXPECT_NE(e.find(p), std::string::npos) << e;
  EXPECT_NE(e.find("missing key 'Camera.cy'"), std::string::npos) << e;

  const std::string p2 = write("no_factor.yaml", "%YAML:1.0\n" + body);
  e = error_of([&] { load_camera_settings(p2); });
  EXPECT_NE(e.find("missing key 'DepthMapFactor'"), std::string::npos) << e;

  const std::string p3 = write("text.yaml", "%YAML:1.0\n" + body + "DepthMapFactor: lots\n");
  e = error_of([&] { load_camera_settings(p3); });
  EXPECT_NE(e.find("'DepthMapFactor' is not a number"), std::string::npos) << e;

  const std::string missing = dir_.file("absent.yaml");
  e = error_of([&] { load_camera_settings(missing); });
  EXPECT_NE(e.find("cannot open camera settings " + missing), std::string::npos) << e;

  const std::string p4 = write("broken.yaml", "%YAML:1.0\nCamera.fx: [1, 2\n");
  e = error_of([&] { load_camera_settings(p4); });
  EXPECT_NE(e.find(p4), std::string::npos) << e;
}

// Undistorted pixels -> rays -> cv::projectPoints with the distortion -> raw
// pixels -> Camera::undistort must give back the undistorted pixels.
void expect_round_trip(const Camera& cam, double tol_px) {
  std::vector<cv::Point3d> rays;
  std::vector<cv::Point2f> truth;
  for (int v = 0; v <= 480; v += 40)
    for (int u = 0; u <= 640; u += 40) {
      truth.emplace_back(static_cast<float>(u), static_cast<float>(v));
      rays.emplace_back((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
    }
  std::vector<cv::Point2d> raw_d;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cam.K(), cam.distortion(), raw_d);
  std::vector<cv::Point2f> raw(raw_d.begin(), raw_d.end());
  const std::vector<cv::Point2f> back = cam.undistort(raw);
  ASSERT_EQ(back.size(), truth.size());
  double worst = 0, moved = 0;
  for (size_t k = 0; k < truth.size(); ++k) {
    worst = std::max(worst, static_cast<double>(cv::norm(back[k] - truth[k])));
    moved = std::max(moved, static_cast<double>(cv::norm(raw[k] - truth[k])));
  }
  EXPECT_LT(worst, tol_px) << cam.name;
  if (cam.distorted()) {
    EXPECT_GT(moved, 5.0) << cam.name << ": the distortion should matter";
  }
}

TEST(CameraUndistort, InverseOfProjectPoints) {
  expect_round_trip(camera_preset("freiburg1"), 0.01);
  expect_round_trip(camera_preset("freiburg2"), 0.01);
  expect_round_trip(camera_preset("freiburg3"), 1e-4);
  EXPECT_TRUE(camera_preset("freiburg1").undistort({}).empty());
}

// distort() is cv::projectPoints of the ray through the undistorted pixel.
TEST(CameraDistort, EqualsProjectPoints) {
  for (const char* preset : {"freiburg1", "freiburg2", "freiburg3"}) {
    const Camera cam = camera_preset(preset);
    std::vector<cv::Point3d> rays;
    std::vector<cv::Point2d> pixels;
    for (double v = -40; v <= 520; v += 56)
      for (double u = -40; u <= 680; u += 72) {
        rays.emplace_back((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
        pixels.emplace_back(u, v);
      }
    std::vector<cv::Point2d> want;
    cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cam.K(), cam.distortion(),
                      want);
    for (size_t k = 0; k < pixels.size(); ++k) {
      const cv::Point2d got = cam.distort(pixels[k].x, pixels[k].y);
      EXPECT_NEAR(got.x, want[k].x, 1e-9) << preset << " at " << pixels[k];
      EXPECT_NEAR(got.y, want[k].y, 1e-9) << preset << " at " << pixels[k];
    }
  }
}

TEST_F(CameraFiles, CameraOfSequenceFromFolderName) {
  for (const std::string name : {"rgbd_dataset_freiburg3_walk", "recording"}) {
    write(name + "/rgb.txt", "1.0 rgb/a.png\n");
    write(name + "/depth.txt", "1.0 depth/a.png\n");
  }
  expect_same(camera_for_sequence(TumSequence(dir_.file("rgbd_dataset_freiburg3_walk"))),
              camera_preset("freiburg3"));
  const std::string e =
      error_of([&] { camera_for_sequence(TumSequence(dir_.file("recording"))); });
  EXPECT_NE(e.find("--settings"), std::string::npos) << e;
}

}  // namespace
}  // namespace eslam
