// A frame's own bad files are a BadFrameError (dataset/bad_frame.h), which
// the SLAM runner skips, naming the file and carrying the frame's time stamp;
// a bad depth factor (the camera's) is a plain std::runtime_error, which
// stops the run. Synthetic images written with OpenCV.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "dataset/tum_sequence.h"
#include "support/temp_dir.h"

namespace eslam {
namespace {

namespace fs = std::filesystem;

class BadFrameFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir_.path() / "rgb");
    fs::create_directories(dir_.path() / "depth");
    rgb_ = dir_.file("rgb/1.5.png");
    depth_ = dir_.file("depth/1.5.png");
    ASSERT_TRUE(cv::imwrite(rgb_, cv::Mat(96, 128, CV_8UC3, cv::Scalar(10, 20, 30))));
    ASSERT_TRUE(cv::imwrite(depth_, cv::Mat(96, 128, CV_16UC1, cv::Scalar(5000))));
  }
  RgbdFrameInfo info() const { return {1.5, "1.500000", rgb_, depth_, 1.5}; }
  void overwrite(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
  }
  // The first half of a file's bytes.
  void truncate(const std::string& path) { fs::resize_file(path, fs::file_size(path) / 2); }

  // load_rgbd_frame throws BadFrameError naming `file` and saying `what`.
  void expect_bad(const std::string& file, const std::string& what) {
    try {
      load_rgbd_frame(info(), 5000);
      ADD_FAILURE() << "no error for " << file;
    } catch (const BadFrameError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(file), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
      EXPECT_EQ(e.timestamp_text(), "1.500000");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a BadFrameError: " << e.what();
    }
  }

  test::TempDir dir_{"bad_frame_files"};
  std::string rgb_, depth_;
};

TEST_F(BadFrameFiles, GoodFilesLoad) {
  const RgbdFrame f = load_rgbd_frame(info(), 5000);
  EXPECT_EQ(f.grey.width, 128);
  EXPECT_FLOAT_EQ(f.depth_m.at<float>(0, 0), 1.0f);
}

TEST_F(BadFrameFiles, MissingRgb) {
  fs::remove(rgb_);
  expect_bad(rgb_, "cannot open image");
}

TEST_F(BadFrameFiles, MissingDepth) {
  fs::remove(depth_);
  expect_bad(depth_, "cannot open depth image");
}

TEST_F(BadFrameFiles, UndecodableRgb) {
  overwrite(rgb_, "not a PNG");
  expect_bad(rgb_, "cannot decode image");
}

TEST_F(BadFrameFiles, TruncatedRgb) {
  truncate(rgb_);
  expect_bad(rgb_, "cannot decode image");
}

TEST_F(BadFrameFiles, UndecodableDepth) {
  overwrite(depth_, std::string(200, '\0'));
  expect_bad(depth_, "cannot decode depth image");
}

TEST_F(BadFrameFiles, TruncatedDepth) {
  truncate(depth_);
  expect_bad(depth_, "cannot decode depth image");
}

TEST_F(BadFrameFiles, RgbNotEightBit) {
  ASSERT_TRUE(cv::imwrite(rgb_, cv::Mat(96, 128, CV_16UC1, cv::Scalar(1))));
  expect_bad(rgb_, "not 8 bits per channel");
}

TEST_F(BadFrameFiles, DepthOfAnotherSizeThanItsRgb) {
  ASSERT_TRUE(cv::imwrite(depth_, cv::Mat(24, 32, CV_16UC1, cv::Scalar(1))));
  expect_bad(depth_, "is 32x24 but its RGB image " + rgb_ + " is 128x96");
}

TEST_F(BadFrameFiles, EightBitDepth) {
  ASSERT_TRUE(cv::imwrite(depth_, cv::Mat(96, 128, CV_8UC1, cv::Scalar(1))));
  expect_bad(depth_, "1 channel(s) of 8 bits; a TUM depth map is a 16-bit single-channel PNG");
}

// Not the frame's fault: the run must stop, so not a BadFrameError.
TEST_F(BadFrameFiles, BadDepthFactorIsNotABadFrame) {
  try {
    load_rgbd_frame(info(), 0);
    ADD_FAILURE() << "no error";
  } catch (const BadFrameError& e) {
    ADD_FAILURE() << "a BadFrameError: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("depth factor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eslam
