// `eslam run` on a sequence with bad frames, as a user meets them: a corrupt
// depth PNG and an RGB image of another size in the middle of the real fr1/rpy
// frames (bad_sequence.h) are skipped with a warning naming the file, listed
// in the summary, and every other frame has a pose, the same with and without
// the pipeline; --strict stops at the first with exit 1 after writing the
// trajectory so far; errors not about one frame stop the run at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bad_sequence.h"
#include "dataset/tum_sequence.h"
#include "support/eslam_cli.h"
#include "support/slurp.h"
#include "support/temp_dir.h"
#include "support/tum_data.h"

namespace eslam {
namespace {

namespace fs = std::filesystem;
using test::BadKind;
using test::slurp;

const char* const kRpy = "rgbd_dataset_freiburg1_rpy";

using Result = test::CliRun;
using test::lines_of;

// The time stamps of a TUM trajectory file's poses.
std::vector<std::string> stamps_of(const std::string& trajectory) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(trajectory))
    if (!line.empty() && line[0] != '#') out.push_back(line.substr(0, line.find(' ')));
  return out;
}

class RunBadFramesCli : public ::testing::Test {
 protected:
  Result run(const std::vector<std::string>& args) { return test::run_eslam(args, dir_); }
  // A sequence folder of its own, named as the real one (the camera preset).
  std::string folder(const std::string& name) { return (dir_.path() / name / kRpy).string(); }
  test::TempDir dir_{"run_bad_frames_cli"};
};

// Inside a TEST: the real fr1/rpy sequence, or skip (fail under CI) when absent.
#define ESLAM_REQUIRE_RPY(var)                                                      \
  std::unique_ptr<TumSequence> var;                                                 \
  if (std::ifstream(sequence_dir(kRpy) + "/rgb.txt")) {                             \
    var = std::make_unique<TumSequence>(sequence_dir(kRpy));                        \
  } else {                                                                          \
    if (running_under_ci())                                                         \
      FAIL() << "CI: TUM data missing: " << kRpy << " under " << data_root();       \
    GTEST_SKIP() << "TUM data not found: " << kRpy << " (set ESLAM_DATA)";          \
  }

// The "done": a corrupt depth image and an RGB image of another size
// in the middle, and a pose for every other frame.
TEST_F(RunBadFramesCli, BadFramesAreSkippedAndEveryOtherFrameHasAPose) {
  ESLAM_REQUIRE_RPY(real);
  constexpr size_t kFrames = 30;
  const test::BadSequence s = test::write_bad_sequence(
      *real, folder("seq"), kFrames, {{9, BadKind::kTruncatedDepth}, {17, BadKind::kRgbSize}});
  std::vector<std::string> want;  // the good frames' stamps
  for (size_t k = 0; k < kFrames; ++k)
    if (s.bad_file[k].empty()) want.push_back(s.stamps[k]);

  std::string trajectories[2];
  for (int pipeline = 0; pipeline < 2; ++pipeline) {
    SCOPED_TRACE(pipeline ? "pipeline" : "--no-pipeline");
    const std::string out = dir_.file("traj" + std::to_string(pipeline) + ".txt");
    std::vector<std::string> args = {"run", "--dataset", s.dir, "--out", out};
    if (!pipeline) args.push_back("--no-pipeline");
    const Result r = run(args);
    ASSERT_EQ(r.status, 0) << r.err;
    trajectories[pipeline] = slurp(out);
    EXPECT_EQ(stamps_of(trajectories[pipeline]), want);
    // A warning as the frame goes by, naming the file ...
    const std::string w9 = "warning: frame 9 (" + s.stamps[9] +
                           "): skipped, no pose: cannot decode depth image " + s.bad_file[9] +
                           ": the file is corrupt or not in a format OpenCV reads\n";
    const std::string w17 = "warning: frame 17 (" + s.stamps[17] +
                            "): skipped, no pose: RGB image " + s.bad_file[17] +
                            " is 320x240 but camera 'freiburg1' and the frames before it are "
                            "640x480\n";
    EXPECT_NE(r.err.find(w9), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(w17), std::string::npos) << r.err;
    // The decoder's own messages stay out (a truncated PNG is refused before
    // libpng sees it: io/image_file.h).
    EXPECT_EQ(r.err.find("libpng"), std::string::npos) << r.err;
    // ... and the count and the list in the summary.
    const size_t summary = r.err.find("\nfront end golden");
    ASSERT_NE(summary, std::string::npos) << r.err;
    const std::vector<std::string> tail = lines_of(r.err.substr(summary + 1));
    ASSERT_GE(tail.size(), 3u) << r.err;
    EXPECT_NE(tail[0].find(": 30 frames ("), std::string::npos) << tail[0];
    EXPECT_NE(tail[0].find(", 2 skipped: bad files, no pose)"), std::string::npos) << tail[0];
    const size_t warning = std::string("warning: ").size();
    EXPECT_EQ(tail[1], "  " + w9.substr(warning, w9.size() - warning - 1));
    EXPECT_EQ(tail[2], "  " + w17.substr(warning, w17.size() - warning - 1));
    EXPECT_NE(r.err.find("30 frames in "), std::string::npos) << r.err;
  }
  EXPECT_EQ(trajectories[0], trajectories[1]);
}

// The bundle adjustment of the whole map after the last frame: the summary
// says what it refined; --no-final-ba turns it off, which moves the poses and
// keeps the stamps.
TEST_F(RunBadFramesCli, TheFinalBundleAdjustmentIsReportedAndCanBeTurnedOff) {
  ESLAM_REQUIRE_RPY(real);
  const std::string dir = sequence_dir(kRpy);
  std::string trajectory[2], err[2];
  for (int off = 0; off < 2; ++off) {
    const std::string out = dir_.file("final" + std::to_string(off) + ".txt");
    std::vector<std::string> args = {"run", "--dataset", dir, "--frames", "30", "--out", out};
    if (off) args.push_back("--no-final-ba");
    const Result r = run(args);
    ASSERT_EQ(r.status, 0) << r.err;
    trajectory[off] = slurp(out);
    err[off] = r.err;
  }
  EXPECT_NE(err[0].find("final bundle adjustment: "), std::string::npos) << err[0];
  EXPECT_NE(err[0].find(" held), "), std::string::npos) << err[0];
  EXPECT_EQ(err[1].find("final bundle adjustment"), std::string::npos) << err[1];
  EXPECT_EQ(stamps_of(trajectory[0]), stamps_of(trajectory[1]));
  EXPECT_EQ(stamps_of(trajectory[0]).size(), 30u);
  EXPECT_NE(trajectory[0], trajectory[1]);
}

// --strict: exit 1 at the first bad frame, naming it, the poses of the frames
// before it in --out (as a run of just those frames writes them).
TEST_F(RunBadFramesCli, StrictStopsAtTheFirstBadFrameAndWritesTheTrajectorySoFar) {
  ESLAM_REQUIRE_RPY(real);
  const test::BadSequence s = test::write_bad_sequence(
      *real, folder("strict"), 30, {{20, BadKind::kGarbageDepth}, {24, BadKind::kRgbSizeOnly}});
  const std::string head = dir_.file("head.txt");
  ASSERT_EQ(run({"run", "--dataset", s.dir, "--frames", "20", "--out", head}).status, 0);
  for (bool pipeline : {true, false}) {
    SCOPED_TRACE(pipeline ? "pipeline" : "--no-pipeline");
    const std::string out = dir_.file(std::string("strict") + (pipeline ? "1" : "0") + ".txt");
    std::vector<std::string> args = {"run", "--dataset", s.dir, "--out", out, "--strict"};
    if (!pipeline) args.push_back("--no-pipeline");
    const Result r = run(args);
    EXPECT_EQ(r.status, 1) << r.err;
    const std::vector<std::string> err = lines_of(r.err);
    ASSERT_FALSE(err.empty());
    EXPECT_EQ(err.back(), "eslam run: error: frame 20 (" + s.stamps[20] +
                              "): cannot decode depth image " + s.bad_file[20] +
                              ": the file is corrupt or not in a format OpenCV reads (--strict: "
                              "stopped there; the trajectory of the 20 frames before it was "
                              "written to " + out + ")");
    EXPECT_EQ(r.err.find("warning: frame 20"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(out), slurp(head));
    EXPECT_EQ(stamps_of(slurp(out)).size(), 20u);
  }
}

// Not about one frame: stop at once, exit 1, nothing tracked.
TEST_F(RunBadFramesCli, ErrorsNotAboutOneFrameStopTheRun) {
  ESLAM_REQUIRE_RPY(real);
  // Every frame bad: nothing to track.
  const test::BadSequence all = test::write_bad_sequence(
      *real, folder("all"), 3,
      {{0, BadKind::kMissingDepth}, {1, BadKind::kMissingDepth}, {2, BadKind::kGarbageRgb}});
  for (bool pipeline : {true, false}) {
    std::vector<std::string> args = {"run", "--dataset", all.dir};
    if (!pipeline) args.push_back("--no-pipeline");
    const Result r = run(args);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(lines_of(r.err).back().find("eslam run: error: none of the 3 frames of " + all.dir +
                                          " could be used"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");
  }
  // The first frame that loads of another size than the camera: the settings.
  const test::BadSequence size =
      test::write_bad_sequence(*real, folder("size"), 3, {{0, BadKind::kRgbSize}});
  Result r = run({"run", "--dataset", size.dir});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("eslam run: error: RGB image " + size.bad_file[0] +
                       " is 320x240 but camera 'freiburg1' is 640x480 (the first frame that "
                       "loads): check --settings"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  // No folder, no rgb.txt.
  r = run({"run", "--dataset", folder("nowhere")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  fs::create_directories(folder("empty"));
  r = run({"run", "--dataset", folder("empty")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("rgb.txt"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace eslam
