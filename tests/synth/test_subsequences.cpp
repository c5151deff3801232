// scripts/subsequences.sh on a small made-up sequence: the six variants have
// the frames their names say, link the images and ground truth instead of
// copying them, keep the sequence's name (so the camera is still known), and
// bad folders stop with a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "support/shell.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

const std::string kScript = std::string(ESLAM_SOURCE_DIR) + "/scripts/subsequences.sh";

using eslam::test::ScriptRun;

ScriptRun run(const std::string& command) { return eslam::test::run_shell(command); }

std::vector<std::string> frames_of(const fs::path& rgb_txt) {
  std::vector<std::string> out;
  std::ifstream in(rgb_txt);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line.substr(0, line.find(' ')));
  return out;
}

class Subsequences : public ::testing::Test {
 protected:
  void SetUp() override {
    seq_ = dir_.path() / "rgbd_dataset_freiburg1_tiny";
    fs::create_directories(seq_ / "rgb");
    fs::create_directories(seq_ / "depth");
    std::ofstream rgb(seq_ / "rgb.txt");
    rgb << "# color images\n# file: 'tiny.bag'\n# timestamp filename\n";
    for (int i = 0; i < 200; ++i) rgb << 100 + i << ".0 rgb/" << 100 + i << ".0.png\n";
    std::ofstream(seq_ / "depth.txt") << "# depth\n100.0 depth/100.0.png\n";
    std::ofstream(seq_ / "groundtruth.txt") << "# gt\n100.0 0 0 0 0 0 0 1\n";
  }

  // Runs the script (flags before the folders) into dir_/out, then checks
  // each variant of `expected` (name -> frame count, first stamp): its
  // frames, its links to the sequence's images and ground truth, its header.
  using Expected = std::map<std::string, std::pair<size_t, std::string>>;
  void expect_variants(const std::string& flags, const std::string& out,
                       const Expected& expected) {
    const ScriptRun r =
        run("bash " + kScript + flags + " " + seq_.string() + " " + dir_.file(out));
    ASSERT_EQ(r.status, 0) << r.out;
    for (const auto& [v, want] : expected) {
      SCOPED_TRACE(v);
      const fs::path d = variant(out, v);
      const std::vector<std::string> frames = frames_of(d / "rgb.txt");
      ASSERT_EQ(frames.size(), want.first);
      EXPECT_EQ(frames.front(), want.second);
      for (const char* link : {"rgb", "depth", "depth.txt", "groundtruth.txt"})
        EXPECT_TRUE(fs::is_symlink(d / link)) << link;
      EXPECT_EQ(fs::canonical(d / "groundtruth.txt"), fs::canonical(seq_ / "groundtruth.txt"));
      std::ifstream in(d / "rgb.txt");
      std::string first;
      std::getline(in, first);
      EXPECT_EQ(first, "# color images");  // the header is kept
    }
  }
  fs::path variant(const std::string& out, const std::string& v) const {
    return dir_.path() / out / ("rgbd_dataset_freiburg1_tiny_" + v);
  }

  eslam::test::TempDir dir_{"subsequences"};
  fs::path seq_;
};

TEST_F(Subsequences, VariantsHaveTheirFramesAndLinkTheRest) {
  expect_variants("", "out",
                  {{"even", {100, "100.0"}},
                   {"odd", {100, "101.0"}},
                   {"from25", {175, "125.0"}},
                   {"from50", {150, "150.0"}},
                   {"from100", {100, "200.0"}},
                   {"to150", {150, "100.0"}}});
  EXPECT_EQ(frames_of(variant("out", "odd") / "rgb.txt")[1], "103.0");
}

TEST_F(Subsequences, HeldOutCutsHaveTheirFrames) {
  expect_variants(" --held-out", "held",
                  {{"from10", {190, "110.0"}},
                   {"from75", {125, "175.0"}},
                   {"from150", {50, "250.0"}},
                   {"to100", {100, "100.0"}},
                   {"to200", {200, "100.0"}},
                   {"third", {67, "100.0"}}});
  EXPECT_EQ(frames_of(variant("held", "third") / "rgb.txt")[1], "103.0");
  EXPECT_FALSE(fs::exists(variant("held", "even")));
}

TEST_F(Subsequences, BadFoldersStopWithAMessage) {
  ScriptRun r = run("bash " + kScript + " " + dir_.file("none") + " " + dir_.file("out"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no such folder"), std::string::npos) << r.out;
  fs::remove(seq_ / "groundtruth.txt");
  r = run("bash " + kScript + " " + seq_.string() + " " + dir_.file("out"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("has no groundtruth.txt"), std::string::npos) << r.out;
  r = run("bash " + kScript + " " + seq_.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("usage"), std::string::npos) << r.out;
}

}  // namespace
