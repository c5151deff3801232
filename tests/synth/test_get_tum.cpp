// scripts/get-tum.sh without the network: --dry-run names the official URL and
// the destination for every accepted spelling and rejects malformed names; a
// local archive served through file:// goes through the whole download, check
// and unpack path (TUM_BASE_URL replaces the server).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/data_root.h"
#include "support/shell.h"
#include "support/temp_dir.h"

namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

const std::string kScript = std::string(ESLAM_SOURCE_DIR) + "/scripts/get-tum.sh";

using eslam::test::ScriptRun;

ScriptRun run(const std::string& command) { return eslam::test::run_shell(command); }

TEST(GetTum, DryRunNamesTheOfficialUrlAndDestination) {
  const std::string url =
      "url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_xyz.tgz\n";
  for (const char* spelling : {"fr1/xyz", "fr1_xyz", "freiburg1_xyz", "rgbd_dataset_freiburg1_xyz",
                               "rgbd_dataset_freiburg1_xyz.tgz", "fr1/xyz/"}) {
    const ScriptRun r =
        run("env -u ESLAM_DATA -u TUM_BASE_URL bash " + kScript + " --dry-run " + spelling);
    EXPECT_EQ(r.status, 0) << spelling << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr(url)) << spelling;
    EXPECT_THAT(r.out, HasSubstr("destination: ./data/tum/rgbd_dataset_freiburg1_xyz\n"))
        << spelling;
  }
  const ScriptRun fr3 = run("bash " + kScript + " --dry-run fr3/long_office_household /srv/tum");
  EXPECT_EQ(fr3.status, 0) << fr3.out;
  EXPECT_THAT(fr3.out, HasSubstr("/freiburg3/rgbd_dataset_freiburg3_long_office_household.tgz\n"));
  EXPECT_THAT(fr3.out,
              HasSubstr("destination: /srv/tum/rgbd_dataset_freiburg3_long_office_household\n"));
  const ScriptRun env = run("ESLAM_DATA=/data/x bash " + kScript + " --dry-run fr2/rpy");
  EXPECT_THAT(env.out, HasSubstr("/freiburg2/rgbd_dataset_freiburg2_rpy.tgz\n"));
  EXPECT_THAT(env.out, HasSubstr("destination: /data/x/rgbd_dataset_freiburg2_rpy\n"));
}

TEST(GetTum, RejectsMalformedNamesAndOptions) {
  for (const char* bad : {"fr4/xyz", "xyz", "fr1/../etc", "rgbd_dataset_freiburg1_", "fr1/XYZ"}) {
    const ScriptRun r = run("bash " + kScript + " --dry-run '" + std::string(bad) + "'");
    EXPECT_EQ(r.status, 1) << bad << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr("unknown sequence")) << bad << ": ";
  }
  EXPECT_EQ(run("bash " + kScript).status, 2);
  EXPECT_EQ(run("bash " + kScript + " --frobnicate fr1/xyz").status, 2);
  EXPECT_EQ(run("bash " + kScript + " --help").status, 0);
}

TEST(GetTum, DownloadsChecksAndUnpacksALocalArchive) {
  // make setup installs curl; without it (or wget) the download path cannot
  // run: a skip on a developer's machine, a failure under CI.
  if (run("command -v curl || command -v wget").status != 0) {
    if (eslam::running_under_ci()) FAIL() << "CI: neither curl nor wget found (make setup installs curl)";
    GTEST_SKIP() << "no curl or wget";
  }
  const eslam::test::TempDir dir("get_tum");
  const fs::path root = dir.path();
  const fs::path seq = root / "server/freiburg1/rgbd_dataset_freiburg1_tiny";
  fs::create_directories(seq);
  for (const char* f : {"rgb.txt", "depth.txt", "groundtruth.txt"})
    std::ofstream(seq / f) << "# 1\n# 2\n# 3\n1.0 rgb/1.0.png\n";
  ASSERT_EQ(run("tar -czf " + (root / "server/freiburg1/rgbd_dataset_freiburg1_tiny.tgz").string() +
                " -C " + (root / "server/freiburg1").string() + " rgbd_dataset_freiburg1_tiny")
                .status,
            0);
  std::ofstream(root / "server/freiburg1/rgbd_dataset_freiburg1_html.tgz") << "<html>404</html>\n";
  const std::string base = "TUM_BASE_URL=file://" + (root / "server").string() + " bash " + kScript;

  const ScriptRun ok = run(base + " fr1/tiny " + (root / "dest").string());
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_TRUE(fs::is_regular_file(root / "dest/rgbd_dataset_freiburg1_tiny/groundtruth.txt"));
  EXPECT_THAT(ok.out, HasSubstr("next: build/eslam run --dataset"));
  const ScriptRun again = run(base + " fr1/tiny " + (root / "dest").string());
  EXPECT_EQ(again.status, 1);
  EXPECT_THAT(again.out, HasSubstr("already holds a sequence"));
  const ScriptRun html = run(base + " fr1/html " + (root / "dest").string());
  EXPECT_EQ(html.status, 1);
  EXPECT_THAT(html.out, HasSubstr("did not give a gzip archive"));
  const ScriptRun missing = run(base + " fr1/missing " + (root / "dest").string());
  EXPECT_EQ(missing.status, 1);
  EXPECT_THAT(missing.out, HasSubstr("failed"));
  EXPECT_FALSE(fs::exists(root / "dest/.rgbd_dataset_freiburg1_missing.tgz.part"));
}

}  // namespace
