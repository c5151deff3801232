// TUM sequences (dataset/tum_sequence.h) and the stamp association under them
// (eval/associate.h): hand-made lists with known pairs, malformed files with
// the file:line in the message, depth maps of the wrong kind, and the real
// fr1/rpy sequence against the association file shipped with the data.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dataset/tum_sequence.h"
#include "eval/associate.h"
#include "support/tum_data.h"
#include "support/errors.h"
#include "support/temp_dir.h"

namespace eslam {
namespace {

namespace fs = std::filesystem;

using test::error_of;

// An association as (first, second) index pairs, to compare whole.
std::vector<std::pair<size_t, size_t>> index_pairs(const std::vector<StampPair>& pairs) {
  std::vector<std::pair<size_t, size_t>> out;
  for (const StampPair& p : pairs) out.emplace_back(p.first, p.second);
  return out;
}

TEST(Associate, NearestWithinWindowEachStampOnce) {
  // first 1.000: two candidates, 1.005 (5 ms) and 0.990 (10 ms) -> 1.005.
  // first 1.012: its nearest, 1.005 (7 ms), went to the closer pair above, so
  //              it gets 1.025 (13 ms); 0.990 is 22 ms away.
  // first 2.000: the nearest second stamp, 2.0201, is beyond 0.02 s: unpaired.
  const std::vector<double> first = {1.000, 1.012, 2.000, 3.000};
  const std::vector<double> second = {0.990, 1.005, 1.025, 2.0201, 3.001};
  EXPECT_EQ(index_pairs(associate_stamps(first, second)),
            (std::vector<std::pair<size_t, size_t>>{{0, 1}, {1, 2}, {3, 4}}));
}

TEST(Associate, GreedyOnSmallestDifferenceNotFirstCome) {
  // Taken in list order, 0.100 would take its nearest, 0.109 (9 ms), and 0.112
  // would be left alone. The pair 0.112-0.109 (3 ms) is the smallest, so it is
  // taken first and 0.100 gets 0.085 (15 ms).
  const std::vector<double> first = {0.100, 0.112};
  const std::vector<double> second = {0.109, 0.085};
  EXPECT_EQ(index_pairs(associate_stamps(first, second)),
            (std::vector<std::pair<size_t, size_t>>{{0, 1}, {1, 0}}));
}

TEST(Associate, UnsortedInputSortedOutputAndBadWindow) {
  const std::vector<double> first = {5.0, 1.0, 3.0};
  const std::vector<double> second = {3.01, 5.001, 0.999};
  const std::vector<StampPair> pairs = associate_stamps(first, second);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].first, 1u);  // 1.0
  EXPECT_EQ(pairs[0].second, 2u);
  EXPECT_EQ(pairs[1].first, 2u);  // 3.0
  EXPECT_EQ(pairs[2].first, 0u);  // 5.0
  EXPECT_TRUE(associate_stamps({}, second).empty());
  EXPECT_NE(error_of([&] { associate_stamps(first, second, 0); }).find("max_difference"),
            std::string::npos);
}

class SequenceFiles : public ::testing::Test {
 protected:
  std::string make_dir(const std::string& name) {
    const fs::path d = dir_.path() / name;
    fs::create_directories(d / "rgb");
    fs::create_directories(d / "depth");
    return d.string();
  }
  static void write(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
  }
  static std::string header() { return "# a\n# b\n# timestamp filename\n"; }

  test::TempDir dir_{"tum_sequence"};
};

TEST_F(SequenceFiles, AssociatesInRgbOrderAndReadsGroundTruth) {
  const std::string d = make_dir("rgbd_dataset_freiburg2_synthetic");
  write(d + "/rgb.txt", header() + "10.000 rgb/a.png\n10.033 rgb/b.png\n10.100 rgb/c.png\n");
  // c has no depth within 20 ms (10.125 is 25 ms away).
  write(d + "/depth.txt",
        header() + "10.030 depth/b.png\n10.002 depth/a.png\n10.125 depth/c.png\n");
  write(d + "/groundtruth.txt", "# gt\n10.0 1 2 3 0 0 0 1\n10.01 1 2 3 0 0 0.7071068 0.7071068\n");
  const TumSequence seq(d);
  EXPECT_EQ(seq.rgb_count(), 3u);
  ASSERT_EQ(seq.frames().size(), 2u);
  EXPECT_EQ(seq.frames()[0].timestamp_text, "10.000");
  EXPECT_EQ(seq.frames()[0].rgb_path, d + "/rgb/a.png");
  EXPECT_EQ(seq.frames()[0].depth_path, d + "/depth/a.png");
  EXPECT_EQ(seq.frames()[1].rgb_path, d + "/rgb/b.png");
  EXPECT_EQ(seq.frames()[1].depth_path, d + "/depth/b.png");
  EXPECT_DOUBLE_EQ(seq.frames()[1].depth_timestamp, 10.030);
  ASSERT_TRUE(seq.has_groundtruth());
  EXPECT_EQ(seq.groundtruth_path(), d + "/groundtruth.txt");
  ASSERT_EQ(seq.groundtruth().size(), 2u);
  EXPECT_DOUBLE_EQ(seq.groundtruth()[1].t.z(), 3);
  EXPECT_NEAR(seq.groundtruth()[1].q.z(), std::sqrt(0.5), 1e-6);
  EXPECT_EQ(seq.camera_name(), "freiburg2");
  EXPECT_EQ(TumSequence(d + "/").camera_name(), "freiburg2");
}

TEST_F(SequenceFiles, GroundTruthIsOptionalAndCameraNameMayBeUnknown) {
  const std::string d = make_dir("my_recording");
  write(d + "/rgb.txt", "1.0 rgb/a.png\n");
  write(d + "/depth.txt", "1.01 depth/a.png\n");
  const TumSequence seq(d);
  EXPECT_FALSE(seq.has_groundtruth());
  EXPECT_TRUE(seq.groundtruth_path().empty());
  EXPECT_EQ(seq.camera_name(), "");
  const std::string d4 = make_dir("rgbd_dataset_freiburg4_x");
  write(d4 + "/rgb.txt", "1.0 rgb/a.png\n");
  write(d4 + "/depth.txt", "1.01 depth/a.png\n");
  EXPECT_EQ(TumSequence(d4).camera_name(), "");
}

TEST_F(SequenceFiles, MalformedLinesNameFileAndLine) {
  const std::string d = make_dir("rgbd_dataset_freiburg1_bad");
  write(d + "/rgb.txt", header() + "1.0 rgb/a.png\n1.x rgb/b.png\n");
  write(d + "/depth.txt", header() + "1.0 depth/a.png\n");
  EXPECT_NE(error_of([&] { TumSequence s(d); }).find(d + "/rgb.txt:5"), std::string::npos);

  write(d + "/rgb.txt", header() + "1.0 rgb/a.png\n");
  write(d + "/groundtruth.txt", header() + "1.0 0 0 0 0 0 0 1\n1.1 0 0 0 0 0 1\n");
  const std::string e = error_of([&] { TumSequence s(d); });
  EXPECT_NE(e.find(d + "/groundtruth.txt:5"), std::string::npos) << e;
  EXPECT_NE(e.find("8 numbers"), std::string::npos) << e;

  write(d + "/groundtruth.txt", "1.0 0 0 0 0 0 0 2\n");
  EXPECT_NE(error_of([&] { TumSequence s(d); }).find("groundtruth.txt:1: quaternion"),
            std::string::npos);

  write(d + "/depth.txt", header() + "2.0 depth/a.png\n");
  EXPECT_NE(error_of([&] { TumSequence s(d); }).find("within"), std::string::npos);
  EXPECT_NE(error_of([&] { TumSequence s(d + "/nope"); }).find("does not exist"),
            std::string::npos);
}

TEST_F(SequenceFiles, DepthConvertedToMetresAndWrongDepthRejected) {
  const std::string d = make_dir("seq");
  cv::Mat rgb(48 * 2, 64 * 2, CV_8UC3, cv::Scalar(10, 20, 30));
  ASSERT_TRUE(cv::imwrite(d + "/rgb/a.png", rgb));
  cv::Mat depth(rgb.rows, rgb.cols, CV_16UC1, cv::Scalar(5000));
  depth.at<uint16_t>(3, 4) = 0;
  depth.at<uint16_t>(5, 6) = 12345;
  ASSERT_TRUE(cv::imwrite(d + "/depth/a.png", depth));
  RgbdFrameInfo info{1.5, "1.500000", d + "/rgb/a.png", d + "/depth/a.png", 1.5};
  const RgbdFrame f = load_rgbd_frame(info, 5000);
  EXPECT_EQ(f.timestamp_text, "1.500000");
  EXPECT_EQ(f.grey.width, rgb.cols);
  EXPECT_EQ(f.grey.height, rgb.rows);
  ASSERT_EQ(f.depth_m.type(), CV_32FC1);
  EXPECT_FLOAT_EQ(f.depth_m.at<float>(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(f.depth_m.at<float>(3, 4), 0.0f);
  EXPECT_FLOAT_EQ(f.depth_m.at<float>(5, 6), 2.469f);

  // Wrong size.
  ASSERT_TRUE(cv::imwrite(d + "/depth/small.png", cv::Mat(64, 64, CV_16UC1, cv::Scalar(1))));
  info.depth_path = d + "/depth/small.png";
  std::string e = error_of([&] { load_rgbd_frame(info, 5000); });
  EXPECT_NE(e.find(info.depth_path), std::string::npos) << e;
  EXPECT_NE(e.find("64x64"), std::string::npos) << e;
  // 8-bit instead of 16-bit.
  ASSERT_TRUE(cv::imwrite(d + "/depth/eight.png", cv::Mat(rgb.rows, rgb.cols, CV_8UC1)));
  info.depth_path = d + "/depth/eight.png";
  e = error_of([&] { load_rgbd_frame(info, 5000); });
  EXPECT_NE(e.find(info.depth_path), std::string::npos) << e;
  EXPECT_NE(e.find("16-bit single-channel"), std::string::npos) << e;
  // Three channels of 16 bits.
  ASSERT_TRUE(cv::imwrite(d + "/depth/rgb16.png", cv::Mat(rgb.rows, rgb.cols, CV_16UC3)));
  info.depth_path = d + "/depth/rgb16.png";
  EXPECT_NE(error_of([&] { load_rgbd_frame(info, 5000); }).find("3 channel"), std::string::npos);
  // Missing file, bad factor.
  info.depth_path = d + "/depth/missing.png";
  EXPECT_NE(error_of([&] { load_rgbd_frame(info, 5000); }).find(info.depth_path),
            std::string::npos);
  EXPECT_NE(error_of([&] { load_rgbd_frame(info, 0); }).find("depth factor"), std::string::npos);
}

// Pairs of the associations.txt shipped with the data (derived with
// associate.py's rule; line for line the source repository's for fr1/rpy).
std::vector<std::pair<std::string, std::string>> shipped_associations(const std::string& dir) {
  std::ifstream in(dir + "/associations.txt");
  std::vector<std::pair<std::string, std::string>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string ts_rgb, rgb, ts_depth, depth;
    if (ss >> ts_rgb >> rgb >> ts_depth >> depth)
      out.emplace_back(dir + "/" + rgb, dir + "/" + depth);
  }
  return out;
}

TEST(TumSequenceRealData, Fr1RpyAssociationMatchesShippedFile) {
  ESLAM_REQUIRE_FRAMES(rgb, "rgbd_dataset_freiburg1_rpy");
  const TumSequence seq(sequence_dir("rgbd_dataset_freiburg1_rpy"));
  EXPECT_EQ(seq.rgb_count(), 250u);
  ASSERT_EQ(seq.frames().size(), 250u);
  EXPECT_EQ(seq.camera_name(), "freiburg1");
  ASSERT_TRUE(seq.has_groundtruth());
  EXPECT_EQ(seq.groundtruth().size(), 1030u);
  const auto shipped = shipped_associations(seq.dir());
  ASSERT_EQ(shipped.size(), seq.frames().size());
  for (size_t k = 0; k < shipped.size(); ++k) {
    EXPECT_EQ(seq.frames()[k].rgb_path, shipped[k].first) << k;
    EXPECT_EQ(seq.frames()[k].depth_path, shipped[k].second) << k;
  }
  const RgbdFrame f = load_rgbd_frame(seq.frames()[0], 5000);
  EXPECT_EQ(f.grey.width, 640);
  EXPECT_EQ(f.depth_m.rows, 480);
  cv::Mat valid = f.depth_m > 0;
  EXPECT_GT(cv::countNonZero(valid), 640 * 480 / 2);
  double lo = 0, hi = 0;
  cv::minMaxLoc(f.depth_m, &lo, &hi, nullptr, nullptr, valid);
  EXPECT_GT(lo, 0.3);
  EXPECT_LT(hi, 10.0);
}

}  // namespace
}  // namespace eslam
