// `eslam eval` (sw/cli/cmd_eval.cpp) as a user runs it: the report on a
// hand-made trajectory, the last line `ate_rmse_m: X`, exit 2 for bad usage
// and 1 for a bad file, and the standing-still baseline of docs/accuracy.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/eslam_cli.h"
#include "support/temp_dir.h"
#include "support/tum_data.h"

namespace eslam {
namespace {

namespace fs = std::filesystem;

using Result = test::CliRun;

std::string last_line(const std::string& text) {
  std::istringstream ss(text);
  std::string line, last;
  while (std::getline(ss, line)) last = line;
  return last;
}

class EvalCli : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    return dir_.write(name, text);
  }
  Result run(const std::vector<std::string>& args) { return test::run_eslam(args, dir_); }
  test::TempDir dir_{"eval_cli"};
};

TEST_F(EvalCli, ReportsAteAndRpeLastLineAteRmse) {
  // The square of test_ate.cpp: z offsets +0.1, -0.3, +0.1, -0.3 give an ATE
  // of 0.2 m at every pair.
  const std::string gt = write("gt.txt",
                               "# ground truth\n"
                               "1.00 1 1 0 0 0 0 1\n2.00 -1 1 0 0 0 0 1\n"
                               "3.00 -1 -1 0 0 0 0 1\n4.00 1 -1 0 0 0 0 1\n");
  const std::string est = write("est.txt",
                                "1.01 1 1 0.1 0 0 0 1\n2.01 -1 1 -0.3 0 0 0 1\n"
                                "3.01 -1 -1 0.1 0 0 0 1\n4.01 1 -1 -0.3 0 0 0 1\n");
  const Result r = run({"eval", "--gt", gt, "--est", est});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(last_line(r.out), "ate_rmse_m: 0.200000") << r.out;
  EXPECT_NE(r.out.find("ate.pairs: 4\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ate.max_m: 0.200000\n"), std::string::npos) << r.out;
  // i = 1 s pairs with 2 s and 2 s with 3 s (3 s would pair with the last).
  EXPECT_NE(r.out.find("rpe.pairs: 2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rpe.rot_rmse_deg: 0.000000\n"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;

  const Result h = run({"eval", "--help"});
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("usage: eslam eval"), std::string::npos);
  EXPECT_NE(run({"--help"}).out.find("eval "), std::string::npos);
}

TEST_F(EvalCli, ShortEstimateHasNoRpeButAnAte) {
  const std::string gt = write("gt.txt", "1.0 0 0 0 0 0 0 1\n1.5 1 0 0 0 0 0 1\n");
  const std::string est = write("est.txt", "1.0 0 0 0 0 0 0 1\n1.5 0 1 0 0 0 0 1\n");
  const Result r = run({"eval", "--gt", gt, "--est", est});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("rpe.pairs: 0\n"), std::string::npos) << r.out;
  EXPECT_EQ(last_line(r.out), "ate_rmse_m: 0.000000") << r.out;  // 2 points align exactly
}

TEST_F(EvalCli, BadUsageExits2AndBadFilesExit1) {
  const std::string gt = write("gt.txt", "1.0 0 0 0 0 0 0 1\n");
  Result r = run({"eval", "--gt", gt});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("needs --est"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("eslam eval --help"), std::string::npos) << r.err;
  r = run({"eval", "--gt", gt, "--est", gt, "--delta", "soon"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--delta"), std::string::npos) << r.err;
  r = run({"eval", "--gt", gt, "--est", gt, "--max-difference", "-1"});
  EXPECT_EQ(r.status, 2);

  const std::string bad = write("bad.txt", "1.0 0 0 0 0 0 0 1\n2.0 0 0 zero 0 0 0 1\n");
  r = run({"eval", "--gt", gt, "--est", bad});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(bad + ":2:"), std::string::npos) << r.err;
  r = run({"eval", "--gt", dir_.file("absent.txt"), "--est", gt});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("absent.txt"), std::string::npos) << r.err;
  const std::string other = write("other.txt", "9.0 0 0 0 0 0 0 1\n");
  r = run({"eval", "--gt", gt, "--est", other});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("same sequence"), std::string::npos) << r.err;
}

// docs/accuracy.md, "Baselines": the identity pose at every RGB stamp.
TEST_F(EvalCli, StandingStillBaselineOnFr1Rpy) {
  ESLAM_REQUIRE_FRAMES(rgb, "rgbd_dataset_freiburg1_rpy");
  const std::string dir = sequence_dir("rgbd_dataset_freiburg1_rpy");
  std::ifstream list(dir + "/rgb.txt");
  std::string line, still = "# standing still\n";
  int n = 0;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    still += line.substr(0, line.find(' ')) + " 0 0 0 0 0 0 1\n";
    ++n;
  }
  ASSERT_EQ(n, 250);
  const std::string est = write("still.txt", still);
  const Result r = run({"eval", "--gt", dir + "/groundtruth.txt", "--est", est});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ate.pairs: 250\n"), std::string::npos) << r.out;
  EXPECT_EQ(last_line(r.out), "ate_rmse_m: 0.051083") << r.out;
  EXPECT_NE(r.out.find("rpe.rot_rmse_deg: 46.04"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace eslam
