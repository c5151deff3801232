// Loading frames (io/image_io.h): PNGs written here with OpenCV, loaded back
// as grey exactly as cvtColor(BGR2GRAY) gives; bad files and sizes rejected
// with the path (or the size) in the message.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/image_file.h"
#include "io/image_io.h"
#include "support/temp_dir.h"

namespace eslam {
namespace {

class ImageIo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = std::make_unique<test::TempDir>("image_io"); }
  static void TearDownTestSuite() { dir_.reset(); }

  static std::string path(const std::string& name) { return dir_->file(name); }

  static std::string write_png(const std::string& name, const cv::Mat& m) {
    const std::string p = path(name);
    EXPECT_TRUE(cv::imwrite(p, m)) << p;
    return p;
  }

  static std::string write_bytes(const std::string& name, const std::string& bytes) {
    return dir_->write(name, bytes);
  }

  static std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

  static cv::Mat noise(int w, int h, int type, uint64_t seed) {
    cv::Mat m(h, w, type);
    cv::RNG rng(seed);
    rng.fill(m, cv::RNG::UNIFORM, 0, type == CV_16UC1 ? 65536 : 256);
    return m;
  }

  // The message of the runtime_error load_grey_image throws ("" when none).
  static std::string error_of(const std::string& p) {
    try {
      load_grey_image(p);
    } catch (const std::runtime_error& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("WRONG EXCEPTION TYPE: ") + e.what();
    }
    return "";
  }

  // For each size WxH: noise of `type` from `seed` written as PREFIXWxH.png is
  // refused with a message naming the size and the path (stops at the first
  // size accepted).
  static void expect_sizes_rejected(const std::string& prefix,
                                    const std::vector<std::pair<int, int>>& sizes, int type,
                                    uint64_t seed) {
    for (const auto& [w, h] : sizes) {
      const std::string name = std::to_string(w) + "x" + std::to_string(h);
      const std::string p = write_png(prefix + name + ".png", noise(w, h, type, seed));
      const std::string msg = error_of(p);
      ASSERT_FALSE(msg.empty()) << name << " accepted";
      EXPECT_NE(msg.find(name), std::string::npos) << msg;
      EXPECT_NE(msg.find(p), std::string::npos) << msg;
    }
  }

  // The file at `p` is refused with a runtime_error naming it.
  static void expect_rejected_with_path(const std::string& p, const char* accepted = "") {
    const std::string msg = error_of(p);
    ASSERT_FALSE(msg.empty()) << accepted;
    EXPECT_EQ(msg.find("WRONG EXCEPTION TYPE"), std::string::npos) << msg;
    EXPECT_NE(msg.find(p), std::string::npos) << msg;
  }

  static void expect_equal(const GreyImage& img, const cv::Mat& grey) {
    ASSERT_EQ(grey.type(), CV_8UC1);
    ASSERT_EQ(img.width, grey.cols);
    ASSERT_EQ(img.height, grey.rows);
    ASSERT_EQ(img.pixels.size(), static_cast<size_t>(grey.cols) * grey.rows);
    int wrong = 0;
    for (int y = 0; y < grey.rows; ++y)
      for (int x = 0; x < grey.cols; ++x)
        if (img.at(x, y) != grey.at<uint8_t>(y, x) && wrong++ < 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y << "): " << int{img.at(x, y)} << " vs "
                        << int{grey.at<uint8_t>(y, x)};
    EXPECT_EQ(wrong, 0);
  }

  // `m` written as `name` loads as the grey image cv::cvtColor(m, code) gives.
  static void expect_loads_as_converted(const std::string& name, const cv::Mat& m, int code) {
    cv::Mat want;
    cv::cvtColor(m, want, code);
    expect_equal(load_grey_image(write_png(name, m)), want);
  }

  static std::unique_ptr<test::TempDir> dir_;
};

std::unique_ptr<test::TempDir> ImageIo::dir_;

TEST_F(ImageIo, GreyPngLoadsUnchanged) {
  const cv::Mat m = noise(97, 71, CV_8UC1, 1);
  const GreyImage img = load_grey_image(write_png("grey.png", m));
  expect_equal(img, m);
}

TEST_F(ImageIo, BgrPngLoadsAsCvtColorBgr2Gray) {
  expect_loads_as_converted("bgr.png", noise(123, 65, CV_8UC3, 2), cv::COLOR_BGR2GRAY);
  // Channel order matters: a pure blue and a pure red image differ.
  cv::Mat blue(64, 64, CV_8UC3, cv::Scalar(255, 0, 0)), red(64, 64, CV_8UC3, cv::Scalar(0, 0, 255));
  const GreyImage b = load_grey_image(write_png("blue.png", blue));
  const GreyImage r = load_grey_image(write_png("red.png", red));
  EXPECT_EQ(b.at(0, 0), 29);  // 0.114 * 255
  EXPECT_EQ(r.at(0, 0), 76);  // 0.299 * 255
}

TEST_F(ImageIo, BgraPngLoads) {
  expect_loads_as_converted("bgra.png", noise(80, 90, CV_8UC4, 3), cv::COLOR_BGRA2GRAY);
}

TEST_F(ImageIo, SixteenBitPngRejected) {
  const std::string p = write_png("depth16.png", noise(640, 480, CV_16UC1, 4));
  ASSERT_EQ(cv::imread(p, cv::IMREAD_UNCHANGED).depth(), CV_16U);
  const std::string msg = error_of(p);
  ASSERT_FALSE(msg.empty()) << "16-bit PNG accepted";
  EXPECT_NE(msg.find("8 bits"), std::string::npos) << msg;
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
}

TEST_F(ImageIo, MissingFileRejectedWithPath) {
  expect_rejected_with_path(path("does_not_exist.png"));
}

TEST_F(ImageIo, EmptyFileRejectedWithPath) {
  expect_rejected_with_path(write_bytes("empty.png", ""));
}

TEST_F(ImageIo, GarbageFileRejectedWithPath) {
  std::string bytes;
  for (int i = 0; i < 4096; ++i) bytes += static_cast<char>((i * 131 + 7) & 0xFF);
  expect_rejected_with_path(write_bytes("garbage.png", bytes));
}

TEST_F(ImageIo, TruncatedPngRejectedWithPath) {
  const std::string good = write_png("full.png", noise(200, 150, CV_8UC1, 5));
  const std::string bytes = slurp(good);
  ASSERT_GT(bytes.size(), 1000u);
  // Signature and IHDR intact, image data cut short.
  expect_rejected_with_path(write_bytes("truncated.png", bytes.substr(0, bytes.size() / 2)),
                            "truncated PNG accepted");
}

// read_image_file (io/image_file.h): what imread gives, any depth; a PNG cut
// short is refused before the decoder, whose messages would reach stderr
// (here captured in a file for the call).
TEST_F(ImageIo, ReadImageFileIsImreadUnchanged) {
  const cv::Mat depth = noise(64, 48, CV_16UC1, 8);
  const std::string p = write_png("depth16.png", depth);
  const cv::Mat got = read_image_file(p);
  ASSERT_EQ(got.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(got, cv::imread(p, cv::IMREAD_UNCHANGED), cv::NORM_INF), 0.0);
  EXPECT_THROW(read_image_file(path("missing.png")), std::runtime_error);
  EXPECT_TRUE(read_image_file(write_bytes("empty2.png", "")).empty());
}

TEST_F(ImageIo, TruncatedPngRefusedWithoutDecoderMessages) {
  const std::string bytes = slurp(write_png("full16.png", noise(200, 150, CV_16UC1, 9)));
  const std::string cut = write_bytes("cut16.png", bytes.substr(0, bytes.size() - 1));
  const std::string log = path("stderr.txt");
  std::fflush(stderr);
  const int saved = ::dup(2);
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(saved, 0);
  ASSERT_GE(fd, 0);
  ::dup2(fd, 2);
  ::close(fd);
  const cv::Mat got = read_image_file(cut);
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(slurp(log), "");
}

TEST_F(ImageIo, PngSignatureOnlyRejected) {
  const std::string p = write_bytes("sig.png", std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string msg = error_of(p);
  ASSERT_FALSE(msg.empty());
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
}

TEST_F(ImageIo, TooSmallRejectedNamingTheSize) {
  expect_sizes_rejected("small_", {{63, 64}, {64, 63}, {32, 32}}, CV_8UC1, 6);
}

TEST_F(ImageIo, TooLargeRejectedNamingTheSize) {
  expect_sizes_rejected("large_", {{1281, 100}, {100, 1025}, {1281, 1025}}, CV_8UC3, 7);
}

TEST_F(ImageIo, SizeLimitsAccepted) {
  const cv::Mat small = noise(64, 64, CV_8UC1, 8);
  expect_equal(load_grey_image(write_png("64x64.png", small)), small);
  const cv::Mat large = noise(1280, 1024, CV_8UC1, 9);
  expect_equal(load_grey_image(write_png("1280x1024.png", large)), large);
}

}  // namespace
}  // namespace eslam
